celkit_module(NAME segment
  SOURCES
    src/decision_table.cpp
    src/exposure.cpp
    src/features.cpp
    src/labels.cpp
    src/line_art_fill.cpp
    src/libsvm_text.cpp
    src/lucas_kanade.cpp
    src/morphology.cpp
    src/segmentation_model.cpp
    src/segmenter.cpp
    src/svm_classifier.cpp
    src/svm_training.cpp
    src/train_model.cpp
  PUBLIC_DEPS celkit::core opencv_core
  PRIVATE_DEPS opencv_imgproc celkit_libsvm Boost::headers nlohmann_json::nlohmann_json TBB::tbb)

# GCC 12 reports a false -Wmaybe-uninitialized inside Boost.Graph's edge iterators, which the
# Boykov-Kolmogorov max-flow instantiates; it is not in celkit's code (as in contour/).
set_source_files_properties(src/line_art_fill.cpp PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")
