#include <celkit/resequence/frame_index.h>

#include <algorithm>
#include <atomic>
#include <numeric>

#include <tbb/parallel_for.h>

namespace celkit::resequence {

FrameIndex index_frames(const std::vector<SilhouetteShape>& shapes, const ShapeFrame& frame,
                        const IndexOptions& options, const Progress& progress, FrameRows rows) {
  const std::size_t n = shapes.size();
  const std::size_t first = std::min(rows.begin, n), last = std::clamp(rows.end, first, n);
  FrameIndex index;
  index.neighbours.resize(n);
  const std::size_t k = static_cast<std::size_t>(std::max(1, options.neighbours));
  const std::size_t budget = std::max<std::size_t>(k, options.max_candidates);
  std::atomic<std::size_t> done{0}, exact{0}, proven{0};
  tbb::parallel_for(first, last, [&](std::size_t i) {
    if (!shapes[i].empty()) {
      struct Bound {
        double bound;
        int frame;
      };
      std::vector<Bound> bounds;
      bounds.reserve(n);
      for (std::size_t j = 0; j < n; ++j)
        if (j != i && !shapes[j].empty())
          bounds.push_back({hausdorff_lower_bound(shapes[i], shapes[j]), static_cast<int>(j)});
      const auto by_bound = [](const Bound& a, const Bound& b) {
        return a.bound < b.bound || (a.bound == b.bound && a.frame < b.frame);
      };
      const std::size_t visit = std::min(budget, bounds.size());
      std::partial_sort(bounds.begin(), bounds.begin() + visit, bounds.end(), by_bound);
      std::vector<Neighbour> best;
      std::size_t taken = 0;
      bool proved = true;
      for (; taken < bounds.size(); ++taken) {
        if (best.size() == k && bounds[taken].bound >= best.back().distance) break;
        if (taken == visit) {
          proved = false;
          break;
        }
        const int j = bounds[taken].frame;
        best.push_back({j, hausdorff(shapes[i], shapes[j], frame)});
        std::sort(best.begin(), best.end(), [](const Neighbour& a, const Neighbour& b) {
          return a.distance < b.distance || (a.distance == b.distance && a.frame < b.frame);
        });
        if (best.size() > k) best.pop_back();
      }
      index.neighbours[i] = std::move(best);
      exact += taken;
      proven += proved;
    }
    progress(++done, last - first);
  });
  index.exact_distances = exact;
  index.exact_frames = proven;
  return index;
}

}  // namespace celkit::resequence
