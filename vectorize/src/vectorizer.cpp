#include <celkit/vectorize/vectorizer.h>

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include <celkit/core/median.h>
#include <celkit/core/polyline.h>
#include <celkit/vectorize/consolidation.h>
#include <celkit/vectorize/continuation.h>
#include <celkit/vectorize/cross_section.h>
#include <celkit/vectorize/ink_mask.h>
#include <celkit/vectorize/junction_placement.h>
#include <celkit/vectorize/line_appearance.h>
#include <celkit/vectorize/line_width.h>
#include <celkit/vectorize/pixel_graph.h>
#include <celkit/vectorize/thinning.h>
#include <celkit/vectorize/touching_lines.h>

namespace celkit::vectorize {
namespace {

constexpr double kWidestOverMedian = 1.5;

struct Traced {
  PixelGraph graph;
  LineWidth width;
  cv::Mat ink;  // 0/255
  double line_width = 1;  // typical_line_width()
};

// Sets to `value` every component of `mask` (connected by `connectivity`) that `pick(box, area)`
// accepts, in `ink`. Returns whether any was.
template <typename Pick>
bool set_components(cv::Mat& ink, const cv::Mat& mask, int connectivity, uchar value, Pick pick) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, connectivity, CV_32S);
  bool any = false;
  for (int k = 1; k < n; ++k) {
    const cv::Rect box(stats.at<int>(k, cv::CC_STAT_LEFT), stats.at<int>(k, cv::CC_STAT_TOP), stats.at<int>(k, cv::CC_STAT_WIDTH),
                       stats.at<int>(k, cv::CC_STAT_HEIGHT));
    if (!pick(box, stats.at<int>(k, cv::CC_STAT_AREA))) continue;
    ink(box).setTo(value, labels(box) == k);
    any = true;
  }
  return any;
}

// Pinholes: specks of paper enclosed by ink, where two lines run together (at the fork of a sharp
// V, along lines that touch) or the ink is uneven. Thinned, each becomes a loop of skeleton and
// two junctions. A hole under half a line width squared is too small to be a drawn enclosure: it
// becomes ink. Returns whether any did.
bool fill_pinholes(cv::Mat& ink, double line_width) {
  return set_components(ink, ink == 0, 4, 255, [&](cv::Rect box, int area) {
    const bool enclosed = box.x > 0 && box.y > 0 && box.br().x < ink.cols && box.br().y < ink.rows;
    return enclosed && area <= 0.5 * line_width * line_width;
  });
}

// Slivers along the frame: ink touching an edge of the image and reaching less than half a line
// width in from it is the antialiased fringe of a line just outside the frame, not a mark drawn
// in it: a drawn line that the frame cuts is cut across, and one running along the edge is a
// line width deep. They become paper. Returns whether any did.
bool clear_edge_slivers(cv::Mat& ink, double line_width) {
  const double shallow = 0.5 * line_width;
  return set_components(ink, ink, 8, 0, [&](cv::Rect box, int) {  // labelled before any is cleared
    const bool along_top_or_bottom = (box.y == 0 || box.br().y == ink.rows) && box.height < shallow;
    const bool along_a_side = (box.x == 0 || box.br().x == ink.cols) && box.width < shallow;
    return along_top_or_bottom || along_a_side;
  });
}

// Thinning never deletes the image's border pixels, so a line that runs off the frame would end in
// a bar across its cut, and its skeleton bend into one corner of it. The ink is thinned with its
// border carried on outwards (replicated, kFramePad px), which runs such a line on straight.
constexpr int kFramePad = 16;

cv::Mat thin_through_frame(const cv::Mat& ink) {
  cv::Mat padded;
  cv::copyMakeBorder(ink, padded, kFramePad, kFramePad, kFramePad, kFramePad, cv::BORDER_REPLICATE);
  return thin_ink(padded)(cv::Rect(kFramePad, kFramePad, ink.cols, ink.rows)).clone();
}

// The ink thinned and traced, its slivers along the frame cleared and its pinholes filled first.
// The line width, which decides whether a key is consolidated, is measured before the filling, as
// that decision was measured: a pencil's grain holds many pinholes, and filled, its lines read up
// to a third wider (rough 30-0: 2.81 -> 3.62 px), which would close its bundles wider.
Traced trace(const cv::Mat& scan_ink) {
  cv::Mat ink = scan_ink != 0, skeleton = thin_through_frame(ink);
  const double line_width = typical_line_width(ink, skeleton);
  const bool slivers = clear_edge_slivers(ink, line_width);
  if (fill_pinholes(ink, line_width) || slivers) skeleton = thin_through_frame(ink);
  Traced t{{}, LineWidth(ink), ink};
  t.graph = trace_skeleton(skeleton);
  t.line_width = line_width;
  return t;
}

// Gaussian smoothing of an open polyline with its ends held.
std::vector<StrokeVertex> smooth(const std::vector<StrokeVertex>& v, double sigma) {
  if (sigma <= 0 || v.size() < 3) return v;
  const int reach = static_cast<int>(std::ceil(3 * sigma));
  std::vector<StrokeVertex> out = v;
  for (std::size_t i = 1; i + 1 < v.size(); ++i) {
    // A window symmetric about i, shrunk near the ends so they pull nothing off its place.
    const int half = std::min<int>(reach, static_cast<int>(std::min(i, v.size() - 1 - i)));
    cv::Point2d sum(0, 0);
    double thick = 0, total = 0;
    for (int k = -half; k <= half; ++k) {
      const double w = std::exp(-0.5 * k * k / (sigma * sigma));
      sum += w * v[static_cast<std::size_t>(static_cast<int>(i) + k)].position;
      thick += w * v[static_cast<std::size_t>(static_cast<int>(i) + k)].thickness;
      total += w;
    }
    out[i] = {sum * (1.0 / total), thick / total};
  }
  return out;
}

// Douglas-Peucker on position and thickness together: a vertex stays if leaving it out moves
// the line by more than `tolerance` or its width by more than `width_tolerance`.
void simplify(const std::vector<StrokeVertex>& v, std::size_t a, std::size_t b, double tolerance, double width_tolerance,
              std::vector<bool>& keep) {
  if (b <= a + 1) return;
  const cv::Point2d p = v[a].position, q = v[b].position, d = q - p;
  const double len2 = d.dot(d);
  double worst = 0;
  std::size_t at = a;
  for (std::size_t i = a + 1; i < b; ++i) {
    const cv::Point2d r = v[i].position - p;
    const double s = len2 > 0 ? std::clamp(r.dot(d) / len2, 0.0, 1.0) : 0.0;
    const double off = cv::norm(r - s * d) / tolerance;
    const double width = std::abs(v[i].thickness - ((1 - s) * v[a].thickness + s * v[b].thickness)) / width_tolerance;
    if (std::max(off, width) > worst) worst = std::max(off, width), at = i;
  }
  if (worst <= 1.0) return;
  keep[at] = true;
  simplify(v, a, at, tolerance, width_tolerance, keep);
  simplify(v, at, b, tolerance, width_tolerance, keep);
}

// Indices where the polyline turns sharper than `degrees` over `reach` vertices each side, one
// per corner (the sharpest of a run).
std::vector<std::size_t> corners(const std::vector<StrokeVertex>& v, int reach, double degrees) {
  std::vector<double> turn(v.size(), 0);
  for (std::size_t i = static_cast<std::size_t>(reach); i + static_cast<std::size_t>(reach) < v.size(); ++i) {
    const cv::Point2d a = v[i].position - v[i - static_cast<std::size_t>(reach)].position;
    const cv::Point2d b = v[i + static_cast<std::size_t>(reach)].position - v[i].position;
    turn[i] = angle_between(a, b) * 180 / CV_PI;
  }
  std::vector<std::size_t> found;
  for (std::size_t i = 1; i + 1 < v.size(); ++i) {
    if (turn[i] < degrees) continue;
    std::size_t best = i;
    while (i + 1 < v.size() && turn[i + 1] >= degrees) {
      ++i;
      if (turn[i] > turn[best]) best = i;
    }
    found.push_back(best);
  }
  return found;
}

// A dot of ink thins to a lone skeleton pixel, a node without chains: it becomes a stroke of its
// own, two ends half a pixel apart, as wide as the dot.
void add_dots(const PixelGraph& g, const Traced& t, StrokeGraph& out) {
  std::vector<bool> chained(g.nodes.size(), false);
  for (const auto& c : g.chains)
    if (c.alive) chained[static_cast<std::size_t>(c.from)] = chained[static_cast<std::size_t>(c.to)] = true;
  for (std::size_t n = 0; n < g.nodes.size(); ++n) {
    if (!g.nodes[n].alive || chained[n]) continue;
    const cv::Point2d p = g.nodes[n].position;
    const double width = t.width.at(p);
    const int a = static_cast<int>(out.nodes.size());
    out.nodes.push_back({a, p - cv::Point2d(0.25, 0), {}});
    out.nodes.push_back({a + 1, p + cv::Point2d(0.25, 0), {}});
    out.strokes.push_back({static_cast<int>(out.strokes.size()), a, a + 1,
                           {{out.nodes[a].position, width}, {out.nodes[a + 1].position, width}}});
  }
}

// The graph's live chains as strokes, each chain's ends moved onto its nodes.
StrokeGraph to_strokes(const PixelGraph& g, const Traced& t, cv::Size size, const VectorizeOptions* fit) {
  StrokeGraph out;
  out.width = size.width, out.height = size.height;
  std::vector<int> id(g.nodes.size(), -1);
  const auto node_id = [&](int n, cv::Point2d at) {
    if (id[static_cast<std::size_t>(n)] < 0) {
      id[static_cast<std::size_t>(n)] = static_cast<int>(out.nodes.size());
      out.nodes.push_back({static_cast<int>(out.nodes.size()), at, {}});
    }
    return id[static_cast<std::size_t>(n)];
  };
  for (const auto& c : g.chains) {
    if (!c.alive || c.pixels.size() < 2) continue;
    std::vector<StrokeVertex> v;
    auto w = t.width.along(c.pixels);
    // Where strokes meet, the ink of all of them falls in the measuring window: no vertex of a
    // chain is taken wider than 1.5 times the chain's median width.
    const double widest = kWidestOverMedian * upper_median(w);
    for (auto& x : w) x = std::min(x, widest);
    for (std::size_t i = 0; i < c.pixels.size(); ++i) v.push_back({cv::Point2d(c.pixels[i]), w[i]});
    v.front().position = g.nodes[static_cast<std::size_t>(c.from)].position;
    v.back().position = g.nodes[static_cast<std::size_t>(c.to)].position;
    int from = node_id(c.from, v.front().position);
    const int to = node_id(c.to, v.back().position);
    std::vector<std::vector<StrokeVertex>> pieces{v};
    if (fit) {
      v = smooth(v, fit->smoothing_px);
      centre_on_ink(v, t.ink);
      v = smooth(v, fit->smoothing_px);
      const double width = v[v.size() / 2].thickness;
      pieces.clear();
      std::size_t start = 0;
      for (std::size_t at : corners(v, std::max(3, static_cast<int>(std::lround(width))), fit->corner_degrees)) {
        pieces.emplace_back(v.begin() + static_cast<long>(start), v.begin() + static_cast<long>(at) + 1);
        start = at;
      }
      pieces.emplace_back(v.begin() + static_cast<long>(start), v.end());
    }
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      auto& piece = pieces[k];
      if (fit) {
        std::vector<bool> keep(piece.size(), false);
        keep.front() = keep.back() = true;
        simplify(piece, 0, piece.size() - 1, fit->simplify_px, fit->simplify_width_px, keep);
        std::vector<StrokeVertex> kept;
        for (std::size_t i = 0; i < piece.size(); ++i)
          if (keep[i]) kept.push_back(piece[i]);
        piece = std::move(kept);
      }
      const int end = k + 1 == pieces.size() ? to : static_cast<int>(out.nodes.size());
      if (k + 1 < pieces.size()) out.nodes.push_back({end, piece.back().position, {}});  // a corner
      out.strokes.push_back({static_cast<int>(out.strokes.size()), from, end, std::move(piece)});
      from = end;
    }
  }
  add_dots(g, t, out);
  out.order_strokes_ccw();
  return out;
}

// The whole pipeline on the traced ink, with the given cleanup.
StrokeGraph fit_lines(Traced t, const VectorizeOptions& options, const CleanupOptions& cleanup) {
  merge_junctions(t.graph, t.width, cleanup);
  prune_spurs(t.graph, t.width, cleanup);
  resolve_cusps(t.graph, t.width, cleanup);
  separate_touching_lines(t.graph, t.width, t.line_width);
  close_gaps(t.graph, cleanup);
  dissolve_passing_nodes(t.graph);
  StrokeGraph graph = to_strokes(t.graph, t, t.ink.size(), &options);
  extend_free_ends(graph, t.ink);
  // The continuation compares the widths as traced, over two line widths from the node: narrowed
  // first, some of its ends would read one vertex's width there (jostc 4-0 loses a line's join).
  graph.chains = chain_strokes(graph, options.continuation);
  place_t_junctions(graph);
  narrow_junction_ends(graph);
  return graph;
}

constexpr int kMarkMarginPx = 4;  // the marks are traced in their bounding box, this much wider

cv::Rect add_margin(const cv::Rect& r, int margin, cv::Size size) {
  return cv::Rect(r.x - margin, r.y - margin, r.width + 2 * margin, r.height + 2 * margin) & cv::Rect({0, 0}, size);
}

// A graph traced in a part of the image, moved to its place in the whole, of the whole's size.
StrokeGraph shifted(StrokeGraph g, cv::Point offset, cv::Size size) {
  const cv::Point2d d(offset);
  for (StrokeNode& n : g.nodes) n.position += d;
  for (Stroke& s : g.strokes)
    for (StrokeVertex& v : s.points) v.position += d;
  g.width = size.width, g.height = size.height;
  return g;
}

// vectorize_ink() on the scan's ink, the look fitted, then the faint marks (`contrast` is the
// scan's ink_contrast()) traced in the part of the scan that holds them.
StrokeGraph vectorize_scan(const cv::Mat& image, const cv::Mat& contrast, const cv::Mat& ink, const VectorizeOptions& options,
                           VectorizeReport* report) {
  VectorizeReport r;
  // The ink's light fragments are the darker specks of faint marks (where hatches cross), traced
  // with them; in a consolidated key they go with its roughs.
  const cv::Mat fragments = options.faint.enabled ? light_fragments(contrast, ink) : cv::Mat();
  const cv::Mat lines = fragments.empty() ? ink : ink & ~fragments;
  StrokeGraph graph = vectorize_ink(lines, options, &r);
  graph.appearance = fit_line_appearance(graph, image);
  // A consolidated key is a rough drawing cleaned up: its light passes are the roughs.
  if (options.faint.enabled && !r.consolidated) {
    const cv::Mat mask = faint_mark_mask(contrast, lines, options.faint);
    if (cv::countNonZero(mask) > 0) {
      const cv::Rect box = add_margin(cv::boundingRect(mask), kMarkMarginPx, mask.size());
      VectorizeOptions marks_options = options;
      marks_options.consolidate.mode = Consolidate::Off;  // a hatch is not a bundle of passes
      StrokeGraph marks = shifted(vectorize_ink(mask(box).clone(), marks_options), box.tl(), mask.size());
      measure_faint_widths(marks, contrast, graph.appearance.darkness);
      r.faint_marks = marks.chains.size();
      append_marks(graph, marks);
    }
  }
  if (report) *report = r;
  return graph;
}

}  // namespace

double lines_per_100_widths(const StrokeGraph& graph, double line_width) {
  double length = 0;
  for (const auto& s : graph.strokes) length += arc_length(stroke_polyline(s));
  return length > 0 ? 100 * line_width * static_cast<double>(graph.chains.size()) / length : 0;
}

StrokeGraph vectorize_ink(const cv::Mat& ink, const VectorizeOptions& options, VectorizeReport* report) {
  const ConsolidateOptions& c = options.consolidate;
  VectorizeReport r;
  StrokeGraph graph;
  if (c.mode == Consolidate::On) {
    r.line_width = typical_line_width(ink);
  } else {
    Traced t = trace(ink);
    r.line_width = t.line_width;
    graph = fit_lines(std::move(t), options, options.cleanup);
    r.lines_per_100_widths = lines_per_100_widths(graph, r.line_width);
  }
  const bool sketchy = r.lines_per_100_widths > c.sketchy_lines_per_100_widths && graph.chains.size() >= c.sketchy_min_lines;
  r.consolidated = c.mode == Consolidate::On || (c.mode == Consolidate::Auto && sketchy);
  if (r.consolidated) {
    CleanupOptions cleanup = options.cleanup;
    cleanup.overshoot_px = std::max(cleanup.overshoot_px, c.overshoot_widths * r.line_width);
    // Passes closer than the gap are one band now: a short chain between two lines through it is
    // the band's uneven edge, not a drawn rung.
    cleanup.keep_rungs = false;
    graph = fit_lines(trace(close_bundles(ink, c.gap_widths * r.line_width)), options, cleanup);
  }
  if (report) *report = r;
  return graph;
}

StrokeGraph vectorize_image(const cv::Mat& image, const VectorizeOptions& options, VectorizeReport* report) {
  const cv::Mat contrast = ink_contrast(image);
  return vectorize_scan(image, contrast, threshold_ink(contrast), options, report);
}

StrokeGraph vectorize_image(const cv::Mat& image, const cv::Mat& ink, const VectorizeOptions& options,
                            VectorizeReport* report) {
  return vectorize_scan(image, ink_contrast(image), ink, options, report);
}

StrokeGraph plain_skeleton(const cv::Mat& ink) {
  const Traced t = trace(ink);
  return to_strokes(t.graph, t, ink.size(), nullptr);
}

}  // namespace celkit::vectorize
