#include <celkit/core/svg_polylines.h>

#include <cctype>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>

#include <expat.h>

#include <celkit/core/error.h>

namespace celkit {
namespace {

// Numbers from a list such as "1.5,-2 3e-2".
std::vector<double> numbers(const std::string& text) {
  std::vector<double> out;
  const char* p = text.c_str();
  while (*p) {
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    if (end == p) {
      ++p;
      continue;
    }
    out.push_back(v);
    p = end;
  }
  return out;
}

using Attributes = std::map<std::string, std::string>;

double number_or(const Attributes& a, const std::string& name, double fallback) {
  const auto it = a.find(name);
  if (it == a.end()) return fallback;
  const auto v = numbers(it->second);
  return v.empty() ? fallback : v.front();
}

// One transform of a list, as a 3x3 matrix.
cv::Matx33d one_transform(const std::string& name, const std::vector<double>& v) {
  const std::size_t n = v.size();
  if (name == "matrix" && n == 6) return {v[0], v[2], v[4], v[1], v[3], v[5], 0, 0, 1};
  if (name == "translate" && (n == 1 || n == 2)) return {1, 0, v[0], 0, 1, n == 2 ? v[1] : 0, 0, 0, 1};
  if (name == "scale" && (n == 1 || n == 2)) return {v[0], 0, 0, 0, n == 2 ? v[1] : v[0], 0, 0, 0, 1};
  const double a = (n > 0 ? v[0] : 0) * CV_PI / 180;
  if (name == "rotate" && (n == 1 || n == 3)) {
    const double cx = n == 3 ? v[1] : 0, cy = n == 3 ? v[2] : 0, c = std::cos(a), s = std::sin(a);
    // translate(cx, cy) rotate(a) translate(-cx, -cy)
    return {c, -s, cx - c * cx + s * cy, s, c, cy - s * cx - c * cy, 0, 0, 1};
  }
  if (name == "skewX" && n == 1) return {1, std::tan(a), 0, 0, 1, 0, 0, 0, 1};
  if (name == "skewY" && n == 1) return {1, 0, 0, std::tan(a), 1, 0, 0, 0, 1};
  throw InputError("unsupported transform \"" + name + "\" with " + std::to_string(n) + " arguments");
}

// A transform list such as "translate(10 20) rotate(45, 5 5)": the product, left to right.
cv::Matx33d transform_list(const std::string& text) {
  cv::Matx33d m = cv::Matx33d::eye();
  std::size_t at = 0;
  while (true) {
    while (at < text.size() && (std::isspace(static_cast<unsigned char>(text[at])) || text[at] == ',')) ++at;
    if (at >= text.size()) return m;
    const std::size_t open = text.find('(', at), close = text.find(')', at);
    if (open == std::string::npos || close == std::string::npos || close < open)
      throw InputError("unsupported transform \"" + text + "\"");
    std::string name = text.substr(at, open - at);
    while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) name.pop_back();
    m = m * one_transform(name, numbers(text.substr(open + 1, close - open - 1)));
    at = close + 1;
  }
}

// A length in user units (px): a number with no unit or an absolute one.
double user_length(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin) return NAN;
  std::string unit(end);
  while (!unit.empty() && std::isspace(static_cast<unsigned char>(unit.back()))) unit.pop_back();
  static const std::map<std::string, double> px_per = {{"", 1},   {"px", 1},         {"pt", 4.0 / 3},    {"pc", 16},
                                                       {"in", 96}, {"cm", 96 / 2.54}, {"mm", 96 / 25.4}};
  const auto it = px_per.find(unit);
  return it == px_per.end() ? NAN : v * it->second;
}

// A basic shape (SVG 1.1 Sec. 9) as the path data it equals; empty if it draws nothing.
std::string shape_path(const std::string& name, const Attributes& a) {
  std::ostringstream d;
  d << std::setprecision(17);
  const auto n = [&](const char* key) { return number_or(a, key, 0); };
  if (name == "line") {
    d << "M" << n("x1") << "," << n("y1") << " L" << n("x2") << "," << n("y2");
  } else if (name == "polyline" || name == "polygon") {
    const auto it = a.find("points");
    const auto v = it == a.end() ? std::vector<double>{} : numbers(it->second);
    for (std::size_t k = 0; k + 1 < v.size(); k += 2) d << (k == 0 ? "M" : " L") << v[k] << "," << v[k + 1];
    if (name == "polygon" && v.size() >= 4) d << " Z";
  } else if (name == "rect") {
    const double x = n("x"), y = n("y"), w = n("width"), h = n("height");
    if (!(w > 0 && h > 0)) return {};
    double rx = number_or(a, "rx", -1), ry = number_or(a, "ry", -1);
    if (rx < 0) rx = std::max(0.0, ry);
    if (ry < 0) ry = rx;
    rx = std::min(rx, w / 2), ry = std::min(ry, h / 2);
    const auto corner = [&](double px, double py) { d << " A" << rx << "," << ry << " 0 0 1 " << px << "," << py; };
    d << "M" << x + rx << "," << y << " H" << x + w - rx;
    corner(x + w, y + ry);
    d << " V" << y + h - ry;
    corner(x + w - rx, y + h);
    d << " H" << x + rx;
    corner(x, y + h - ry);
    d << " V" << y + ry;
    corner(x + rx, y);
    d << " Z";
  } else if (name == "circle" || name == "ellipse") {
    const double cx = n("cx"), cy = n("cy");
    const double rx = name == "circle" ? n("r") : n("rx"), ry = name == "circle" ? n("r") : n("ry");
    if (!(rx > 0 && ry > 0)) return {};
    d << "M" << cx + rx << "," << cy << " A" << rx << "," << ry << " 0 0 1 " << cx - rx << "," << cy << " A" << rx << ","
      << ry << " 0 0 1 " << cx + rx << "," << cy << " Z";
  }
  return d.str();
}

bool hidden(const Attributes& a) {
  if (const auto it = a.find("display"); it != a.end() && it->second.find("none") != std::string::npos) return true;
  const auto it = a.find("style");
  if (it == a.end()) return false;
  std::string style;
  for (char c : it->second)
    if (!std::isspace(static_cast<unsigned char>(c))) style += c;
  return style.find("display:none") != std::string::npos;
}

// The document walked element by element: each element's transform and whether it is drawn.
class Reader {
 public:
  explicit Reader(double step) : step_(step) {}

  void start(const std::string& qualified, const Attributes& a) {
    const std::size_t colon = qualified.find(':');  // an "svg:" prefix names SVG's elements too
    const std::string name = colon == std::string::npos ? qualified : qualified.substr(colon + 1);
    if (stack_.empty()) {
      if (name != "svg") throw InputError("no <svg> element");
      read_view_box(a);
    }
    const auto t = a.find("transform");
    const cv::Matx33d m = (stack_.empty() ? cv::Matx33d::eye() : stack_.back().transform) *
                          (t == a.end() ? cv::Matx33d::eye() : transform_list(t->second));
    static const std::set<std::string> undrawn = {"defs", "symbol", "clipPath", "mask", "marker", "pattern"};
    const bool drawn = (stack_.empty() || stack_.back().drawn) && !undrawn.count(name) && !hidden(a);
    stack_.push_back({m, drawn});
    if (!drawn) return;
    if (name == "use") throw InputError("<use> is not read: draw its target in place");
    std::string data;
    if (name == "path") {
      const auto d = a.find("d");
      if (d != a.end()) data = d->second;
    } else {
      data = shape_path(name, a);
    }
    if (data.empty()) return;
    for (SvgSubpath& s : flatten_path_data(data, m.get_minor<2, 3>(0, 0), step_, points_)) {
      out_.polylines.push_back(std::move(s.points));
      out_.closed.push_back(s.closed);
    }
  }
  void end() { stack_.pop_back(); }
  SvgPolylines take() {
    if (!read_svg_) throw InputError("no <svg> element");
    return std::move(out_);
  }

 private:
  void read_view_box(const Attributes& a) {
    read_svg_ = true;
    std::vector<double> box;
    if (const auto it = a.find("viewBox"); it != a.end()) {
      box = numbers(it->second);
    } else if (a.count("width") && a.count("height")) {
      box = {0, 0, user_length(a.at("width")), user_length(a.at("height"))};
    }
    const auto usable = [](double v) { return std::isfinite(v) && std::abs(v) <= kMaxSvgCoordinate; };
    if (box.size() != 4 || !(box[2] > 0 && box[3] > 0) || !usable(box[0]) || !usable(box[1]) || !usable(box[2]) ||
        !usable(box[3]))
      throw InputError("no usable viewBox (nor a width and height in px, pt, pc, mm, cm or in)");
    out_.view_origin = {box[0], box[1]};
    out_.view_box = {box[2], box[3]};
  }

  struct Frame {
    cv::Matx33d transform;
    bool drawn;
  };
  double step_;
  std::vector<Frame> stack_;
  std::size_t points_ = 0;
  bool read_svg_ = false;
  SvgPolylines out_;
};

// expat calls C functions; an exception must not cross them, so it stops the parser and waits.
struct Parse {
  XML_Parser parser;
  Reader reader;
  std::string error;
};

void XMLCALL on_start(void* user, const XML_Char* name, const XML_Char** attributes) {
  auto* p = static_cast<Parse*>(user);
  try {
    Attributes a;
    for (int k = 0; attributes[k] && attributes[k + 1]; k += 2) a[attributes[k]] = attributes[k + 1];
    p->reader.start(name, a);
  } catch (const std::exception& e) {
    p->error = e.what();
    XML_StopParser(p->parser, XML_FALSE);
  }
}

// After a stop, expat may still end the element whose start failed (one written <x/>).
void XMLCALL on_end(void* user, const XML_Char*) {
  auto* p = static_cast<Parse*>(user);
  if (p->error.empty()) p->reader.end();
}

}  // namespace

SvgPolylines read_svg_polylines(const std::filesystem::path& path, double step) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path.string() + ": cannot open the SVG");
  std::stringstream buffer;
  buffer << file.rdbuf();
  const std::string text = buffer.str();
  if (text.size() > static_cast<std::size_t>(INT_MAX)) throw InputError(path.string() + ": over 2 GB, not a drawing");
  const std::unique_ptr<XML_ParserStruct, void (*)(XML_Parser)> parser(XML_ParserCreate(nullptr), XML_ParserFree);
  if (!parser) throw std::bad_alloc();
  Parse parse{parser.get(), Reader(step), {}};
  XML_SetUserData(parser.get(), &parse);
  XML_SetElementHandler(parser.get(), on_start, on_end);
  if (XML_Parse(parser.get(), text.data(), static_cast<int>(text.size()), XML_TRUE) == XML_STATUS_ERROR) {
    if (!parse.error.empty()) throw InputError(path.string() + ": " + parse.error);
    throw InputError(path.string() + ": not XML (" + XML_ErrorString(XML_GetErrorCode(parser.get())) + " at line " +
                     std::to_string(XML_GetCurrentLineNumber(parser.get())) + ")");
  }
  try {
    return parse.reader.take();
  } catch (const InputError& e) {
    throw InputError(path.string() + ": " + e.what());
  }
}

cv::Point2d svg_to_pixel(const SvgPolylines& svg, cv::Point2d p, cv::Size2d size) {
  return {(p.x - svg.view_origin.x) * size.width / svg.view_box.width - 0.5,
          (p.y - svg.view_origin.y) * size.height / svg.view_box.height - 0.5};
}

}  // namespace celkit
