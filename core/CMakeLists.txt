celkit_module(NAME core
  SOURCES src/image_io.cpp src/atomic_write.cpp src/json_io.cpp src/frame_sequence.cpp src/mask_metrics.cpp src/timing.cpp src/chamfer.cpp src/rgba.cpp src/segment_crossing.cpp
          src/nearest_points.cpp src/stroke_graph.cpp src/svg_polylines.cpp src/stroke_raster.cpp
  PUBLIC_DEPS opencv_core nlohmann_json::nlohmann_json
  PRIVATE_DEPS opencv_flann opencv_imgproc OpenImageIO::OpenImageIO)
