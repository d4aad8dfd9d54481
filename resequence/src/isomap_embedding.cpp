#include <celkit/resequence/isomap_embedding.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <tbb/parallel_for.h>

namespace celkit::resequence {
namespace {

// Max-min landmarks: the component's first frame, then each time the frame farthest from all
// chosen; the rows of squared geodesic distances from each landmark to every member, and which
// members the landmarks are.
Eigen::MatrixXd landmark_distances(const NeighbourGraph& graph, const std::vector<int>& members, int count,
                                   std::vector<std::size_t>& landmarks) {
  Eigen::MatrixXd squared(count, members.size());
  std::vector<double> nearest(members.size(), kUnreachable);
  landmarks.assign(1, 0);
  for (int l = 0; l < count; ++l) {
    const std::vector<double> d = geodesic_distances(graph, members[landmarks[l]]);
    std::size_t farthest = 0;
    for (std::size_t m = 0; m < members.size(); ++m) {
      squared(l, m) = d[members[m]] * d[members[m]];
      nearest[m] = std::min(nearest[m], d[members[m]]);
      if (nearest[m] > nearest[farthest]) farthest = m;
    }
    if (l + 1 < count) landmarks.push_back(farthest);
  }
  return squared;
}

// Classical MDS of the landmarks and the triangulation of every member: x = -1/2 L# (delta - mean delta).
void embed_component(const NeighbourGraph& graph, const std::vector<int>& members, const IsomapOptions& options,
                     std::vector<cv::Point2d>& position) {
  const int count = static_cast<int>(std::min<std::size_t>(members.size(), std::max(2, options.landmarks)));
  if (members.size() == 1) {
    position[members[0]] = {0, 0};
    return;
  }
  std::vector<std::size_t> landmarks;
  const Eigen::MatrixXd squared = landmark_distances(graph, members, count, landmarks);
  Eigen::MatrixXd among(count, count);
  for (int l = 0; l < count; ++l) among.col(l) = squared.col(static_cast<Eigen::Index>(landmarks[l]));
  const Eigen::MatrixXd centring =
      Eigen::MatrixXd::Identity(count, count) - Eigen::MatrixXd::Constant(count, count, 1.0 / count);
  const Eigen::MatrixXd b = -0.5 * centring * among * centring;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(b);
  const Eigen::VectorXd mean = among.rowwise().mean();
  Eigen::MatrixXd pseudo(2, count);  // rows v_i / sqrt(lambda_i), largest first
  for (int i = 0; i < 2; ++i) {
    const double lambda = eigen.eigenvalues()(count - 1 - i);
    Eigen::VectorXd v = eigen.eigenvectors().col(count - 1 - i);
    if (v(0) > 0) v = -v;  // one sign, so reruns draw the same map
    const bool kept = lambda > 1e-9 * std::max(1.0, eigen.eigenvalues().cwiseAbs().maxCoeff());
    if (kept)
      pseudo.row(i) = (v / std::sqrt(lambda)).transpose();
    else
      pseudo.row(i).setZero();
  }
  const Eigen::MatrixXd x = -0.5 * pseudo * (squared.colwise() - mean);
  for (std::size_t m = 0; m < members.size(); ++m) position[members[m]] = {x(0, m), x(1, m)};
}

}  // namespace

Embedding isomap_embedding(const NeighbourGraph& graph, const IsomapOptions& options) {
  Embedding embedding;
  embedding.component = connected_components(graph);
  embedding.position.assign(graph.size(), {0, 0});
  embedding.components = graph.size() ? *std::max_element(embedding.component.begin(), embedding.component.end()) + 1 : 0;
  std::vector<std::vector<int>> members(embedding.components);
  for (std::size_t i = 0; i < graph.size(); ++i) members[embedding.component[i]].push_back(static_cast<int>(i));
  tbb::parallel_for(0, embedding.components, [&](int c) { embed_component(graph, members[c], options, embedding.position); });
  // Side by side, left to right in component order, a tenth of the widest apart.
  double x = 0, widest = 0;
  std::vector<cv::Rect2d> boxes(embedding.components);
  for (int c = 0; c < embedding.components; ++c) {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (int i : members[c]) {
      x0 = std::min(x0, embedding.position[i].x), x1 = std::max(x1, embedding.position[i].x);
      y0 = std::min(y0, embedding.position[i].y), y1 = std::max(y1, embedding.position[i].y);
    }
    boxes[c] = {x0, y0, x1 - x0, y1 - y0};
    widest = std::max(widest, x1 - x0);
  }
  for (int c = 0; c < embedding.components; ++c) {
    const cv::Point2d shift(x - boxes[c].x, -boxes[c].y - boxes[c].height / 2);
    for (int i : members[c]) embedding.position[i] += shift;
    x += boxes[c].width + std::max(1.0, 0.1 * widest);
  }
  return embedding;
}

}  // namespace celkit::resequence
