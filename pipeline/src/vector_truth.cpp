#include <celkit/pipeline/vector_truth.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <utility>

#include <opencv2/imgproc.hpp>

#include <celkit/core/error.h>
#include <celkit/core/chamfer.h>
#include <celkit/core/segment_crossing.h>
#include <celkit/core/svg_polylines.h>

namespace celkit::pipeline {
namespace {

constexpr double kVisibleReach = 2.0;  // px from ink that counts as visible
constexpr double kTouch = 2.0;         // px: an end this close to another line makes a T
constexpr double kBranchReach = 6.0;   // px from a junction at which a branch's direction is read
// Branches less than this angle apart are one: at kBranchReach they are under 3 px apart, inside
// one line's width of ink, so no drawing shows them as two.
const double kSameBranch = std::cos(0.5);
// Along one line, an end touches its own line only this far (px of arc) from itself: nearer, the
// line is only curving away from the end.
constexpr double kOwnLineGap = 2 * kBranchReach;
constexpr double kSample = 0.5;        // px between curve samples

std::optional<cv::Point2d> cross(cv::Point2d p, cv::Point2d p2, cv::Point2d q, cv::Point2d q2) {
  if (const auto c = segment_crossing(p, p2, q, q2)) return p + c->along_first * (p2 - p);
  return std::nullopt;
}

// Points closer than `radius` become one (their mean).
std::vector<cv::Point2d> merge_close(const std::vector<cv::Point2d>& points, double radius) {
  std::vector<cv::Point2d> out;
  std::vector<int> count;
  for (const auto& p : points) {
    bool merged = false;
    for (std::size_t k = 0; k < out.size() && !merged; ++k) {
      if (cv::norm(out[k] - p) < radius) {
        out[k] = (out[k] * count[k] + p) * (1.0 / (count[k] + 1)), ++count[k], merged = true;
      }
    }
    if (!merged) out.push_back(p), count.push_back(1);
  }
  return out;
}

// The drawing's polylines scaled onto the raster and sampled every kSample px. With `near_ink`,
// each is cut into its runs near the ink; a polyline seen whole keeps its closedness.
void add_visible_runs(const SvgPolylines& drawing, cv::Size size, const cv::Mat& near_ink, VectorTruth& truth,
                      std::vector<bool>& closed) {
  for (std::size_t k = 0; k < drawing.polylines.size(); ++k) {
    std::vector<cv::Point2d> scaled;
    for (const auto& p : drawing.polylines[k]) scaled.push_back(svg_to_pixel(drawing, p, size));
    const auto samples = sample_polyline(scaled, kSample);
    if (near_ink.empty()) {
      truth.polylines.push_back(samples);
      closed.push_back(drawing.closed[k]);
      continue;
    }
    std::vector<cv::Point2d> run;
    const auto flush = [&] {
      if (run.size() >= 2) truth.polylines.push_back(run), closed.push_back(false);
      run.clear();
    };
    for (const auto& p : samples) {
      const cv::Point q(cvRound(p.x), cvRound(p.y));
      const bool seen = q.x >= 0 && q.y >= 0 && q.x < size.width && q.y < size.height && near_ink.at<uchar>(q);
      if (seen) run.push_back(p);
      else flush();
    }
    if (run.size() == samples.size()) {
      truth.polylines.push_back(run), closed.push_back(drawing.closed[k]);
      run.clear();
    }
    flush();
  }
}


// Sample i of a line of n samples, wrapped round a closed line; -1 past an open line's ends.
long along(long i, long n, bool closed) {
  if (closed) return ((i % n) + n) % n;
  return i < 0 || i >= n ? -1 : i;
}

// Whether `p` (sample `at` of line k, or -1 for any point) lies within kTouch of a line: of
// another line anywhere, of line k only kOwnLineGap along it from `at`.
bool touches_a_line(cv::Point2d p, std::size_t k, long at, const std::vector<std::vector<cv::Point2d>>& lines) {
  const long gap = std::lround(kOwnLineGap / kSample);
  for (std::size_t m = 0; m < lines.size(); ++m)
    for (long i = 0; i < static_cast<long>(lines[m].size()); ++i)
      if ((m != k || std::abs(i - at) > gap) && cv::norm(lines[m][i] - p) <= kTouch) return true;
  return false;
}

// The direction from `origin` in which a line leaves its sample `from` going `step`: to its
// first sample kBranchReach px from `origin`; none if the line ends first.
std::optional<cv::Point2d> branch_from(const std::vector<cv::Point2d>& line, bool closed, long from, long step,
                                       cv::Point2d origin) {
  const long n = static_cast<long>(line.size());
  for (long walked = 1; walked < n; ++walked) {
    const long i = along(from + step * walked, n, closed);
    if (i < 0) return std::nullopt;
    if (const cv::Point2d d = line[i] - origin; cv::norm(d) >= kBranchReach) return d * (1.0 / cv::norm(d));
  }
  return std::nullopt;
}

// The sample nearest to `p` on the lines other than line k: (line, sample), the sample -1 if
// there is no other line.
std::pair<std::size_t, long> nearest_on_other_lines(const std::vector<std::vector<cv::Point2d>>& lines, std::size_t k,
                                                    cv::Point2d p) {
  std::pair<std::size_t, long> best{k, -1};
  for (std::size_t o = 0; o < lines.size(); ++o)
    for (long i = 0; o != k && i < static_cast<long>(lines[o].size()); ++i)
      if (best.second < 0 || cv::norm(lines[o][i] - p) < cv::norm(lines[best.first][best.second] - p)) best = {o, i};
  return best;
}

// Where a stroke that ends on another line tangentially (the stem and the line leave the end in
// one branch's direction, so the end itself shows two branches) parts from that line: as at a
// fold, at the stem's first sample more than `apart` from every other line, midway to the
// nearest. None if the end is no such tangent end, or if the stem runs along other lines to its
// own other end or to theirs (a line drawn twice, or two drawn end over end).
std::optional<cv::Point2d> tangent_parting(const std::vector<std::vector<cv::Point2d>>& lines,
                                           const std::vector<bool>& closed, std::size_t k, long at, double apart) {
  const auto& stem = lines[k];
  const long n = static_cast<long>(stem.size()), inward = at == 0 ? 1 : -1;
  const auto [m, touched] = nearest_on_other_lines(lines, k, stem[at]);
  if (touched < 0 || cv::norm(lines[m][touched] - stem[at]) > kTouch) return std::nullopt;
  const auto u = branch_from(stem, false, at, inward, stem[at]);
  const auto before = branch_from(lines[m], closed[m], touched, -1, lines[m][touched]);
  const auto after = branch_from(lines[m], closed[m], touched, 1, lines[m][touched]);
  if (!u || !before || !after || std::max(u->dot(*before), u->dot(*after)) <= kSameBranch) return std::nullopt;
  const long reach = std::lround(kBranchReach / kSample);
  for (long i = at; i >= 0 && i < n; i += inward) {
    const auto [line, nearest] = nearest_on_other_lines(lines, k, stem[i]);
    const cv::Point2d q = lines[line][nearest];
    if (cv::norm(q - stem[i]) <= apart) continue;
    // Parted where the other line ends: two lines drawn end over end, one line in the drawing.
    const bool at_its_end = !closed[line] && std::min(nearest, static_cast<long>(lines[line].size()) - 1 - nearest) < reach;
    return at_its_end ? std::nullopt : std::optional<cv::Point2d>(0.5 * (stem[i] + q));
  }
  return std::nullopt;
}

// The ends of the open polylines: free ends into truth.ends, ends that touch a line (a T, or a
// line that runs back onto itself) into `junctions`, and where a stem that ends tangentially on
// another line parts from it into `partings`.
void add_ends(const std::vector<bool>& closed, double apart, VectorTruth& truth, std::vector<cv::Point2d>& junctions,
              std::vector<cv::Point2d>& partings) {
  const auto& lines = truth.polylines;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    if (closed[k]) continue;
    const long last = static_cast<long>(lines[k].size()) - 1;
    for (const long at : {0L, last}) {
      if (!touches_a_line(lines[k][at], k, at, lines)) {
        truth.ends.push_back(lines[k][at]);
        continue;
      }
      junctions.push_back(lines[k][at]);
      if (const auto p = tangent_parting(lines, closed, k, at, apart)) partings.push_back(*p);
    }
  }
}

// Where a line, having folded back at sample `tip`, parts from its first pass: where a gap of
// paper opens between the two passes' ink, at the first sample of the return more than `apart`
// (a line width) from the first pass, midway to it; none if the line ends first (drawn over
// itself from the fold on).
std::optional<cv::Point2d> parting(const std::vector<cv::Point2d>& line, bool closed, long tip, double apart) {
  const long n = static_cast<long>(line.size());
  for (long j = 1; j < n; ++j) {
    const long back = along(tip + j, n, closed);
    if (back < 0) return std::nullopt;
    cv::Point2d partner = line[tip];  // the first pass's nearest sample, among those as far from the tip
    for (long i = 1; i <= 2 * j + 1; ++i) {
      const long out = along(tip - i, n, closed);
      if (out < 0) break;
      if (cv::norm(line[out] - line[back]) < cv::norm(partner - line[back])) partner = line[out];
    }
    if (cv::norm(partner - line[back]) > apart) return 0.5 * (line[back] + partner);
  }
  return std::nullopt;
}

// The folds of the lines: samples where a line turns back over itself, its two arms leaving
// kBranchReach px in one branch's direction (kSameBranch), as a spur drawn out and back in one
// path, or a V so sharp that its arms are one line of ink there. Of each run of such samples the
// tip is the one farthest from its arms: an end, or a junction candidate if it touches another
// line. Where the passes part is a junction: it lies between them, off both, and has three
// branches by construction.
void add_folds(const std::vector<bool>& closed, double apart, VectorTruth& truth, std::vector<cv::Point2d>& junctions,
               std::vector<cv::Point2d>& partings) {
  const long reach = std::lround(kBranchReach / kSample);
  for (std::size_t k = 0; k < truth.polylines.size(); ++k) {
    const auto& line = truth.polylines[k];
    const long n = static_cast<long>(line.size());
    long tip = -1;
    double farthest = 0;
    for (long i = 0; i <= n; ++i) {
      const long a = i < n ? along(i - reach, n, closed[k]) : -1, b = i < n ? along(i + reach, n, closed[k]) : -1;
      const cv::Point2d u = a < 0 ? cv::Point2d() : line[a] - line[i], v = b < 0 ? cv::Point2d() : line[b] - line[i];
      if (const double lengths = cv::norm(u) * cv::norm(v); lengths > 0 && u.dot(v) > kSameBranch * lengths) {
        if (const double d = cv::norm(0.5 * (u + v)); d > farthest) farthest = d, tip = i;
        continue;
      }
      if (tip < 0) continue;
      (touches_a_line(line[tip], k, tip, truth.polylines) ? junctions : truth.ends).push_back(line[tip]);
      if (const auto p = parting(line, closed[k], tip, apart)) partings.push_back(*p);
      tip = -1, farthest = 0;
    }
  }
}

// Crossings between polylines (X junctions), among segments binned in a coarse grid.
void add_crossings(const std::vector<std::vector<cv::Point2d>>& lines, std::vector<cv::Point2d>& junctions) {
  const double cell = 8;
  std::map<std::pair<int, int>, std::vector<std::pair<std::size_t, std::size_t>>> grid;
  for (std::size_t k = 0; k < lines.size(); ++k)
    for (std::size_t i = 1; i < lines[k].size(); ++i) {
      const cv::Point2d m = 0.5 * (lines[k][i] + lines[k][i - 1]);
      grid[{static_cast<int>(m.x / cell), static_cast<int>(m.y / cell)}].emplace_back(k, i);
    }
  for (const auto& [key, segments] : grid) {
    for (int dx = 0; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        if (dx == 0 && dy < 0) continue;
        const auto it = grid.find({key.first + dx, key.second + dy});
        if (it == grid.end()) continue;
        for (const auto& [ka, ia] : segments)
          for (const auto& [kb, ib] : it->second) {
            if (ka == kb || (dx == 0 && dy == 0 && ka > kb)) continue;
            const auto& a = lines[ka];
            const auto& b = lines[kb];
            if (const auto x = cross(a[ia - 1], a[ia], b[ib - 1], b[ib])) junctions.push_back(*x);
          }
      }
  }
}

// The directions in which lines leave `p`: each pass of a line within kTouch of it, followed both
// ways from the pass's nearest sample to kBranchReach px away. Directions within kSameBranch are
// one branch. A junction has three branches or more: a line drawn twice over itself, or two lines
// joined end to end (two branches), is none, though the SVG's ends touch there.
int branch_count(cv::Point2d p, const std::vector<std::vector<cv::Point2d>>& lines, const std::vector<bool>& closed) {
  std::vector<cv::Point2d> directions;
  const auto follow = [&](const std::vector<cv::Point2d>& line, bool is_closed, long from) {
    for (const long step : {-1L, 1L}) {
      const auto u = branch_from(line, is_closed, from, step, p);
      if (u && std::none_of(directions.begin(), directions.end(), [&](cv::Point2d v) { return u->dot(v) > kSameBranch; }))
        directions.push_back(*u);
    }
  };
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const auto& line = lines[k];
    long nearest = -1;  // the nearest sample of the pass being walked
    for (long i = 0; i <= static_cast<long>(line.size()); ++i) {
      const bool near = i < static_cast<long>(line.size()) && cv::norm(line[i] - p) <= kTouch;
      if (near && (nearest < 0 || cv::norm(line[i] - p) < cv::norm(line[nearest] - p))) nearest = i;
      if (!near && nearest >= 0) follow(line, closed[k], nearest), nearest = -1;
    }
  }
  return static_cast<int>(directions.size());
}

}  // namespace

VectorTruth read_vector_truth(const std::filesystem::path& svg, cv::Size size, const cv::Mat& visible_ink,
                              double line_width) {
  const SvgPolylines drawing = read_svg_polylines(svg);
  cv::Mat near_ink;
  if (!visible_ink.empty()) {
    if (visible_ink.size() != size) throw InputError(svg.string() + ": the line art's size differs from the raster's");
    cv::Mat paper_distance;
    cv::distanceTransform(visible_ink == 0, paper_distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    near_ink = paper_distance <= kVisibleReach;
  }
  VectorTruth truth;
  truth.strokes = drawing.polylines.size();
  std::vector<bool> closed;
  add_visible_runs(drawing, size, near_ink, truth, closed);
  std::vector<cv::Point2d> junctions, partings;
  const double apart = std::max(line_width, kTouch);  // centrelines this far apart have paper between
  add_ends(closed, apart, truth, junctions, partings);
  add_folds(closed, apart, truth, junctions, partings);
  add_crossings(truth.polylines, junctions);
  for (const auto& j : merge_close(junctions, kTouch))
    if (branch_count(j, truth.polylines, closed) >= 3) truth.junctions.push_back(j);
  for (const auto& p : merge_close(partings, kTouch))
    if (std::none_of(truth.junctions.begin(), truth.junctions.end(), [&](cv::Point2d j) { return cv::norm(j - p) < kTouch; }))
      truth.junctions.push_back(p);
  truth.ends = merge_close(truth.ends, kTouch);
  return truth;
}

}  // namespace celkit::pipeline
