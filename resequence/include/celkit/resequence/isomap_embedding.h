#pragma once
// Isomap (Tenenbaum, de Silva & Langford 2000), the embedding de Juan & Bodenheimer's [dJB04]
// re-sequence in: geodesic distances over the neighbour graph, then classical MDS. Landmark
// MDS (de Silva & Tenenbaum 2003) keeps it linear in the frames: geodesics are taken from
// `landmarks` frames chosen far apart (max-min), MDS embeds those, and every frame is placed by
// distance-based triangulation from them. With as many landmarks as frames it is classical MDS.
// Each connected component is embedded on its own and the components are laid side by side.
#include <vector>

#include <opencv2/core/types.hpp>

#include <celkit/resequence/neighbour_graph.h>

namespace celkit::resequence {

struct IsomapOptions {
  int landmarks = 200;  // geodesic sources per component at most
};

struct Embedding {
  std::vector<cv::Point2d> position;  // per frame, frame pixels of geodesic distance
  std::vector<int> component;         // per frame (neighbour_graph.h numbering)
  int components = 0;
};

Embedding isomap_embedding(const NeighbourGraph& graph, const IsomapOptions& options = {});

}  // namespace celkit::resequence
