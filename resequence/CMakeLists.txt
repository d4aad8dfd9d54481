celkit_module(NAME resequence
  SOURCES
    src/frame_index.cpp
    src/gate_weave.cpp
    src/isomap_embedding.cpp
    src/neighbour_graph.cpp
    src/sequence_path.cpp
    src/silhouette_shape.cpp
  PUBLIC_DEPS celkit::core opencv_core
  PRIVATE_DEPS opencv_imgproc Eigen3::Eigen TBB::tbb)
