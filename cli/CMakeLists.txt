# The celkit program: parses, dispatches to pipeline/ and prints (docs/ARCHITECTURE.md).
add_executable(celkit
  calm_command.cpp
  contour_command.cpp
  demo_command.cpp
  eval_command.cpp
  inbetween_command.cpp
  library_build_arguments.cpp
  library_command.cpp
  repair_command.cpp
  resequence_command.cpp
  main.cpp
  options.cpp
  progress_bar.cpp
  segment_command.cpp
  skeleton_command.cpp
  submit_command.cpp
  tween_command.cpp
  vectorize_command.cpp)
target_link_libraries(celkit PRIVATE celkit::pipeline celkit::core CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(celkit PRIVATE CELKIT_VERSION="${PROJECT_VERSION}" CELKIT_DATA_DIR="${CELKIT_DATA_DIR}")
target_compile_options(celkit PRIVATE -Wall -Wextra -Wpedantic)
