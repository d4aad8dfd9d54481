celkit_module(NAME core
  SOURCES
    src/atomic_write.cpp
    src/chamfer.cpp
    src/frame_sequence.cpp
    src/image_headers.cpp
    src/image_io.cpp
    src/json_io.cpp
    src/key_ink.cpp
    src/mask_metrics.cpp
    src/nearest_points.cpp
    src/output_lock.cpp
    src/process.cpp
    src/polyline.cpp
    src/rgba.cpp
    src/segment_crossing.cpp
    src/stroke_graph.cpp
    src/stroke_raster.cpp
    src/svg_path_data.cpp
    src/svg_polylines.cpp
    src/timing.cpp
  PUBLIC_DEPS opencv_core nlohmann_json::nlohmann_json
  PRIVATE_DEPS opencv_flann opencv_imgproc OpenImageIO::OpenImageIO EXPAT::EXPAT)
