celkit_module(NAME vectorize
  SOURCES src/ink_mask.cpp src/pixel_graph.cpp src/graph_cleanup.cpp src/vectorizer.cpp src/line_width.cpp src/potrace_outlines.cpp
  PUBLIC_DEPS celkit::core opencv_core
  PRIVATE_DEPS opencv_imgproc opencv_ximgproc celkit_potrace)
