# libFuzzer targets, one per file-reading entry point (issue 19). Built only with -DCELKIT_FUZZ=ON
# and clang (README, "Fuzzing"); everything they link is then built with ASan, UBSan and
# libFuzzer's coverage. `cmake --build build-fuzz --target fuzzers` builds them all.
add_custom_target(fuzzers)

function(celkit_fuzzer NAME)
  add_executable(${NAME} ${NAME}.cpp fuzz_input.cpp)
  target_link_libraries(${NAME} PRIVATE ${ARGN})
  target_link_options(${NAME} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzzers ${NAME})
endfunction()

celkit_fuzzer(fuzz_stroke_graph celkit::core)
celkit_fuzzer(fuzz_svg celkit::core)
celkit_fuzzer(fuzz_timing celkit::core)
celkit_fuzzer(fuzz_image celkit::core OpenImageIO::OpenImageIO)
celkit_fuzzer(fuzz_tween_edits celkit::tween)
celkit_fuzzer(fuzz_skeleton celkit::tween)
celkit_fuzzer(fuzz_contour_edits celkit::contour_formats)
celkit_fuzzer(fuzz_layer_partition celkit::contour_formats)
celkit_fuzzer(fuzz_labels celkit::segment)
celkit_fuzzer(fuzz_model celkit::segment)
celkit_fuzzer(fuzz_calm_edits celkit::calm_formats)
