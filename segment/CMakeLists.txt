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
  PRIVATE_DEPS opencv_imgproc Eigen3::Eigen celkit_libsvm nlohmann_json::nlohmann_json TBB::tbb)

