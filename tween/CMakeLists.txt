celkit_module(NAME tween
  SOURCES
    src/correspondence_tracing.cpp
    src/graph_edits.cpp
    src/joint_motion.cpp
    src/segmented_tween.cpp
    src/skeletal_interpolation.cpp
    src/skeleton.cpp
    src/skeleton_fit.cpp
    src/spiral_motion.cpp
    src/stroke_deformation.cpp
    src/stroke_similarity.cpp
    src/stroke_tween.cpp
    src/tween_edits.cpp
  PUBLIC_DEPS celkit::core opencv_core
  PRIVATE_DEPS opencv_imgproc opencv_calib3d nlohmann_json::nlohmann_json)
