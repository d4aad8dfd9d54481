celkit_module(NAME kort
  SOURCES
    src/assignment.cpp
    src/chain_graph.cpp
    src/configuration.cpp
    src/configuration_search.cpp
    src/kort_matching.cpp
    src/kort_tween.cpp
    src/rules.cpp
    src/shot_motion.cpp
    src/stroke_chains.cpp
  PUBLIC_DEPS celkit::core celkit::tween opencv_core
  PRIVATE_DEPS celkit::vectorize opencv_imgproc TBB::tbb)
