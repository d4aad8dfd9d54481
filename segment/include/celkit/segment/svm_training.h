#pragma once
// C-SVM training with an RBF kernel through libsvm (de Juan & Bodenheimer Sec. 2.1.1, 3):
// "a grid search and cross-validation on the training data is computed to find the best C and
// gamma ... and the whole training set is trained again to generate the final SVM classifier".
#include <string>
#include <vector>

namespace celkit::segment {

// Labelled feature vectors, row-major: sample i is x[i*dimensions .. (i+1)*dimensions).
struct TrainingSamples {
  int dimensions = 3;
  std::vector<double> x;
  std::vector<int> y;  // +1 = character, -1 = background
  std::size_t size() const { return y.size(); }
};

// The grid's points are cross-validated in parallel (TBB, in the caller's task arena).
struct GridSearchOptions {
  // The usual log2 grid (libsvm's guide): C = 2^-5, 2^-3, ..., 2^15; gamma = 2^3, 2^1, ..., 2^-15.
  int log2_c_min = -5, log2_c_max = 15, log2_c_step = 2;
  int log2_gamma_min = -15, log2_gamma_max = 3, log2_gamma_step = 2;
  int folds = 5;                        // stratified k-fold cross-validation
  // Every other point of the grid first, then the grid's points around the best of those
  // (libsvm's guide), instead of every point.
  bool coarse_to_fine = false;
  std::size_t max_samples_per_class = 1000;  // larger classes are subsampled (evenly, deterministic)
};

struct TrainedSvm {
  std::string libsvm_model;   // the final model, in libsvm's own text format
  double c = 0, gamma = 0;    // the chosen parameters
  double cv_accuracy = 0;     // cross-validation accuracy at (c, gamma), in [0,1]
  int folds = 0;
  int support_vectors = 0;
  int character_samples = 0;  // samples used (after subsampling)
  int background_samples = 0;
};

// Runs the grid search and the final training. Ties in cross-validation accuracy go to the
// model with fewer support vectors (Vapnik's leave-one-out bound, nSV / l), then smaller C,
// then smaller gamma. Throws InputError if a class has no sample or fewer samples than folds.
TrainedSvm train_svm(const TrainingSamples& samples, const GridSearchOptions& options = {});

}  // namespace celkit::segment
