cmake_minimum_required(VERSION 3.25)
project(celkit VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CELKIT_BUILD_TESTS "Build the GoogleTest suite (ctest)" ON)
option(CELKIT_BUILD_BENCH "Build the Google Benchmark targets in bench/" ON)
option(CELKIT_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CELKIT_FUZZ "Build only the libFuzzer targets in fuzz/ and what they read with (clang)" OFF)
# Each target's sources compile in batches of 16 (CMake's unity build): every source file pays
# for the heavy headers (CLI11, nlohmann/json, OpenCV, CGAL, OpenVDB, GoogleTest) once per batch
# instead of once per file, so a clean build takes about a third of the CPU time. Batches of 16
# rather than CMake's 8: the sanitizer tree's clean build on 2 cores took 359 s instead of 441 s
# (CPU 674 s instead of 821 s). So that any batching compiles, names in anonymous namespaces are
# unique within a target. Pass -DCMAKE_UNITY_BUILD=OFF to compile file by file.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON CACHE BOOL "Compile each target's sources in batches")
endif()
if(NOT DEFINED CMAKE_UNITY_BUILD_BATCH_SIZE)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 16 CACHE STRING "Sources per unity batch")
endif()

if(CELKIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CELKIT_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(CELKIT_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CELKIT_SANITIZE needs clang (its ignore list for third-party headers): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -fsanitize-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/cmake/sanitizer-ignorelist.txt)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(CelkitDependencies)
include(CelkitModule)

# Where `celkit demo` and the tests find data/ unless told otherwise.
set(CELKIT_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

add_subdirectory(core)
add_subdirectory(segment)
add_subdirectory(contour)
add_subdirectory(tween)
add_subdirectory(calm)
if(CELKIT_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()
add_subdirectory(register)
add_subdirectory(vectorize)
add_subdirectory(kort)
add_subdirectory(resequence)
add_subdirectory(pipeline)
add_subdirectory(cli)

if(CELKIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CELKIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
