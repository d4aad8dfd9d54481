#include <celkit/vectorize/touching_lines.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <celkit/core/polyline.h>

namespace celkit::vectorize {
namespace {

// Two lines that touch side by side thin to a four-way node, as two that cross at a narrow angle
// do (each line turning by less than kTouchingTurn through it either way); the touching lines'
// ink there is this many line widths thick or more, the crossing's about one.
constexpr double kTouchingTurn = 65 * CV_PI / 180;
constexpr double kTouchingWidths = 1.5;
// On lines thinner than this the ink's distance to the paper, in steps of whole pixels (its
// widths read 1, 1.8, 3, 3.5 px), cannot tell one line's width from two: they are left crossing.
constexpr double kTouchingMinWidthPx = 2.5;

// The widest line that could pass within `radius` of p (LineWidth::at, the largest there).
double thickest_near(const LineWidth& width, cv::Point2d p, double radius) {
  double widest = 0;
  const int r = static_cast<int>(std::ceil(radius));
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if (dx * dx + dy * dy <= radius * radius) widest = std::max(widest, width.at(p + cv::Point2d(dx, dy)));
  return widest;
}

}  // namespace

void separate_touching_lines(PixelGraph& g, const LineWidth& width, double line_width) {
  if (line_width < kTouchingMinWidthPx) return;
  struct End {
    std::size_t chain;
    bool at_from;
  };
  std::vector<std::vector<End>> at(g.nodes.size());
  for (std::size_t i = 0; i < g.chains.size(); ++i) {
    const PixelChain& c = g.chains[i];
    if (c.alive) at[static_cast<std::size_t>(c.from)].push_back({i, true}), at[static_cast<std::size_t>(c.to)].push_back({i, false});
  }
  const std::size_t nodes = g.nodes.size();
  for (std::size_t n = 0; n < nodes; ++n) {
    if (!g.nodes[n].alive || at[n].size() != 4) continue;
    const double reach = std::max(5.0, 3 * line_width);
    struct Arm {
      End end;
      cv::Point2d out;
      double angle;
    };
    std::vector<Arm> arms;
    for (const End& e : at[n]) {
      const cv::Point2d d = chain_leaving(g.chains[e.chain], e.at_from, reach);
      arms.push_back({e, d, std::atan2(d.y, d.x)});
    }
    std::sort(arms.begin(), arms.end(), [](const Arm& l, const Arm& r) { return l.angle < r.angle; });  // around the node
    const auto turn = [&](std::size_t i, std::size_t j) { return CV_PI - angle_between(arms[i].out, arms[j].out); };
    // Lines that cross leave their arms alternating around the node (arm 0 goes on with arm 2);
    // lines that touch leave each line's two arms neighbours (arm 0 with arm 1 or 3). Where both
    // read as straight, the lines meet at a narrow angle, and the ink decides: crossing, they
    // overlap there, about a line wide; touching, they lie side by side, two lines wide.
    const double with_1 = std::max(turn(0, 1), turn(2, 3)), with_3 = std::max(turn(0, 3), turn(1, 2));
    if (std::max(turn(0, 2), turn(1, 3)) > kTouchingTurn || std::min(with_1, with_3) > kTouchingTurn) continue;
    if (thickest_near(width, g.nodes[n].position, 0.5 * line_width) < kTouchingWidths * line_width) continue;
    const std::size_t partner = with_1 <= with_3 ? 1 : 3;
    const int own = static_cast<int>(g.nodes.size());
    g.nodes.push_back({g.nodes[n].position});
    for (std::size_t m = 1; m < 4; ++m) {
      if (m == partner) continue;
      const End& e = arms[m].end;
      (e.at_from ? g.chains[e.chain].from : g.chains[e.chain].to) = own;
    }
  }
}

}  // namespace celkit::vectorize
