# OpenVDB and CGAL stay inside this module's sources (DESIGN.md, module boundaries).
celkit_module(NAME contour
  SOURCES src/boundary_trace.cpp src/layer_alignment.cpp src/rbf_interpolant.cpp src/implicit_mesh.cpp
          src/mesh_slicer.cpp src/polygon_raster.cpp src/layer_inbetween.cpp src/layer_partition.cpp src/signed_distance.cpp
          src/character_inbetween.cpp
  PUBLIC_DEPS celkit::core opencv_core
  PRIVATE_DEPS nlohmann_json::nlohmann_json opencv_imgproc Eigen3::Eigen TBB::tbb OpenVDB::openvdb CGAL::CGAL)
# GCC 12 reports a false -Wmaybe-uninitialized inside Boost.Graph edge descriptors that CGAL's
# slicer instantiates; it is not in celkit's code.
set_source_files_properties(src/mesh_slicer.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
