# The edits reader on its own (as contour_formats), so that the fuzz build, which has no
# registration, can read it.
celkit_module(NAME calm_formats
  SOURCES
    src/calm_edits.cpp
  PUBLIC_DEPS celkit::core opencv_core
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
if(CELKIT_FUZZ)
  return()
endif()
celkit_module(NAME calm
  SOURCES
    src/boil_centring.cpp
    src/create_inbetweens.cpp
    src/hausdorff_matching.cpp
    src/motion_extraction.cpp
    src/noise_control.cpp
  PUBLIC_DEPS celkit::core celkit::calm_formats celkit::tween opencv_core
  PRIVATE_DEPS celkit::register opencv_imgproc TBB::tbb)
