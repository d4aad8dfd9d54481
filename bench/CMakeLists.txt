# Benchmarks (Google Benchmark), never part of ctest. Each compares against the method it
# replaces in the same run and prints the ratio. Run: build/bench/bench_segment
find_package(benchmark CONFIG REQUIRED)
add_executable(bench_segment bench_segment.cpp)
target_link_libraries(bench_segment PRIVATE celkit::pipeline celkit::segment celkit::core benchmark::benchmark
                      opencv_imgproc TBB::tbb Threads::Threads)
target_compile_definitions(bench_segment PRIVATE CELKIT_DATA_DIR="${CELKIT_DATA_DIR}")

add_executable(bench_contour bench_contour.cpp)
target_link_libraries(bench_contour PRIVATE celkit::contour celkit::core benchmark::benchmark)
target_compile_definitions(bench_contour PRIVATE CELKIT_DATA_DIR="${CELKIT_DATA_DIR}")

add_executable(bench_vectorize bench_vectorize.cpp)
target_link_libraries(bench_vectorize PRIVATE celkit::vectorize celkit::core benchmark::benchmark opencv_ximgproc)
target_compile_definitions(bench_vectorize PRIVATE CELKIT_DATA_DIR="${CELKIT_DATA_DIR}")

add_executable(bench_register bench_register.cpp)
target_link_libraries(bench_register PRIVATE celkit::pipeline celkit::register celkit::core benchmark::benchmark opencv_video)
target_compile_definitions(bench_register PRIVATE CELKIT_DATA_DIR="${CELKIT_DATA_DIR}")

add_executable(bench_tween bench_tween.cpp)
target_link_libraries(bench_tween PRIVATE celkit::pipeline celkit::kort celkit::tween celkit::core benchmark::benchmark)
target_compile_definitions(bench_tween PRIVATE CELKIT_DATA_DIR="${CELKIT_DATA_DIR}")

add_executable(bench_calm bench_calm.cpp)
target_link_libraries(bench_calm PRIVATE celkit::pipeline celkit::calm celkit::core benchmark::benchmark)
target_compile_definitions(bench_calm PRIVATE CELKIT_DATA_DIR="${CELKIT_DATA_DIR}")

add_executable(bench_resequence bench_resequence.cpp)
target_link_libraries(bench_resequence PRIVATE celkit::resequence celkit::core benchmark::benchmark opencv_imgproc)
target_compile_definitions(bench_resequence PRIVATE CELKIT_DATA_DIR="${CELKIT_DATA_DIR}")

add_executable(bench_library bench_library.cpp)
target_link_libraries(bench_library PRIVATE celkit::pipeline celkit::segment celkit::core benchmark::benchmark
                      OpenImageIO::OpenImageIO opencv_imgproc TBB::tbb Threads::Threads)
target_compile_definitions(bench_library PRIVATE CELKIT_DATA_DIR="${CELKIT_DATA_DIR}")
