#include <celkit/segment/svm_classifier.h>

#include <cmath>

#include <libsvm/svm.h>

#include <celkit/core/error.h>

#include "libsvm_text.h"

namespace celkit::segment {

constexpr int kMaxDimensions = 7;

struct SvmClassifier::LibsvmModel {
  svm_model* model = nullptr;
  ~LibsvmModel() { svm_free_and_destroy_model(&model); }
};

SvmClassifier::SvmClassifier(const std::string& libsvm_model, int dimensions)
    : model_(std::make_unique<LibsvmModel>()), dimensions_(dimensions) {
  if (dimensions < 1 || dimensions > kMaxDimensions) throw InputError("unsupported feature count");
  silence_libsvm();
  model_->model = libsvm_model_from_text(libsvm_model);
  const svm_model* m = model_->model;
  if (!m) throw InputError("the model's libsvm text cannot be parsed");
  if (m->param.svm_type != C_SVC || m->param.kernel_type != RBF || m->nr_class != 2)
    throw InputError("the model is not a two-class C-SVC with an RBF kernel");
  gamma_ = m->param.gamma;
  rho_ = m->rho[0];
  // libsvm predicts its first label when the decision value is positive.
  character_if_positive_ = m->label[0] == 1;
  for (int i = 0; i < m->l; ++i)
    for (const svm_node* n = m->SV[i]; n->index != -1; ++n)
      if (n->index < 1 || n->index > dimensions_)
        throw InputError("the model's support vectors do not match its feature set");
  support_vectors_.assign(static_cast<std::size_t>(m->l) * dimensions_, 0.0);
  coefficients_.resize(m->l);
  for (int i = 0; i < m->l; ++i) {
    for (const svm_node* n = m->SV[i]; n->index != -1; ++n)
      support_vectors_[static_cast<std::size_t>(i) * dimensions_ + n->index - 1] = n->value;
    coefficients_[i] = m->sv_coef[0][i];
  }
}

SvmClassifier::~SvmClassifier() = default;
SvmClassifier::SvmClassifier(SvmClassifier&&) noexcept = default;
SvmClassifier& SvmClassifier::operator=(SvmClassifier&&) noexcept = default;

double SvmClassifier::decision(const double* x) const {
  // Same terms, order and precision as libsvm's k_function (RBF) and svm_predict_values.
  double sum = 0;
  const double* sv = support_vectors_.data();
  for (std::size_t i = 0; i < coefficients_.size(); ++i, sv += dimensions_) {
    double d2 = 0;
    for (int k = 0; k < dimensions_; ++k) {
      const double d = x[k] - sv[k];
      d2 += d * d;
    }
    sum += coefficients_[i] * std::exp(-gamma_ * d2);
  }
  return sum - rho_;
}

bool SvmClassifier::predict_libsvm(const double* x) const {
  svm_node nodes[kMaxDimensions + 1];
  for (int k = 0; k < dimensions_; ++k) nodes[k] = {k + 1, x[k]};
  nodes[dimensions_] = {-1, 0};
  return svm_predict(model_->model, nodes) == 1.0;
}

}  // namespace celkit::segment
