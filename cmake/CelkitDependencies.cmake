# Every dependency comes from a Debian 12 package (see scripts/setup.sh and README.md).
find_package(Threads REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc video flann ximgproc calib3d)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenImageIO CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(EXPAT REQUIRED)  # CMake's FindEXPAT: the SVG reader's XML parser (libexpat1-dev)

# libsvm ships neither a CMake config nor a pkg-config file.
find_path(LIBSVM_INCLUDE_DIR libsvm/svm.h REQUIRED)
find_library(LIBSVM_LIBRARY NAMES svm REQUIRED)
add_library(celkit_libsvm INTERFACE)
target_include_directories(celkit_libsvm SYSTEM INTERFACE "${LIBSVM_INCLUDE_DIR}")
target_link_libraries(celkit_libsvm INTERFACE "${LIBSVM_LIBRARY}")

# OpenVDB (contour/ meshing). Debian ships only a Find module; TBB's own config must be found
# first, and FindOpenVDB sets BUILD_SHARED_LIBS in this scope, which every celkit library
# overrides by declaring itself STATIC.
find_package(TBB CONFIG REQUIRED)
list(APPEND CMAKE_MODULE_PATH "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB")
find_package(OpenVDB REQUIRED)
unset(BUILD_SHARED_LIBS)

# CGAL (contour/ mesh slicing). Its target adds -frounding-math: link it PRIVATE to contour only.
find_package(CGAL CONFIG REQUIRED)

# potrace (the outline-tracing reference of the vectorization evaluation): no CMake or
# pkg-config files either.
find_path(POTRACE_INCLUDE_DIR potracelib.h REQUIRED)
find_library(POTRACE_LIBRARY NAMES potrace REQUIRED)
add_library(celkit_potrace INTERFACE)
target_include_directories(celkit_potrace SYSTEM INTERFACE "${POTRACE_INCLUDE_DIR}")
target_link_libraries(celkit_potrace INTERFACE "${POTRACE_LIBRARY}")
