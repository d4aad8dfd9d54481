# celkit_module(NAME <name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Declares the static library celkit_<name> with headers in <name>/include (public) and
# sources in <name>/src (private), and the alias celkit::<name>.
function(celkit_module)
  cmake_parse_arguments(M "" "NAME" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(celkit_${M_NAME} STATIC ${M_SOURCES})
  add_library(celkit::${M_NAME} ALIAS celkit_${M_NAME})
  target_include_directories(celkit_${M_NAME} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
  target_link_libraries(celkit_${M_NAME} PUBLIC ${M_PUBLIC_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  target_compile_options(celkit_${M_NAME} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()
