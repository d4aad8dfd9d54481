celkit_module(NAME calm
  SOURCES
    src/create_inbetweens.cpp
    src/hausdorff_matching.cpp
    src/motion_extraction.cpp
    src/noise_control.cpp
  PUBLIC_DEPS celkit::core celkit::tween opencv_core
  PRIVATE_DEPS celkit::register opencv_imgproc TBB::tbb)
