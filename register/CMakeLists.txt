celkit_module(NAME register
  SOURCES
    src/elastic_registration.cpp
    src/navier_lame_solver.cpp
    src/rigid_prealignment.cpp
    src/still_pixels.cpp
    src/texture_fill.cpp
    src/texture_warp.cpp
  PUBLIC_DEPS celkit::core opencv_core
  PRIVATE_DEPS opencv_imgproc opencv_video)
