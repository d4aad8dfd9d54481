celkit_module(NAME pipeline
  SOURCES
    src/build_library.cpp
    src/calm_baselines.cpp
    src/calm_job.cpp
    src/character_library.cpp
    src/contour_job.cpp
    src/demo_job.cpp
    src/evaluate_calm.cpp
    src/evaluate_inbetween.cpp
    src/evaluate_match.cpp
    src/evaluate_repair.cpp
    src/evaluate_segmentation.cpp
    src/evaluate_tween.cpp
    src/evaluate_vectorization.cpp
    src/frame_reader.cpp
    src/inbetween_baselines.cpp
    src/inbetween_job.cpp
    src/layer_keys.cpp
    src/layer_preview.cpp
    src/library_index.cpp
    src/library_manifest.cpp
    src/library_sequence.cpp
    src/library_shards.cpp
    src/earlier_outputs.cpp
    src/preview.cpp
    src/repair_job.cpp
    src/resequence_job.cpp
    src/sequence_map.cpp
    src/skeleton_proposal.cpp
    src/slurm_submit.cpp
    src/raster_inbetween.cpp
    src/train_job.cpp
    src/tween_job.cpp
    src/tween_keys.cpp
    src/vectorize_job.cpp
  PUBLIC_DEPS celkit::core celkit::segment celkit::contour celkit::register celkit::tween celkit::vectorize celkit::kort celkit::calm celkit::resequence
  PRIVATE_DEPS opencv_imgproc opencv_video nlohmann_json::nlohmann_json TBB::tbb)
