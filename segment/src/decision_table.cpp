#include <celkit/segment/decision_table.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include <tbb/parallel_for.h>

#include <celkit/core/error.h>
#include <celkit/core/image_io.h>
#include <celkit/segment/features.h>

namespace celkit::segment {
namespace {

constexpr int kCells = DecisionTable::kCellsPerAxis;
constexpr int kDepth = 6;  // 2^6 = 64 cells per axis
static_assert(1 << kDepth == kCells);

// The cell of a unit-range value v in [0,1]: floor(64 v), with v = 1 in the last cell. An 8-bit
// value c lies in cell floor(64 c / 255), whose closed box [i/64, (i+1)/64] contains c / 255.
inline int cell_of_8bit(int c) { return std::min(kCells - 1, c * kCells / 255); }
inline int cell_of_unit(double v) { return std::clamp(static_cast<int>(v * kCells), 0, kCells - 1); }

// Bounds of the decision value over the box [lo, hi] (per axis), by interval bounds on each
// RBF term. The caller compares them with a margin for rounding.
struct Interval {
  double low, high;
};

Interval decision_bounds(const SvmClassifier& svm, const double lo[3], const double hi[3]) {
  double low = -svm.rho(), high = -svm.rho();
  const double gamma = svm.gamma();
  for (int i = 0; i < svm.support_vector_count(); ++i) {
    const double* s = svm.support_vector(i);
    double near2 = 0, far2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double below = lo[k] - s[k], above = s[k] - hi[k];
      const double near = std::max({below, above, 0.0});
      const double far = std::max(std::abs(lo[k] - s[k]), std::abs(hi[k] - s[k]));
      near2 += near * near;
      far2 += far * far;
    }
    const double a = svm.coefficient(i);
    const double kmax = std::exp(-gamma * near2), kmin = std::exp(-gamma * far2);
    if (a >= 0) {
      low += a * kmin;
      high += a * kmax;
    } else {
      low += a * kmax;
      high += a * kmin;
    }
  }
  return {low, high};
}

}  // namespace

DecisionTable::DecisionTable(const SvmClassifier& classifier)
    : classifier_(&classifier),
      cells_(static_cast<std::size_t>(kCells) * kCells * kCells, kBoundary),
      bits_((std::size_t{1} << 24) / 64, 0) {
  if (classifier.dimensions() != 3) throw InputError("a decision table needs an RGB-only model");
  double coefficient_sum = std::abs(classifier.rho());
  for (int i = 0; i < classifier.support_vector_count(); ++i) coefficient_sum += std::abs(classifier.coefficient(i));
  const double slack = 1e-9 * coefficient_sum;  // far above the rounding of the bound sums

  // Stage 1: octree with interval bounds. A box decided at any level fills its cells.
  struct Box {
    int level, x, y, z;  // cell coordinates at this level
  };
  std::vector<Box> work{{0, 0, 0, 0}};
  while (!work.empty()) {
    const Box box = work.back();
    work.pop_back();
    const double size = 1.0 / (1 << box.level);
    const double lo[3] = {box.x * size, box.y * size, box.z * size};
    const double hi[3] = {lo[0] + size, lo[1] + size, lo[2] + size};
    const Interval f = decision_bounds(classifier, lo, hi);
    const bool all_positive = f.low > slack, all_non_positive = f.high < -slack;
    if (all_positive || all_non_positive) {
      const bool character = classifier.is_character_decision(all_positive ? 1.0 : -1.0);
      const int span = kCells >> box.level;
      for (int r = box.x * span; r < (box.x + 1) * span; ++r)
        for (int g = box.y * span; g < (box.y + 1) * span; ++g)
          std::fill_n(&cells_[(static_cast<std::size_t>(r) * kCells + g) * kCells + box.z * span], span,
                      character ? kCharacter : kBackground);
    } else if (box.level < kDepth) {
      for (int child = 0; child < 8; ++child)
        work.push_back({box.level + 1, 2 * box.x + (child & 1), 2 * box.y + ((child >> 1) & 1),
                        2 * box.z + ((child >> 2) & 1)});
    }
  }

  // Stage 2: the 8-bit bit table. Decided cells are copied; boundary cells evaluated exactly.
  // Work is split by red value, so threads write disjoint words of bits_ (g, b vary in a word).
  std::atomic<std::size_t> exact{0};
  tbb::parallel_for(0, 256, [&](int r) {
    std::size_t evaluated = 0;
    const int cr = cell_of_8bit(r);
    for (int g = 0; g < 256; ++g) {
      const int cg = cell_of_8bit(g);
      for (int b = 0; b < 256; ++b) {
        const Cell cell = cell_class(cr, cg, cell_of_8bit(b));
        bool character = cell == kCharacter;
        if (cell == kBoundary) {
          const double x[3] = {unit_feature(r, 255.0), unit_feature(g, 255.0), unit_feature(b, 255.0)};
          character = classifier.is_character(x);
          ++evaluated;
        }
        if (character) {
          const std::uint32_t i = (std::uint32_t(r) << 16) | (std::uint32_t(g) << 8) | b;
          bits_[i >> 6] |= std::uint64_t{1} << (i & 63);
        }
      }
    }
    exact += evaluated;
  });
  stats_.exact_colours = exact;
  for (Cell c : cells_) ++(c == kBoundary ? stats_.boundary_cells : stats_.decided_cells);
}

template <typename T>
void DecisionTable::classify_rows(const cv::Mat& rgb, cv::Mat& mask) const {
  const double full = full_scale(rgb.depth());
  for (int y = 0; y < rgb.rows; ++y) {
    const T* p = rgb.ptr<T>(y);
    std::uint8_t* out = mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < rgb.cols; ++x, p += 3) {
      if constexpr (std::is_same_v<T, std::uint8_t>) {
        out[x] = is_character(p[0], p[1], p[2]) ? 255 : 0;
      } else {
        const double f[3] = {unit_feature(p[0], full), unit_feature(p[1], full), unit_feature(p[2], full)};
        const Cell cell = cell_class(cell_of_unit(f[0]), cell_of_unit(f[1]), cell_of_unit(f[2]));
        const bool character = cell == kBoundary ? classifier_->is_character(f) : cell == kCharacter;
        out[x] = character ? 255 : 0;
      }
    }
  }
}

cv::Mat DecisionTable::classify(const cv::Mat& rgb) const {
  CV_Assert(rgb.channels() == 3);
  cv::Mat mask(rgb.size(), CV_8U);
  switch (rgb.depth()) {
    case CV_8U: classify_rows<std::uint8_t>(rgb, mask); break;
    case CV_16U: classify_rows<std::uint16_t>(rgb, mask); break;
    case CV_32F: classify_rows<float>(rgb, mask); break;
    default: throw InputError("unsupported image depth for classification");
  }
  return mask;
}

}  // namespace celkit::segment
