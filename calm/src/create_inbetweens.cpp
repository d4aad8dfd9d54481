#include <celkit/calm/create_inbetweens.h>

#include <algorithm>
#include <map>

#include <celkit/core/error.h>
#include <celkit/tween/stroke_deformation.h>
#include <celkit/tween/stroke_tween.h>

namespace celkit::calm {
namespace {

// px: a shrinking or growing stroke shorter than this is not drawn.
constexpr double kShortestGrowingStroke = 0.5;
// px: a stretch of a stroke left over by its pairs and shorter than this is not drawn apart.
constexpr double kShortestRemainder = 2.0;

StrokeGraph validated(const StrokeGraph& g) {
  g.validate();
  return g;
}

// A stroke with its own nodes (one for a closed stroke): sketch strokes share none.
void add_stroke(StrokeGraph& out, const Polyline& line, const std::vector<double>& thickness, bool closed) {
  Stroke s;
  s.id = static_cast<int>(out.strokes.size());
  s.from = static_cast<int>(out.nodes.size()), s.to = closed ? s.from : s.from + 1;
  for (std::size_t i = 0; i < line.size(); ++i) s.points.push_back({line[i], thickness[i]});
  out.nodes.push_back({s.from, line.front(), {}});
  if (!closed) out.nodes.push_back({s.to, line.back(), {}});
  out.strokes.push_back(std::move(s));
}

// The stretch of a stroke between two positions along it, as a stroke of its own.
Stroke stroke_piece(const Stroke& s, double from, double to) {
  const std::vector<double> w = stroke_thickness(s);
  std::vector<double> piece_w;
  const Polyline line = polyline_piece(stroke_polyline(s), from, to, &w, &piece_w);
  Stroke out;
  out.id = s.id, out.from = 0, out.to = 1;
  for (std::size_t i = 0; i < line.size(); ++i) out.points.push_back({line[i], piece_w[i]});
  return out;
}

bool whole(const Stroke& s, double from, double to) {
  const double last = static_cast<double>(s.points.size() - 1);
  return std::min(from, to) == 0 && std::max(from, to) == last;
}

using Spans = std::map<int, std::vector<std::pair<double, double>>>;  // stretches, by stroke id

// The stretches of each stroke of `frame` that no pair covers (positions along the stroke, as
// in StrokeCorrespondence), as strokes of their own: a stroke with no partner whole, one matched
// only in part its remainders. Remainders shorter than kShortestRemainder are covered enough.
std::vector<Stroke> uncovered_pieces(const StrokeGraph& frame, const Spans& covered) {
  std::vector<Stroke> out;
  for (const Stroke& s : frame.strokes) {
    const auto it = covered.find(s.id);
    if (it == covered.end()) {
      out.push_back(s);
      continue;
    }
    std::vector<std::pair<double, double>> spans = it->second;
    std::sort(spans.begin(), spans.end());
    double reached = 0;
    const auto gap_to = [&](double u) {
      if (u <= reached) return;
      Stroke piece = stroke_piece(s, reached, u);
      if (arc_length(stroke_polyline(piece)) >= kShortestRemainder) out.push_back(std::move(piece));
    };
    for (const auto& [from, to] : spans) {
      gap_to(from);
      reached = std::max(reached, to);
    }
    gap_to(static_cast<double>(s.points.size() - 1));
  }
  return out;
}

}  // namespace

CreateInbetweens::CreateInbetweens(const StrokeGraph& frame_1, const StrokeGraph& frame_2,
                                   const InbetweenOptions& options)
    : frame_1_(validated(frame_1)), frame_2_(validated(frame_2)) {
  motion_ = extract_motion(frame_1_, frame_2_, options.motion);  // line 4: F^1 = D(M, F1)
  correspondences_ = match_strokes(motion_.deform(frame_1_), frame_2_, options.matching);  // line 5
  Spans covered_1, covered_2;
  for (const StrokeCorrespondence& c : correspondences_) {
    const Stroke &sa = frame_1_.stroke(c.a), &sb = frame_2_.stroke(c.b);
    covered_1[c.a].emplace_back(c.a_from, c.a_to);
    covered_2[c.b].emplace_back(std::min(c.b_from, c.b_to), std::max(c.b_from, c.b_to));
    tween::CorrespondingPair resampled =
        tween::corresponding_pair(stroke_piece(sa, c.a_from, c.a_to), stroke_piece(sb, c.b_from, c.b_to), false,
                                  options.vertex_spacing, options.subdivision);
    Pair p;
    p.a = std::move(resampled.a), p.b = std::move(resampled.b);
    p.thickness_a = std::move(resampled.thickness_a), p.thickness_b = std::move(resampled.thickness_b);
    p.closed = sa.from == sa.to && sb.from == sb.to && whole(sa, c.a_from, c.a_to) && whole(sb, c.b_from, c.b_to);
    const double la = arc_length(p.a), lb = arc_length(p.b);
    const std::size_t mid = p.a.size() / 2;
    if (p.closed) {
      p.start = tween::spiral_motion(p.a.front(), p.b.front(), {{p.a[mid], p.b[mid], la, lb}});
    } else {
      p.start = tween::spiral_motion(p.a.front(), p.b.front(), {{p.a.back(), p.b.back(), la, lb}});
      p.end = tween::spiral_motion(p.a.back(), p.b.back(), {{p.a.front(), p.b.front(), la, lb}});
    }
    pairs_.push_back(std::move(p));
  }
  // What no pair covers appears or disappears: a stroke matched only in part (a stretch of it
  // against a shorter stroke) keeps its remainders, so none of it goes missing at t = 0 or 1.
  unmatched_1_ = uncovered_pieces(frame_1_, covered_1);
  unmatched_2_ = uncovered_pieces(frame_2_, covered_2);
}

StrokeGraph CreateInbetweens::at(double t) const {
  StrokeGraph out = blank_inbetween(frame_1_, frame_2_, t, "inbetween");
  for (const Pair& p : pairs_) {  // lines 7-10
    const cv::Point2d start = p.start.at(t);
    const Polyline line = p.closed ? tween::deform_closed_stroke(p.a, p.b, t, start, p.start.start, p.start.end)
                                   : tween::deform_stroke(p.a, p.b, t, start, p.end.at(t));
    std::vector<double> w(line.size());
    for (std::size_t i = 0; i < w.size(); ++i) w[i] = (1 - t) * p.thickness_a[i] + t * p.thickness_b[i];
    add_stroke(out, line, w, p.closed);
  }
  // A stroke without a counterpart cannot pop in or out without a jump in the animation: frame
  // 1's shrink to their middle as t goes to 1 and frame 2's grow from theirs, carried by the
  // motion field meanwhile (frame 2's back, the field at their own position standing for its
  // inverse).
  for (const bool first : {true, false}) {
    const double share = first ? 1 - t : t;  // of the stroke's length drawn
    for (const Stroke& s : first ? unmatched_1_ : unmatched_2_) {
      const double middle = 0.5 * static_cast<double>(s.points.size() - 1);
      const double half = share * middle;
      if (share <= 0 || (share < 1 && arc_length(stroke_polyline(s)) * share < kShortestGrowingStroke)) continue;
      const Stroke piece = share < 1 ? stroke_piece(s, middle - half, middle + half) : s;
      Polyline line = stroke_polyline(piece);
      for (auto& v : line) v += (first ? t : t - 1) * (motion_(v) - v);
      add_stroke(out, line, stroke_thickness(piece), share == 1 && s.from == s.to);
    }
  }
  out.order_strokes_ccw();
  return out;
}

}  // namespace celkit::calm
