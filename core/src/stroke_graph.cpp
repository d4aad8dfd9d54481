#include <celkit/core/stroke_graph.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include <celkit/core/error.h>
#include <celkit/core/json_io.h>

namespace celkit {
namespace {

constexpr double kMaxEdgeBlur = 8;  // px: a blur wider than this is no line's edge

// Angle counter-clockwise on screen: y points down, so it is negated.
double screen_angle(cv::Point2d d) { return std::atan2(-d.y, d.x); }

bool finite(cv::Point2d p) { return std::isfinite(p.x) && std::isfinite(p.y); }

void validate_chains(const StrokeGraph& g) {
  std::map<int, const Stroke*> by_id;
  for (const auto& s : g.strokes) by_id[s.id] = &s;
  std::set<int> chain_ids, chained;
  for (const auto& c : g.chains) {
    const std::string name = "stroke graph: chain " + std::to_string(c.id);
    if (!chain_ids.insert(c.id).second) throw InputError(name + " appears twice");
    if (c.strokes.empty()) throw InputError(name + " has no strokes");
    for (std::size_t i = 0; i < c.strokes.size(); ++i) {
      if (!by_id.count(c.strokes[i])) throw InputError(name + " names an unknown stroke");
      if (!chained.insert(c.strokes[i]).second) throw InputError(name + ": a stroke is in two chains");
      if (i == 0) continue;
      const Stroke &a = *by_id.at(c.strokes[i - 1]), &b = *by_id.at(c.strokes[i]);
      if (a.from != b.from && a.from != b.to && a.to != b.from && a.to != b.to)
        throw InputError(name + ": strokes " + std::to_string(a.id) + " and " + std::to_string(b.id) + " share no node");
    }
  }
}

}  // namespace

cv::Point2d leaving_direction(const Stroke& stroke, bool at_start, double reach) {
  const auto& p = stroke.points;
  const cv::Point2d origin = at_start ? p.front().position : p.back().position;
  cv::Point2d direction(0, 0);
  for (std::size_t k = 1; k < p.size(); ++k) {
    direction = (at_start ? p[k].position : p[p.size() - 1 - k].position) - origin;
    if (cv::norm(direction) >= reach) break;
  }
  return direction;
}

StrokeGraph blank_inbetween(const StrokeGraph& a, const StrokeGraph& b, double t, const std::string& what) {
  if (!(t >= 0 && t <= 1)) throw InputError(what + ": time " + std::to_string(t) + " is outside [0, 1]");
  StrokeGraph out;
  out.width = a.width, out.height = a.height;
  out.appearance = {(1 - t) * a.appearance.darkness + t * b.appearance.darkness,
                    (1 - t) * a.appearance.edge_blur_px + t * b.appearance.edge_blur_px};
  return out;
}

Polyline stroke_polyline(const Stroke& stroke) {
  Polyline line;
  for (const auto& v : stroke.points) line.push_back(v.position);
  return line;
}

std::vector<double> stroke_thickness(const Stroke& stroke) {
  std::vector<double> thickness;
  for (const auto& v : stroke.points) thickness.push_back(v.thickness);
  return thickness;
}

const StrokeNode& StrokeGraph::node(int id) const {
  for (const auto& n : nodes)
    if (n.id == id) return n;
  throw InputError("stroke graph: no node " + std::to_string(id));
}

const Stroke& StrokeGraph::stroke(int id) const {
  for (const auto& s : strokes)
    if (s.id == id) return s;
  throw InputError("stroke graph: no stroke " + std::to_string(id));
}

void StrokeGraph::order_strokes_ccw() {
  std::map<int, std::vector<std::pair<double, int>>> around;
  for (const auto& n : nodes) around[n.id];
  for (const auto& s : strokes) {
    if (s.points.size() < 2) continue;
    around[s.from].emplace_back(screen_angle(leaving_direction(s, true)), s.id);
    around[s.to].emplace_back(screen_angle(leaving_direction(s, false)), s.id);
  }
  for (auto& n : nodes) {
    auto& incident = around[n.id];
    std::stable_sort(incident.begin(), incident.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    n.strokes.clear();
    for (const auto& [angle, id] : incident) n.strokes.push_back(id);
  }
}

void StrokeGraph::validate() const {
  if (width <= 0 || height <= 0) throw InputError("stroke graph: width and height must be positive");
  if (static_cast<double>(width) * height > kMaxStrokeCanvasPixels) {
    throw InputError("stroke graph: " + std::to_string(width) + "x" + std::to_string(height) +
                     " is over the 100-megapixel limit for a drawing");
  }
  const auto absurd = [](cv::Point2d p) {
    return !finite(p) || std::abs(p.x) > kMaxStrokeCoordinate || std::abs(p.y) > kMaxStrokeCoordinate;
  };
  std::set<int> node_ids, stroke_ids;
  for (const auto& n : nodes) {
    if (!node_ids.insert(n.id).second) throw InputError("stroke graph: node " + std::to_string(n.id) + " appears twice");
    if (absurd(n.position)) {
      throw InputError("stroke graph: node " + std::to_string(n.id) + " is not finite or beyond 1e6 px");
    }
  }
  std::map<int, std::multiset<int>> ends;
  for (const auto& s : strokes) {
    const std::string name = "stroke graph: stroke " + std::to_string(s.id);
    if (!stroke_ids.insert(s.id).second) throw InputError(name + " appears twice");
    if (!node_ids.count(s.from) || !node_ids.count(s.to)) throw InputError(name + " ends at an unknown node");
    if (s.points.size() < 2) throw InputError(name + " has fewer than 2 points");
    for (const auto& v : s.points) {
      if (absurd(v.position) || !std::isfinite(v.thickness) || v.thickness < 0 || v.thickness > kMaxStrokeCoordinate) {
        throw InputError(name + " has a point that is not finite or beyond 1e6 px, or a thickness out of range");
      }
    }
    ends[s.from].insert(s.id);
    ends[s.to].insert(s.id);
  }
  for (const auto& n : nodes) {
    if (std::multiset<int>(n.strokes.begin(), n.strokes.end()) != ends[n.id]) {
      throw InputError("stroke graph: node " + std::to_string(n.id) + " does not list the strokes that end at it");
    }
  }
  validate_chains(*this);
  const auto& a = appearance;
  if (!(a.darkness > 0 && a.darkness <= 1) || !(a.edge_blur_px >= 0 && a.edge_blur_px <= kMaxEdgeBlur)) {
    throw InputError("stroke graph: appearance out of range (darkness in (0, 1], edge_blur_px in [0, 8])");
  }
}

StrokeGraph read_stroke_graph(const std::filesystem::path& path) {
  const nlohmann::json doc = read_json(path);
  StrokeGraph graph;
  try {
    graph.width = doc.at("width").get<int>();
    graph.height = doc.at("height").get<int>();
    for (const auto& n : doc.at("nodes")) {
      graph.nodes.push_back({n.at("id").get<int>(), {n.at("x").get<double>(), n.at("y").get<double>()},
                             n.at("strokes").get<std::vector<int>>()});
    }
    for (const auto& s : doc.at("strokes")) {
      Stroke stroke{s.at("id").get<int>(), s.at("from").get<int>(), s.at("to").get<int>(), {}};
      for (const auto& p : s.at("points")) {
        if (p.size() != 3) throw InputError("a point is not [x, y, thickness]");
        stroke.points.push_back({{p[0].get<double>(), p[1].get<double>()}, p[2].get<double>()});
      }
      graph.strokes.push_back(std::move(stroke));
    }
    if (const auto chains = doc.find("chains"); chains != doc.end())
      for (const auto& c : *chains) graph.chains.push_back({c.at("id").get<int>(), c.at("strokes").get<std::vector<int>>()});
    if (const auto a = doc.find("appearance"); a != doc.end()) {
      graph.appearance = {a->value("darkness", 1.0), a->value("edge_blur_px", 0.0)};
    }
    graph.validate();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string() + ": not a stroke graph (" + e.what() + ")");
  } catch (const InputError& e) {
    throw InputError(path.string() + ": " + e.what());
  }
  return graph;
}

void write_stroke_graph(const std::filesystem::path& path, const StrokeGraph& graph) {
  graph.validate();
  nlohmann::json nodes = nlohmann::json::array(), strokes = nlohmann::json::array();
  for (const auto& n : graph.nodes) {
    nodes.push_back({{"id", n.id}, {"x", n.position.x}, {"y", n.position.y}, {"strokes", n.strokes}});
  }
  for (const auto& s : graph.strokes) {
    nlohmann::json points = nlohmann::json::array();
    for (const auto& v : s.points) points.push_back({v.position.x, v.position.y, v.thickness});
    strokes.push_back({{"id", s.id}, {"from", s.from}, {"to", s.to}, {"points", points}});
  }
  nlohmann::json doc = {{"width", graph.width}, {"height", graph.height}, {"nodes", nodes}, {"strokes", strokes}};
  if (!graph.chains.empty()) {
    nlohmann::json& chains = doc["chains"] = nlohmann::json::array();
    for (const auto& c : graph.chains) chains.push_back({{"id", c.id}, {"strokes", c.strokes}});
  }
  if (graph.appearance != LineAppearance{}) {
    doc["appearance"] = {{"darkness", graph.appearance.darkness}, {"edge_blur_px", graph.appearance.edge_blur_px}};
  }
  write_json(path, doc);
}

std::string stroke_graph_svg(const StrokeGraph& graph) {
  std::ostringstream svg;
  svg.precision(6);
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << graph.width << "\" height=\"" << graph.height
      << "\" viewBox=\"-0.5 -0.5 " << graph.width << " " << graph.height << "\">\n";
  // The appearance (LineAppearance): the ink's grey, and its edges blurred as the raster's are.
  const int grey = static_cast<int>(std::lround(255 * (1 - graph.appearance.darkness)));
  char fill[8];
  std::snprintf(fill, sizeof fill, "#%02x%02x%02x", grey, grey, grey);
  if (graph.appearance.edge_blur_px > 0) {
    svg << "<filter id=\"edge\"><feGaussianBlur stdDeviation=\"" << graph.appearance.edge_blur_px << "\"/></filter>\n";
  }
  svg << "<g fill=\"" << fill << "\"" << (graph.appearance.edge_blur_px > 0 ? " filter=\"url(#edge)\"" : "") << ">\n";
  const auto draw = [&](const Stroke& s) {
    const auto& p = s.points;
    // Offset each vertex along the normal of its neighbouring chord, half the width each side.
    std::vector<cv::Point2d> side_a, side_b;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const cv::Point2d chord = p[std::min(i + 1, p.size() - 1)].position - p[i == 0 ? 0 : i - 1].position;
      const double length = cv::norm(chord);
      const cv::Point2d normal = length > 0 ? cv::Point2d(-chord.y, chord.x) * (1.0 / length) : cv::Point2d(0, 0);
      side_a.push_back(p[i].position + 0.5 * p[i].thickness * normal);
      side_b.push_back(p[i].position - 0.5 * p[i].thickness * normal);
    }
    svg << "<path id=\"stroke-" << s.id << "\" d=\"M" << side_a[0].x << " " << side_a[0].y;
    for (std::size_t i = 1; i < side_a.size(); ++i) svg << " L" << side_a[i].x << " " << side_a[i].y;
    for (std::size_t i = side_b.size(); i-- > 0;) svg << " L" << side_b[i].x << " " << side_b[i].y;
    svg << " Z\"/>\n";
    for (const auto* end : {&p.front(), &p.back()}) {
      svg << "<circle cx=\"" << end->position.x << "\" cy=\"" << end->position.y << "\" r=\"" << 0.5 * end->thickness
          << "\"/>\n";
    }
  };
  // Each line (chain) a group of its strokes, so that an editor selects a line as drawn; strokes
  // in no chain on their own.
  std::map<int, const Stroke*> by_id;
  for (const auto& s : graph.strokes) by_id[s.id] = &s;
  std::set<int> chained;
  for (const auto& chain : graph.chains) {
    svg << "<g id=\"line-" << chain.id << "\">\n";
    for (int id : chain.strokes)
      if (const auto it = by_id.find(id); it != by_id.end()) draw(*it->second), chained.insert(id);
    svg << "</g>\n";
  }
  for (const auto& s : graph.strokes)
    if (!chained.count(s.id)) draw(s);
  svg << "</g>\n</svg>\n";
  return svg.str();
}

}  // namespace celkit
