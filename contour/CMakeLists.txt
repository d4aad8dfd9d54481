# The module's file formats (layer partitions and their names, the edits): a library of their
# own, so that what only reads them (the fuzz targets) does not build the geometry.
celkit_module(NAME contour_formats
  SOURCES
    src/layer_edits.cpp
    src/layer_partition.cpp
  PUBLIC_DEPS celkit::core opencv_core
  PRIVATE_DEPS nlohmann_json::nlohmann_json opencv_imgproc)

# OpenVDB and CGAL stay inside this module's sources (docs/ARCHITECTURE.md, "Boundaries").
celkit_module(NAME contour
  SOURCES
    src/boundary_trace.cpp
    src/edge_softness.cpp
    src/character_inbetween.cpp
    src/implicit_mesh.cpp
    src/layer_alignment.cpp
    src/layer_inbetween.cpp
    src/polygon_raster.cpp
    src/rbf_interpolant.cpp
    src/signed_distance.cpp
  PUBLIC_DEPS celkit::core celkit::contour_formats opencv_core
  PRIVATE_DEPS nlohmann_json::nlohmann_json opencv_imgproc Eigen3::Eigen TBB::tbb OpenVDB::openvdb)

# CGAL's target adds -frounding-math to whatever it compiles, which keeps GCC from vectorising
# (or folding) floating point: the RBF evaluation ran 2x slower with it. So the one source that
# includes CGAL, the slicer, is an object library of its own, linked into celkit_contour.
add_library(celkit_contour_cgal OBJECT src/mesh_slicer.cpp)
target_include_directories(celkit_contour_cgal PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(celkit_contour_cgal PRIVATE celkit::core opencv_core CGAL::CGAL)
# GCC 12 reports a false -Wmaybe-uninitialized inside Boost.Graph edge descriptors that CGAL's
# slicer instantiates; it is not in celkit's code.
target_compile_options(celkit_contour_cgal PRIVATE -Wall -Wextra -Wpedantic -Wno-maybe-uninitialized)
target_sources(celkit_contour PRIVATE $<TARGET_OBJECTS:celkit_contour_cgal>)
target_link_libraries(celkit_contour PRIVATE $<LINK_ONLY:CGAL::CGAL>)

# The RBF evaluation loop vectorises (omp simd, no OpenMP runtime) only if sqrt need not set
# errno; celkit never reads errno.
set_source_files_properties(src/rbf_interpolant.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fopenmp-simd")
