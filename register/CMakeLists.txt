celkit_module(NAME register
  SOURCES src/navier_lame_solver.cpp src/elastic_registration.cpp src/rigid_prealignment.cpp src/texture_warp.cpp src/texture_fill.cpp
  PUBLIC_DEPS celkit::core opencv_core
  PRIVATE_DEPS opencv_imgproc opencv_video)
