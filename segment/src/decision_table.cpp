#include <celkit/segment/decision_table.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include <Eigen/Core>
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

// Bounds of the decision value over the octree's boxes, by interval bounds on each RBF term:
// exp(-gamma far^2) <= k <= exp(-gamma near^2), near and far the box's nearest and farthest
// distances from the support vector. Both factor over the axes like the kernel itself, so each
// axis's factors are tabulated once for every interval [j, j + 1] / 2^L of every level L, and a
// box's bound on a term is a product of three table entries. The caller compares the bounds
// with a margin for rounding.
struct Interval {
  double low, high;
};

class BoxBounds {
 public:
  explicit BoxBounds(const SvmClassifier& svm) : svm_(svm) {
    const int n = svm.support_vector_count(), intervals = (2 << kDepth) - 1;
    for (int k = 0; k < 3; ++k) {
      near_[k].resize(n, intervals);
      far_[k].resize(n, intervals);
    }
    for (int level = 0; level <= kDepth; ++level) {
      const double size = 1.0 / (1 << level);
      for (int j = 0; j < 1 << level; ++j) {
        const double lo = j * size, hi = lo + size;
        for (int i = 0; i < n; ++i)
          for (int k = 0; k < 3; ++k) {
            const double s = svm.support_vector(i)[k];
            const double near = std::max({lo - s, s - hi, 0.0});
            const double far = std::max(std::abs(lo - s), std::abs(hi - s));
            near_[k](i, index(level, j)) = std::exp(-svm.gamma() * near * near);
            far_[k](i, index(level, j)) = std::exp(-svm.gamma() * far * far);
          }
      }
    }
  }

  // Bounds over the box of cell coordinates (x, y, z) at `level`.
  Interval operator()(int level, const int (&cell)[3]) const {
    double low = -svm_.rho(), high = -svm_.rho();
    const int c[3] = {index(level, cell[0]), index(level, cell[1]), index(level, cell[2])};
    for (int i = 0; i < svm_.support_vector_count(); ++i) {
      const double kmax = near_[0](i, c[0]) * near_[1](i, c[1]) * near_[2](i, c[2]);
      const double kmin = far_[0](i, c[0]) * far_[1](i, c[1]) * far_[2](i, c[2]);
      const double a = svm_.coefficient(i);
      low += a * (a >= 0 ? kmin : kmax);
      high += a * (a >= 0 ? kmax : kmin);
    }
    return {low, high};
  }

 private:
  static int index(int level, int j) { return (1 << level) - 1 + j; }
  const SvmClassifier& svm_;
  Eigen::MatrixXd near_[3], far_[3];  // per axis: (support vector, interval)
};

// The RBF kernel factors over the channels: exp(-gamma |x - s|^2) = prod_k exp(-gamma (x_k - s_k)^2).
// With each channel's factor tabulated at the 256 8-bit levels, the decision values of all
// 256 x 256 colours (g, b) at one red value are one matrix product,
//   D(g, b) = sum_i [coef_i e_red,i(r) e_green,i(g)] e_blue,i(b),
// with no exp per colour. Its rounding differs from libsvm's term-by-term sum by a few units in
// the last place of sum_i |coef_i|, far below the table's slack.
class ChannelKernels {
 public:
  explicit ChannelKernels(const SvmClassifier& svm) : coefficients_(svm.support_vector_count()) {
    const int n = svm.support_vector_count();
    for (int k = 0; k < 3; ++k) factors_[k].resize(n, 256);
    for (int i = 0; i < n; ++i) {
      coefficients_[i] = svm.coefficient(i);
      for (int k = 0; k < 3; ++k)
        for (int v = 0; v < 256; ++v) {
          const double d = unit_feature(v, 255.0) - svm.support_vector(i)[k];
          factors_[k](i, v) = std::exp(-svm.gamma() * d * d);
        }
    }
  }

  // D(g, b) for one red value r: the decision values without rho.
  Eigen::MatrixXd decisions_at_red(int r) const {
    const Eigen::VectorXd weights = coefficients_.cwiseProduct(factors_[0].col(r));
    const Eigen::MatrixXd green = factors_[1].transpose() * weights.asDiagonal();  // (g, i)
    return green * factors_[2];
  }

 private:
  Eigen::VectorXd coefficients_;
  Eigen::MatrixXd factors_[3];  // per channel: (support vector, 8-bit level)
};

}  // namespace

DecisionTable::DecisionTable(const SvmClassifier& classifier)
    : classifier_(&classifier),
      cells_(static_cast<std::size_t>(kCells) * kCells * kCells, kBoundary),
      bits_((std::size_t{1} << 24) / 64, 0) {
  if (classifier.dimensions() != 3) throw InputError("a decision table needs an RGB-only model");
  double coefficient_sum = std::abs(classifier.rho());
  for (int i = 0; i < classifier.support_vector_count(); ++i) coefficient_sum += std::abs(classifier.coefficient(i));
  const double slack = 1e-9 * coefficient_sum;  // far above the rounding of the bound sums
  decide_cells(slack);
  tabulate_8bit(slack);
  for (Cell c : cells_) ++(c == kBoundary ? stats_.boundary_cells : stats_.decided_cells);
}

// Stage 1: octree with interval bounds. A box decided at any level fills its cells.
void DecisionTable::decide_cells(double slack) {
  const SvmClassifier& classifier = *classifier_;
  struct Box {
    int level, x, y, z;  // cell coordinates at this level
  };
  const BoxBounds bounds(classifier);
  std::vector<Box> work{{0, 0, 0, 0}};
  while (!work.empty()) {
    const Box box = work.back();
    work.pop_back();
    const Interval f = bounds(box.level, {box.x, box.y, box.z});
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
}

// Stage 2: the 8-bit bit table. Decided cells are copied; boundary cells are evaluated.
// Work is split by red value, so threads write disjoint words of bits_ (g, b vary in a word).
void DecisionTable::tabulate_8bit(double slack) {
  const SvmClassifier& classifier = *classifier_;
  const ChannelKernels kernels(classifier);
  std::atomic<std::size_t> exact{0};
  tbb::parallel_for(0, 256, [&](int r) {
    const int cr = cell_of_8bit(r);
    // The decision values only where some cell of this red slab is undecided.
    const auto slab = cells_.begin() + static_cast<std::ptrdiff_t>(cr) * kCells * kCells;
    const bool undecided = std::find(slab, slab + kCells * kCells, kBoundary) != slab + kCells * kCells;
    const Eigen::MatrixXd values = undecided ? kernels.decisions_at_red(r) : Eigen::MatrixXd();  // (g, b), without rho
    std::size_t evaluated = 0;
    for (int g = 0; g < 256; ++g) {
      const int cg = cell_of_8bit(g);
      for (int b = 0; b < 256; ++b) {
        const Cell cell = cell_class(cr, cg, cell_of_8bit(b));
        bool character = cell == kCharacter;
        if (cell == kBoundary) {
          const double value = values(g, b) - classifier.rho();
          if (std::abs(value) > slack) {
            character = classifier.is_character_decision(value);
          } else {  // too near zero for the factored sum's rounding: libsvm's own arithmetic
            const double x[3] = {unit_feature(r, 255.0), unit_feature(g, 255.0), unit_feature(b, 255.0)};
            character = classifier.is_character(x);
            ++evaluated;
          }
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
