#pragma once
// A trained libsvm model ready to classify feature vectors. Two paths that agree:
//  - predict_libsvm(): libsvm's own svm_predict, the paper's per-pixel method (the reference);
//  - decision(): the same decision function evaluated here, term by term in the same order and
//    precision as libsvm, with the support vectors laid out densely (no sparse node lists).
#include <memory>
#include <string>
#include <vector>

namespace celkit::segment {

class SvmClassifier {
 public:
  // Parses a libsvm model text (two-class C-SVC, RBF kernel) over feature vectors of
  // `dimensions` values (1..7). Throws InputError otherwise.
  SvmClassifier(const std::string& libsvm_model, int dimensions);
  ~SvmClassifier();
  SvmClassifier(SvmClassifier&&) noexcept;
  SvmClassifier& operator=(SvmClassifier&&) noexcept;

  int dimensions() const { return dimensions_; }

  // libsvm's decision value sum_i coef_i exp(-gamma |x - sv_i|^2) - rho for x[0..dimensions).
  double decision(const double* x) const;
  // The class libsvm assigns to a decision value (it picks its first label iff value > 0).
  bool is_character_decision(double value) const { return character_if_positive_ ? value > 0 : !(value > 0); }
  bool is_character(const double* x) const { return is_character_decision(decision(x)); }
  // libsvm's svm_predict on x, for checking and for the paper's baseline.
  bool predict_libsvm(const double* x) const;

  // The decision function's parts, for tabulation: sv(i) is row i of a dense
  // support_vector_count() x dimensions() array.
  int support_vector_count() const { return static_cast<int>(coefficients_.size()); }
  const double* support_vector(int i) const { return &support_vectors_[static_cast<std::size_t>(i) * dimensions_]; }
  double coefficient(int i) const { return coefficients_[i]; }
  double rho() const { return rho_; }
  double gamma() const { return gamma_; }

 private:
  struct LibsvmModel;
  std::unique_ptr<LibsvmModel> model_;
  int dimensions_ = 0;
  std::vector<double> support_vectors_;
  std::vector<double> coefficients_;
  double rho_ = 0, gamma_ = 0;
  bool character_if_positive_ = true;
};

}  // namespace celkit::segment
