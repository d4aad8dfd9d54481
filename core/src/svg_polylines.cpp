#include <celkit/core/svg_polylines.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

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

// The value of attribute `name` of one element's tag, empty if it has none. Scanned by hand:
// std::regex recurses once per character and overflows the stack on a path of some 100 kB.
std::string attribute(const std::string& element, const std::string& name) {
  const std::string key = name + "=\"";
  for (std::size_t at = element.find(key); at != std::string::npos; at = element.find(key, at + 1)) {
    if (at == 0 || !std::isspace(static_cast<unsigned char>(element[at - 1]))) continue;
    const std::size_t begin = at + key.size(), end = element.find('"', begin);
    if (end == std::string::npos) return {};
    return element.substr(begin, end - begin);
  }
  return {};
}

// Every tag `<name ...>` of the text (the name followed by a space, '/' or '>'), whole.
std::vector<std::string> tags(const std::string& text, const std::string& name) {
  std::vector<std::string> out;
  const std::string open = "<" + name;
  for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, at + 1)) {
    const std::size_t after = at + open.size();
    if (after >= text.size()) break;
    const char c = text[after];
    if (!std::isspace(static_cast<unsigned char>(c)) && c != '>' && c != '/') continue;
    const std::size_t end = text.find('>', after);
    if (end == std::string::npos) break;
    out.push_back(text.substr(at, end + 1 - at));
  }
  return out;
}

cv::Point2d bezier(cv::Point2d a, cv::Point2d b, cv::Point2d c, cv::Point2d d, double t) {
  const double u = 1 - t;
  return u * u * u * a + 3 * u * u * t * b + 3 * u * t * t * c + t * t * t * d;
}

// A path's transform attribute: translate(tx[, ty]) or matrix(a b c d e f), as the 2x3 matrix
// [a c e; b d f]; identity without one.
cv::Matx23d path_transform(const std::string& element, const std::filesystem::path& file) {
  const std::string transform = attribute(element, "transform");
  if (transform.empty()) return {1, 0, 0, 0, 1, 0};
  const auto v = numbers(transform);
  if (transform.rfind("translate", 0) == 0 && !v.empty()) return {1, 0, v[0], 0, 1, v.size() > 1 ? v[1] : 0};
  if (transform.rfind("matrix", 0) == 0 && v.size() == 6) return {v[0], v[2], v[4], v[1], v[3], v[5]};
  throw InputError(file.string() + ": unsupported transform \"" + transform + "\"");
}

// One path's data (M, L, H, V, C, Z, absolute or relative) traced into polylines; cubic
// Beziers are sampled about every `step` units of their control polygon.
class PathTracer {
 public:
  // `points` counts the points of the whole file, over its paths.
  PathTracer(const cv::Matx23d& transform, double step, SvgPolylines& out, const std::filesystem::path& file,
             std::size_t& points)
      : transform_(transform), step_(step), out_(out), file_(file), points_(points) {}

  void trace(const std::string& data, const std::filesystem::path& file) {
    std::size_t i = 0;
    char command = 0;
    while (i < data.size()) {
      if (std::isalpha(static_cast<unsigned char>(data[i])) && data[i] != 'e' && data[i] != 'E') command = data[i++];
      std::size_t j = i;
      while (j < data.size() && (!std::isalpha(static_cast<unsigned char>(data[j])) || data[j] == 'e' || data[j] == 'E')) ++j;
      const auto v = numbers(data.substr(i, j - i));
      i = j;
      relative_ = std::islower(static_cast<unsigned char>(command));
      switch (std::toupper(static_cast<unsigned char>(command))) {
        case 'M': move_to(v); break;
        case 'L':
          for (std::size_t k = 0; k + 1 < v.size(); k += 2) line_to(at(v[k], v[k + 1]));
          break;
        case 'H':
          for (double x : v) line_to(relative_ ? pen_ + cv::Point2d(x, 0) : cv::Point2d(x, pen_.y));
          break;
        case 'V':
          for (double y : v) line_to(relative_ ? pen_ + cv::Point2d(0, y) : cv::Point2d(pen_.x, y));
          break;
        case 'C': curve_to(v); break;
        case 'Z':
          finish(true);
          pen_ = start_;
          break;
        case 0: break;
        default: throw InputError(file.string() + ": unsupported path command '" + std::string(1, command) + "'");
      }
    }
    finish(false);
  }

 private:
  cv::Point2d at(double x, double y) const { return relative_ ? pen_ + cv::Point2d(x, y) : cv::Point2d(x, y); }
  cv::Point2d place(cv::Point2d p) const {
    const cv::Matx23d& t = transform_;
    return {t(0, 0) * p.x + t(0, 1) * p.y + t(0, 2), t(1, 0) * p.x + t(1, 1) * p.y + t(1, 2)};
  }

  void line_to(cv::Point2d p) {
    pen_ = p;
    add(place(p));
  }

  // Every point the tracer makes: within kMaxSvgCoordinate, and kMaxSvgPoints in all.
  void add(cv::Point2d p) {
    if (!(std::abs(p.x) <= kMaxSvgCoordinate && std::abs(p.y) <= kMaxSvgCoordinate))
      throw InputError(file_.string() + ": a coordinate that is not finite or beyond 1e6");
    if (++points_ > kMaxSvgPoints) throw InputError(file_.string() + ": more than 20 million points once curves are flattened");
    line_.push_back(p);
  }

  // The first pair starts a new polyline; later pairs are line-tos.
  void move_to(const std::vector<double>& v) {
    for (std::size_t k = 0; k + 1 < v.size(); k += 2) {
      const cv::Point2d p = at(v[k], v[k + 1]);
      if (k == 0) finish(false), start_ = p;
      line_to(p);
    }
  }

  void curve_to(const std::vector<double>& v) {
    for (std::size_t k = 0; k + 5 < v.size(); k += 6) {
      const cv::Point2d p1 = at(v[k], v[k + 1]), p2 = at(v[k + 2], v[k + 3]), p3 = at(v[k + 4], v[k + 5]);
      const double length = cv::norm(p1 - pen_) + cv::norm(p2 - p1) + cv::norm(p3 - p2);
      if (!(length <= 8 * kMaxSvgCoordinate)) throw InputError(file_.string() + ": a curve with a coordinate that is not finite or beyond 1e6");
      const long n = std::max(1L, static_cast<long>(std::ceil(length / step_)));
      if (points_ + n > kMaxSvgPoints) throw InputError(file_.string() + ": more than 20 million points once curves are flattened");
      for (long s = 1; s <= n; ++s) add(place(bezier(pen_, p1, p2, p3, static_cast<double>(s) / n)));
      pen_ = p3;
    }
  }

  void finish(bool closed) {
    if (line_.size() >= 2) {
      if (closed) line_.push_back(line_.front());
      out_.polylines.push_back(line_);
      out_.closed.push_back(closed);
    }
    line_.clear();
  }

  cv::Matx23d transform_;
  double step_;
  SvgPolylines& out_;
  std::filesystem::path file_;
  std::size_t& points_;
  std::vector<cv::Point2d> line_;
  cv::Point2d pen_{0, 0}, start_{0, 0};
  bool relative_ = false;
};

}  // namespace

SvgPolylines read_svg_polylines(const std::filesystem::path& path, double step) {
  std::ifstream file(path);
  if (!file) throw InputError(path.string() + ": cannot open the SVG");
  std::stringstream buffer;
  buffer << file.rdbuf();
  const std::string text = buffer.str();
  SvgPolylines out;
  const std::vector<std::string> svg = tags(text, "svg");
  if (svg.empty()) throw InputError(path.string() + ": no <svg> element");
  const auto box = numbers(attribute(svg.front(), "viewBox"));
  const auto usable = [](double v) { return std::isfinite(v) && std::abs(v) <= kMaxSvgCoordinate; };
  if (box.size() != 4 || !(box[2] > 0 && box[3] > 0) || !usable(box[0]) || !usable(box[1]) || !usable(box[2]) || !usable(box[3]))
    throw InputError(path.string() + ": no usable viewBox");
  out.view_origin = {box[0], box[1]};
  out.view_box = {box[2], box[3]};
  std::size_t points = 0;
  for (const std::string& element : tags(text, "path"))
    PathTracer(path_transform(element, path), step, out, path, points).trace(attribute(element, "d"), path);
  return out;
}

cv::Point2d svg_to_pixel(const SvgPolylines& svg, cv::Point2d p, cv::Size2d size) {
  return {(p.x - svg.view_origin.x) * size.width / svg.view_box.width - 0.5,
          (p.y - svg.view_origin.y) * size.height / svg.view_box.height - 0.5};
}

}  // namespace celkit
