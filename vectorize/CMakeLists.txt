celkit_module(NAME vectorize
  SOURCES
    src/consolidation.cpp
    src/continuation.cpp
    src/cross_section.cpp
    src/faint_marks.cpp
    src/graph_cleanup.cpp
    src/ink_mask.cpp
    src/junction_placement.cpp
    src/line_appearance.cpp
    src/line_width.cpp
    src/pixel_graph.cpp
    src/potrace_outlines.cpp
    src/thinning.cpp
    src/touching_lines.cpp
    src/vectorizer.cpp
  PUBLIC_DEPS celkit::core opencv_core
  PRIVATE_DEPS opencv_imgproc celkit_potrace)
