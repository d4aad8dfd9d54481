#include <celkit/kort/kort_tween.h>

#include <algorithm>
#include <cmath>
#include <map>

#include <opencv2/core.hpp>

#include <celkit/core/error.h>

namespace celkit::kort {
namespace {

constexpr double kMinFade = 0.05;  // a fading chain drawn at less than this of its width is not drawn

const StrokeGraph& same_size(const StrokeGraph& a, const StrokeGraph& b) {
  a.validate(), b.validate();
  if (a.width != b.width || a.height != b.height) {
    throw InputError("tween: the keys differ in size (" + std::to_string(a.width) + "x" + std::to_string(a.height) +
                     " and " + std::to_string(b.width) + "x" + std::to_string(b.height) + ")");
  }
  return a;
}

// Collects strokes into a graph, one node per distinct end point, with their origins in the keys.
class GraphBuilder {
 public:
  explicit GraphBuilder(TracedInbetween& out) : out_(out) {}

  // Points with widths and, per segment, whether it is drawn: each drawn run becomes a stroke.
  // `origin` holds the points' origins in the keys, each one per point or empty.
  void add_runs(const Polyline& p, const std::vector<double>& w, const std::vector<bool>& drawn, bool closed,
                const StrokeOrigin& origin) {
    const bool all = std::all_of(drawn.begin(), drawn.end(), [](bool d) { return d; });
    std::size_t j = 0;
    while (j < drawn.size()) {
      if (!drawn[j]) {
        ++j;
        continue;
      }
      std::size_t k = j;
      while (k < drawn.size() && drawn[k]) ++k;
      Stroke s;
      s.id = static_cast<int>(out_.graph.strokes.size());
      for (std::size_t v = j; v <= k; ++v) s.points.push_back({p[v], w[v]});
      s.from = node(p[j]);
      s.to = closed && all ? s.from : node(p[k]);
      if (closed && all) s.points.back().position = s.points.front().position;
      out_.graph.strokes.push_back(std::move(s));
      StrokeOrigin& run = out_.origins.emplace_back();
      if (!origin.in_a.empty()) run.in_a.assign(origin.in_a.begin() + j, origin.in_a.begin() + k + 1);
      if (!origin.in_b.empty()) run.in_b.assign(origin.in_b.begin() + j, origin.in_b.begin() + k + 1);
      j = k;
    }
  }

  void finish() {
    out_.graph.order_strokes_ccw();
  }

 private:
  int node(cv::Point2d p) {
    const auto key = std::pair{std::llround(p.x * 1e6), std::llround(p.y * 1e6)};
    const auto it = nodes_.find(key);
    if (it != nodes_.end()) return it->second;
    const int id = static_cast<int>(out_.graph.nodes.size());
    out_.graph.nodes.push_back({id, p, {}});
    nodes_[key] = id;
    return id;
  }

  TracedInbetween& out_;
  std::map<std::pair<long long, long long>, int> nodes_;
};

// A chain without a partner, drawn at `width_scale` of its width, its origin itself in its key.
void add_chain(GraphBuilder& builder, const Chain& c, double width_scale, bool from_a) {
  std::vector<double> w = c.width;
  for (double& v : w) v *= width_scale;
  std::vector<bool> drawn(c.segment_stroke.size());
  for (std::size_t j = 0; j < drawn.size(); ++j) drawn[j] = c.segment_stroke[j] >= 0;
  StrokeOrigin origin;
  for (std::size_t j = 0; j < c.points.size(); ++j) (from_a ? origin.in_a : origin.in_b).push_back({c.points[j], c.width[j]});
  builder.add_runs(c.points, w, drawn, c.closed, origin);
}

}  // namespace

KortTween::KortTween(const StrokeGraph& a, const StrokeGraph& b, const KortTweenOptions& options)
    : a_(same_size(a, b)), b_(b), options_(options), matching_(a_, b_, options.matching) {
  sample_matches();
  if (options.skeletal) attach_skeleton(*options.skeletal);
}

// Vertices at most vertex_spacing apart along the longer of the two chains' covered stretches.
void KortTween::sample_matches() {
  for (const ChainMatch& m : matching_.matches()) {
    const ChainPair pair = matching_.pair(m);
    const Configuration& x = m.configuration;
    const double first = x.paths.front().alpha, last = x.paths.back().alpha;
    const double longest = std::max(pair.a().length() * (last - first), pair.b().length() * (x.paths.back().beta - x.paths.front().beta));
    const int count = std::max(3, static_cast<int>(std::ceil(longest / options_.vertex_spacing)) + 1);
    Samples& out = samples_.emplace_back();
    for (int j = 0; j < count; ++j) out.s.push_back(first + (last - first) * j / (count - 1));
  }
}

// Every match's samples and their partners become corresponding vertices, a run per key A
// stroke (an invisible join stays with the run it continues).
void KortTween::attach_skeleton(const tween::SkeletalOptions& options) {
  std::vector<Polyline> along_a, along_b;
  for (std::size_t k = 0; k < samples_.size(); ++k) {
    const ChainMatch& m = matching_.matches()[k];
    const ChainPair pair = matching_.pair(m);
    const std::vector<double>& s = samples_[k].s;
    int stroke = -1;
    for (std::size_t j = 0; j < s.size(); ++j) {
      const int here = j + 1 < s.size() ? pair.a().stroke_at(pair.chain_a(m.configuration, 0.5 * (s[j] + s[j + 1]))) : stroke;
      const bool start = j == 0 || (here >= 0 && here != stroke && j + 1 < s.size());
      if (start) {
        if (j > 0) along_a.back().push_back(pair.point_a(m.configuration, s[j])), along_b.back().push_back(pair.point_b(m.configuration, pair.map(m.configuration, s[j])));
        samples_[k].runs.push_back(along_a.size());
        along_a.emplace_back(), along_b.emplace_back(), run_strokes_.push_back(here);
        stroke = here;
      }
      along_a.back().push_back(pair.point_a(m.configuration, s[j]));
      along_b.back().push_back(pair.point_b(m.configuration, pair.map(m.configuration, s[j])));
    }
  }
  std::vector<tween::CorrespondingStroke> runs;
  for (std::size_t r = 0; r < along_a.size(); ++r) runs.push_back({run_strokes_[r], &along_a[r], &along_b[r]});
  const Frame &fa = matching_.graph_a().frame_at(-1), &fb = matching_.graph_b().frame_at(-1);
  const cv::Matx22d motion = frame_motion(fa, fb);
  const cv::Vec2d shift = cv::Vec2d(fb.centre.x, fb.centre.y) - motion * cv::Vec2d(fa.centre.x, fa.centre.y);
  const cv::Matx23d global(motion(0, 0), motion(0, 1), shift[0], motion(1, 0), motion(1, 1), shift[1]);
  skeletal_.emplace(options, runs, global);
}

Polyline KortTween::skeletal_points(const Samples& samples, double t) const {
  Polyline out;
  for (std::size_t r : samples.runs) {
    const Polyline run = skeletal_->stroke_at(r, t);
    out.insert(out.end(), run.begin() + (out.empty() ? 0 : 1), run.end());
  }
  return out;
}

StrokeGraph KortTween::at(double t) const { return traced(t).graph; }

TracedInbetween KortTween::traced(double t) const {
  TracedInbetween out{blank_inbetween(a_, b_, t, "tween"), {}};
  GraphBuilder builder(out);
  for (std::size_t k = 0; k < samples_.size(); ++k) {
    const ChainMatch& m = matching_.matches()[k];
    const ChainPair pair = matching_.pair(m);
    Configuration x = m.configuration;
    if (options_.linear)
      for (AnimationPath& p : x.paths) p.control = 0.5 * (pair.point_a(x, p.alpha) + pair.point_b(x, p.beta));
    const std::vector<double>& samples = samples_[k].s;
    const std::size_t count = samples.size();
    Polyline points;
    if (skeletal_) points = skeletal_points(samples_[k], t);
    else pair.inbetweens(x, samples, t, points);
    std::vector<double> width(count);
    std::vector<bool> drawn(count - 1);
    StrokeOrigin origin;
    for (std::size_t j = 0; j < count; ++j) {
      const double s = samples[j], beta = pair.map(x, s);
      const double wa = pair.a().width_at(pair.chain_a(x, s)), wb = pair.b().width_at(pair.chain_b(x, beta));
      width[j] = (1 - t) * wa + t * wb;
      origin.in_a.push_back({pair.point_a(x, s), wa});
      origin.in_b.push_back({pair.point_b(x, beta), wb});
      if (j + 1 == count) break;
      const double mid = 0.5 * (samples[j] + samples[j + 1]);
      drawn[j] = t < 0.5 ? pair.a().stroke_at(pair.chain_a(x, mid)) >= 0 : pair.b().stroke_at(pair.chain_b(x, pair.map(x, mid))) >= 0;
    }
    builder.add_runs(points, width, drawn, pair.a().closed && pair.b().closed, origin);
  }
  // What has no partner: whole unassigned chains, and the uncovered ends of matched ones.
  const bool fade = options_.unassigned == Unassigned::fade;
  const bool draw_a = fade ? 1 - t >= kMinFade : t < 0.5, draw_b = fade ? t >= kMinFade : t >= 0.5;
  const double scale_a = fade ? 1 - t : 1.0, scale_b = fade ? t : 1.0;
  for (const Chain& c : matching_.unpartnered_a())
    if (draw_a) add_chain(builder, c, scale_a, true);
  for (const Chain& c : matching_.unpartnered_b())
    if (draw_b) add_chain(builder, c, scale_b, false);
  builder.finish();
  return out;
}

std::vector<Polyline> KortTween::trajectories(int samples) const {
  std::vector<Polyline> out;
  for (const ChainMatch& m : matching_.matches()) {
    const ChainPair pair = matching_.pair(m);
    for (std::size_t i = 0; i < m.configuration.paths.size(); ++i) {
      Polyline path;
      for (int k = 0; k < samples; ++k) path.push_back(pair.path(m.configuration, i, static_cast<double>(k) / (samples - 1)));
      if (cv::norm(path.back() - path.front()) >= 0.5) out.push_back(std::move(path));
    }
  }
  return out;
}

}  // namespace celkit::kort
