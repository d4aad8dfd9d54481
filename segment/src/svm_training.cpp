#include <celkit/segment/svm_training.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <random>

#include <libsvm/svm.h>
#include <tbb/parallel_for.h>

#include <celkit/core/error.h>

#include "libsvm_text.h"

namespace celkit::segment {
namespace {

// Dense libsvm node lists for every sample (one terminator each), kept alive for svm_train,
// whose model points into them.
struct NodeTable {
  int dimensions;
  std::vector<svm_node> nodes;
  NodeTable(const TrainingSamples& s, const std::vector<std::size_t>& rows) : dimensions(s.dimensions) {
    nodes.reserve(rows.size() * (dimensions + 1));
    for (std::size_t r : rows) {
      for (int k = 0; k < dimensions; ++k) nodes.push_back({k + 1, s.x[r * dimensions + k]});
      nodes.push_back({-1, 0.0});
    }
  }
  svm_node* row(std::size_t i) { return &nodes[i * (dimensions + 1)]; }
};

svm_parameter rbf_parameters(double c, double gamma) {
  svm_parameter p{};
  p.svm_type = C_SVC;
  p.kernel_type = RBF;
  p.gamma = gamma;
  p.C = c;
  p.cache_size = 64;
  p.eps = 1e-3;
  p.shrinking = 1;
  p.probability = 0;
  return p;
}

struct Fit {
  svm_model* model = nullptr;
  ~Fit() { svm_free_and_destroy_model(&model); }
};

struct GridResult {
  int log2_c = 0, log2_gamma = 0;
  int correct = 0;
  double mean_support_vectors = 0;
  bool pruned = false;  // stopped early: more errors than a point already done
};

// Rows kept per class: all, or `limit` spread evenly over the class.
std::vector<std::size_t> subsample(const TrainingSamples& s, std::size_t limit) {
  std::vector<std::size_t> kept;
  for (int label : {+1, -1}) {
    std::vector<std::size_t> rows;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.y[i] == label) rows.push_back(i);
    const std::size_t n = std::min(rows.size(), limit);
    for (std::size_t j = 0; j < n; ++j) kept.push_back(rows[j * rows.size() / n]);
  }
  return kept;
}

// Stratified fold of each kept row: shuffled within its class (fixed seed), then dealt round-robin.
std::vector<int> assign_folds(const std::vector<int>& y, int folds) {
  std::vector<int> fold(y.size());
  std::mt19937 rng(1);
  for (int label : {+1, -1}) {
    std::vector<std::size_t> rows;
    for (std::size_t i = 0; i < y.size(); ++i)
      if (y[i] == label) rows.push_back(i);
    std::shuffle(rows.begin(), rows.end(), rng);
    for (std::size_t j = 0; j < rows.size(); ++j) fold[rows[j]] = static_cast<int>(j % folds);
  }
  return fold;
}

// k-fold cross-validation of one grid point. It stops, marked pruned, as soon as its errors
// exceed `bound` (the fewest errors of a point already done): it can no longer be the best, so
// pruning never changes the search's choice.
GridResult cross_validate(NodeTable& table, const std::vector<int>& y, const std::vector<int>& fold, int folds,
                          int log2_c, int log2_gamma, const std::atomic<int>& bound) {
  GridResult result{log2_c, log2_gamma, 0, 0};
  const svm_parameter param = rbf_parameters(std::ldexp(1.0, log2_c), std::ldexp(1.0, log2_gamma));
  std::vector<double> labels;
  std::vector<svm_node*> rows;
  int errors = 0;
  for (int f = 0; f < folds; ++f) {
    labels.clear();
    rows.clear();
    for (std::size_t i = 0; i < y.size(); ++i)
      if (fold[i] != f) {
        labels.push_back(y[i]);
        rows.push_back(table.row(i));
      }
    svm_problem problem{static_cast<int>(labels.size()), labels.data(), rows.data()};
    Fit fit;
    fit.model = svm_train(&problem, &param);
    result.mean_support_vectors += fit.model->l / static_cast<double>(folds);
    for (std::size_t i = 0; i < y.size(); ++i)
      if (fold[i] == f) (svm_predict(fit.model, table.row(i)) == y[i] ? result.correct : errors) += 1;
    if (errors > bound.load()) {
      result.pruned = true;
      return result;
    }
  }
  return result;
}

// Higher accuracy first; then fewer support vectors, smaller C, smaller gamma.
bool better(const GridResult& a, const GridResult& b) {
  if (a.correct != b.correct) return a.correct > b.correct;
  if (a.mean_support_vectors != b.mean_support_vectors) return a.mean_support_vectors < b.mean_support_vectors;
  if (a.log2_c != b.log2_c) return a.log2_c < b.log2_c;
  return a.log2_gamma < b.log2_gamma;
}

// The grid's (log2 C, log2 gamma) points, every `spacing`-th along each axis.
std::vector<std::pair<int, int>> grid_points(const GridSearchOptions& o, int spacing) {
  std::vector<std::pair<int, int>> grid;
  for (int lc = o.log2_c_min; lc <= o.log2_c_max; lc += spacing * o.log2_c_step)
    for (int lg = o.log2_gamma_max; lg >= o.log2_gamma_min; lg -= spacing * o.log2_gamma_step) grid.emplace_back(lc, lg);
  return grid;
}

// Cross-validates every point (in parallel) and appends the results of those not pruned.
// `bound` holds the fewest errors of any point done so far.
void cross_validate_all(const std::vector<std::pair<int, int>>& points, NodeTable& table, const std::vector<int>& y,
                        const std::vector<int>& fold, int folds, std::atomic<int>& bound,
                        std::vector<GridResult>& results) {
  std::vector<GridResult> found(points.size());
  const int samples = static_cast<int>(y.size());
  tbb::parallel_for(std::size_t{0}, points.size(), [&](std::size_t i) {
    found[i] = cross_validate(table, y, fold, folds, points[i].first, points[i].second, bound);
    if (found[i].pruned) return;
    for (int errors = samples - found[i].correct, seen = bound.load();
         errors < seen && !bound.compare_exchange_weak(seen, errors);) {
    }
  });
  for (const GridResult& r : found)
    if (!r.pruned) results.push_back(r);
}

// The grid search (libsvm's guide). Every other point first, which gives the pruning bound
// early; then either the rest of the grid (the full search: the same choice as cross-validating
// every point to the end) or, coarse to fine, only the points around the coarse grid's best.
GridResult search_grid(const GridSearchOptions& o, NodeTable& table, const std::vector<int>& y,
                       const std::vector<int>& fold, int folds) {
  std::vector<GridResult> results;
  std::atomic<int> bound{static_cast<int>(y.size())};
  const std::vector<std::pair<int, int>> coarse_points = grid_points(o, 2);
  cross_validate_all(coarse_points, table, y, fold, folds, bound, results);
  const GridResult coarse = *std::min_element(results.begin(), results.end(), better);
  std::vector<std::pair<int, int>> next;
  for (const auto& [lc, lg] : grid_points(o, 1)) {
    const bool coarse_point = std::find(coarse_points.begin(), coarse_points.end(), std::pair{lc, lg}) != coarse_points.end();
    const bool near = std::abs(lc - coarse.log2_c) <= o.log2_c_step && std::abs(lg - coarse.log2_gamma) <= o.log2_gamma_step;
    if (!coarse_point && (near || !o.coarse_to_fine)) next.emplace_back(lc, lg);
  }
  cross_validate_all(next, table, y, fold, folds, bound, results);
  return *std::min_element(results.begin(), results.end(), better);
}

}  // namespace

TrainedSvm train_svm(const TrainingSamples& samples, const GridSearchOptions& options) {
  silence_libsvm();
  const std::vector<std::size_t> kept = subsample(samples, std::max<std::size_t>(options.max_samples_per_class, 2));
  std::vector<int> y;
  for (std::size_t r : kept) y.push_back(samples.y[r]);
  const int characters = static_cast<int>(std::count(y.begin(), y.end(), +1));
  const int backgrounds = static_cast<int>(y.size()) - characters;
  if (characters < 2 || backgrounds < 2)
    throw InputError("training needs at least 2 labelled pixels of each class (character: " +
                     std::to_string(characters) + ", background: " + std::to_string(backgrounds) + ")");
  const int folds = std::clamp(options.folds, 2, std::min(characters, backgrounds));
  const std::vector<int> fold = assign_folds(y, folds);
  NodeTable table(samples, kept);

  if (grid_points(options, 1).empty()) throw InputError("the C/gamma grid is empty");
  const GridResult best = search_grid(options, table, y, fold, folds);

  TrainedSvm trained;
  trained.c = std::ldexp(1.0, best.log2_c);
  trained.gamma = std::ldexp(1.0, best.log2_gamma);
  trained.cv_accuracy = best.correct / static_cast<double>(y.size());
  trained.folds = folds;
  trained.character_samples = characters;
  trained.background_samples = backgrounds;
  std::vector<double> labels(y.begin(), y.end());
  std::vector<svm_node*> rows;
  for (std::size_t i = 0; i < y.size(); ++i) rows.push_back(table.row(i));
  svm_problem problem{static_cast<int>(y.size()), labels.data(), rows.data()};
  const svm_parameter param = rbf_parameters(trained.c, trained.gamma);
  Fit fit;
  fit.model = svm_train(&problem, &param);
  trained.support_vectors = fit.model->l;
  trained.libsvm_model = libsvm_model_text(fit.model);
  return trained;
}

}  // namespace celkit::segment
