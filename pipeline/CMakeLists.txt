celkit_module(NAME pipeline
  SOURCES src/preview.cpp src/library_manifest.cpp src/build_library.cpp src/evaluate_segmentation.cpp src/layer_preview.cpp src/contour_job.cpp src/vectorize_job.cpp src/evaluate_vectorization.cpp src/raster_inbetween.cpp src/inbetween_baselines.cpp src/evaluate_inbetween.cpp src/inbetween_job.cpp src/tween_keys.cpp src/evaluate_tween.cpp src/tween_job.cpp
  PUBLIC_DEPS celkit::core celkit::segment celkit::contour celkit::register celkit::tween celkit::vectorize
  PRIVATE_DEPS opencv_imgproc opencv_video nlohmann_json::nlohmann_json TBB::tbb Threads::Threads)
