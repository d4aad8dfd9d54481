add_executable(celkit main.cpp progress_bar.cpp segment_command.cpp library_command.cpp eval_command.cpp
               demo_command.cpp contour_command.cpp inbetween_command.cpp layer_inputs.cpp vectorize_command.cpp tween_command.cpp)
target_link_libraries(celkit PRIVATE celkit::pipeline celkit::contour celkit::register celkit::tween celkit::vectorize celkit::segment celkit::core CLI11::CLI11
                      nlohmann_json::nlohmann_json)
target_compile_definitions(celkit PRIVATE CELKIT_VERSION="${PROJECT_VERSION}" CELKIT_DATA_DIR="${CELKIT_DATA_DIR}")
target_compile_options(celkit PRIVATE -Wall -Wextra -Wpedantic)
