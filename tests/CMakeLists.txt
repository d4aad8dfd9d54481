find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# The helpers every test executable shares, compiled once.
add_library(celkit_test_support STATIC support/test_support.cpp)
target_include_directories(celkit_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(celkit_test_support PUBLIC CELKIT_TEST_DATA_DIR="${CELKIT_DATA_DIR}"
                           CELKIT_BINARY="$<TARGET_FILE:celkit>")
target_link_libraries(celkit_test_support PUBLIC celkit::pipeline celkit::core GTest::gtest opencv_imgproc)

# One test executable per module; tests read data/ and, for CLI tests, run the celkit binary.
# The tests' own code compiles unoptimised, in half the time: what they run is the modules and
# the celkit binary, built as the tree says (Release, or -O1 under the sanitizers), and no test
# asserts on time.
function(celkit_test NAME)
  add_executable(${NAME} ${ARGN})
  target_compile_options(${NAME} PRIVATE -O0)
  target_link_libraries(${NAME} PRIVATE celkit_test_support celkit::pipeline celkit::resequence celkit::calm celkit::contour celkit::register celkit::tween celkit::kort celkit::vectorize celkit::segment celkit::core GTest::gtest_main
                        opencv_imgproc nlohmann_json::nlohmann_json Threads::Threads)
  gtest_discover_tests(${NAME} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

celkit_test(core_tests
  core/atomic_write_test.cpp
  core/chamfer_test.cpp
  core/frame_sequence_test.cpp
  core/image_io_test.cpp
  core/key_ink_test.cpp
  core/nearest_points_test.cpp
  core/stroke_graph_test.cpp
  core/stroke_raster_test.cpp
  core/svg_polylines_test.cpp
  core/timing_test.cpp)
celkit_test(segment_tests
  segment/decision_table_test.cpp
  segment/drawings_segmentation_test.cpp
  segment/exposure_test.cpp
  segment/kid_segmentation_test.cpp
  segment/labels_test.cpp
  segment/line_art_fill_test.cpp
  segment/lucas_kanade_test.cpp
  segment/morphology_test.cpp
  segment/svm_training_test.cpp)
celkit_test(contour_tests
  contour/boundary_trace_test.cpp
  contour/edge_softness_test.cpp
  contour/kid_contour_test.cpp
  contour/layer_inbetween_test.cpp
  contour/layer_partition_test.cpp
  contour/mesh_slicer_test.cpp
  contour/polygon_raster_test.cpp
  contour/rbf_interpolant_test.cpp)
celkit_test(calm_tests
  calm/calm_test.cpp
  calm/kid_sketchy_test.cpp)
celkit_test(resequence_tests
  resequence/resequence_test.cpp
  resequence/gate_weave_test.cpp)
celkit_test(register_tests
  register/elastic_registration_test.cpp
  register/navier_lame_solver_test.cpp
  register/still_pixels_test.cpp
  register/texture_fill_test.cpp)
celkit_test(kort_tests
  kort/kort_test.cpp
  kort/shot_motion_test.cpp)
celkit_test(tween_tests
  tween/correspondence_tracing_test.cpp
  tween/skeletal_interpolation_test.cpp
  tween/spiral_motion_test.cpp
  tween/stroke_similarity_test.cpp
  tween/stroke_tween_test.cpp
  tween/tween_edits_test.cpp)
celkit_test(vectorize_tests
  vectorize/consolidation_test.cpp
  vectorize/continuation_test.cpp
  vectorize/cross_section_test.cpp
  vectorize/faint_marks_test.cpp
  vectorize/graph_cleanup_test.cpp
  vectorize/junction_placement_test.cpp
  vectorize/marks_on_white_test.cpp
  vectorize/line_appearance_test.cpp
  vectorize/thinning_test.cpp
  vectorize/vectorizer_test.cpp)
target_link_libraries(vectorize_tests PRIVATE opencv_ximgproc)  # the reference the thinning is checked against
celkit_test(pipeline_tests
  pipeline/build_library_test.cpp
  pipeline/earlier_outputs_test.cpp
  pipeline/kid_inbetween_test.cpp
  pipeline/library_shards_test.cpp
  pipeline/kort_quality_test.cpp
  pipeline/skeletal_tween_test.cpp
  pipeline/tween_quality_test.cpp
  pipeline/vectorize_quality_test.cpp)
celkit_test(cli_tests
  cli/archive_scale_test.cpp
  cli/cli_errors_test.cpp
  cli/contour_cli_test.cpp
  cli/demo_cli_test.cpp
  cli/disk_fault_test.cpp
  cli/eval_cli_test.cpp
  cli/inbetween_cli_test.cpp
  cli/kill_test.cpp
  cli/resequence_cli_test.cpp
  cli/resume_test.cpp
  cli/calm_cli_test.cpp
  cli/tween_cli_test.cpp
  cli/kort_cli_test.cpp
  cli/vectorize_cli_test.cpp)
add_dependencies(cli_tests celkit)
