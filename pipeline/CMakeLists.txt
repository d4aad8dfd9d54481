celkit_module(NAME pipeline
  SOURCES src/preview.cpp src/library_manifest.cpp src/build_library.cpp src/evaluate_segmentation.cpp src/layer_preview.cpp src/contour_job.cpp src/vectorize_job.cpp src/evaluate_vectorization.cpp
  PUBLIC_DEPS celkit::core celkit::segment celkit::contour celkit::register celkit::vectorize
  PRIVATE_DEPS opencv_imgproc nlohmann_json::nlohmann_json Threads::Threads)
