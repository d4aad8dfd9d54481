#pragma once
// The SVM decision on colour, tabulated. For RGB features the classifier
// is a fixed function of a pixel's colour, so it is computed once per model:
//  1. Octree over the unit RGB cube down to 64^3 cells. For each box, interval bounds on every
//     RBF term, exp(-gamma d_max^2) <= k <= exp(-gamma d_min^2), bound the decision value over
//     the whole (continuous) box; a box whose bound excludes zero has one class everywhere.
//  2. Cells whose bound straddles zero are "boundary" cells: every 8-bit colour in them is
//     evaluated. The RBF kernel factors over the channels, so one red value's 256 x 256 (g, b)
//     decision values are one matrix product of per-channel kernel tables (no exp per colour);
//     a colour whose value lies within the rounding slack of zero is evaluated again in
//     libsvm's own arithmetic (SvmClassifier::decision).
// The result: an exact 2^24-entry bit table for 8-bit images, and for 16-bit and float images
// the 64^3 cell classes with an exact per-pixel evaluation in boundary cells only.
#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <celkit/segment/svm_classifier.h>

namespace celkit::segment {

class DecisionTable {
 public:
  // Builds the table, in parallel (TBB, in the caller's task arena). The classifier must have 3
  // dimensions (RGB) and outlive the table. Throws InputError otherwise.
  explicit DecisionTable(const SvmClassifier& classifier);

  // Class of one 8-bit colour: exactly what the classifier says.
  bool is_character(std::uint8_t r, std::uint8_t g, std::uint8_t b) const {
    const std::uint32_t i = (std::uint32_t{r} << 16) | (std::uint32_t{g} << 8) | b;
    return (bits_[i >> 6] >> (i & 63)) & 1u;
  }

  // Mask of an RGB image (3 channels, CV_8U, CV_16U or CV_32F): CV_8U, 255 = character.
  cv::Mat classify(const cv::Mat& rgb) const;

  struct Stats {
    int decided_cells = 0;          // 64^3 cells of one class throughout
    int boundary_cells = 0;         // cells the decision surface may cross
    std::size_t exact_colours = 0;  // 8-bit colours evaluated in libsvm's arithmetic while building
  };
  const Stats& stats() const { return stats_; }

  static constexpr int kCellsPerAxis = 64;

 private:
  enum Cell : std::uint8_t { kBackground = 0, kCharacter = 1, kBoundary = 2 };
  Cell cell_class(int cr, int cg, int cb) const { return cells_[(cr * kCellsPerAxis + cg) * kCellsPerAxis + cb]; }
  void decide_cells(double slack);   // stage 1 (see the top of this file)
  void tabulate_8bit(double slack);  // stage 2
  template <typename T>
  void classify_rows(const cv::Mat& rgb, cv::Mat& mask) const;

  const SvmClassifier* classifier_;
  std::vector<Cell> cells_;            // 64^3 cell classes
  std::vector<std::uint64_t> bits_;    // 2^24 bits, index (r << 16) | (g << 8) | b
  Stats stats_;
};

}  // namespace celkit::segment
