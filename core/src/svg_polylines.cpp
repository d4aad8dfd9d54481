#include <celkit/core/svg_polylines.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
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

std::string attribute(const std::string& element, const std::string& name) {
  const std::regex re("\\s" + name + "=\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(element, m, re) ? m[1].str() : std::string();
}

cv::Point2d bezier(cv::Point2d a, cv::Point2d b, cv::Point2d c, cv::Point2d d, double t) {
  const double u = 1 - t;
  return u * u * u * a + 3 * u * u * t * b + 3 * u * t * t * c + t * t * t * d;
}

}  // namespace

SvgPolylines read_svg_polylines(const std::filesystem::path& path, double step) {
  std::ifstream file(path);
  if (!file) throw InputError(path.string() + ": cannot open the SVG");
  std::stringstream buffer;
  buffer << file.rdbuf();
  const std::string text = buffer.str();
  SvgPolylines out;
  const std::regex svg_tag("<svg[^>]*>");
  std::smatch m;
  if (!std::regex_search(text, m, svg_tag)) throw InputError(path.string() + ": no <svg> element");
  const auto box = numbers(attribute(m[0].str(), "viewBox"));
  if (box.size() != 4 || box[2] <= 0 || box[3] <= 0) throw InputError(path.string() + ": no usable viewBox");
  out.view_box = {box[2], box[3]};

  const std::regex path_tag("<path[^>]*>");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), path_tag); it != std::sregex_iterator(); ++it) {
    const std::string element = it->str();
    // The transform: translate(tx[, ty]) or matrix(a b c d e f).
    double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
    const std::string transform = attribute(element, "transform");
    if (!transform.empty()) {
      const auto v = numbers(transform);
      if (transform.rfind("translate", 0) == 0 && !v.empty()) {
        e = v[0], f = v.size() > 1 ? v[1] : 0;
      } else if (transform.rfind("matrix", 0) == 0 && v.size() == 6) {
        a = v[0], b = v[1], c = v[2], d = v[3], e = v[4], f = v[5];
      } else {
        throw InputError(path.string() + ": unsupported transform \"" + transform + "\"");
      }
    }
    const auto place = [&](cv::Point2d p) { return cv::Point2d(a * p.x + c * p.y + e, b * p.x + d * p.y + f); };

    const std::string data = attribute(element, "d");
    std::vector<cv::Point2d> line;
    cv::Point2d pen(0, 0), start(0, 0);
    const auto finish = [&](bool closed) {
      if (line.size() >= 2) {
        if (closed) line.push_back(line.front());
        out.polylines.push_back(line);
        out.closed.push_back(closed);
      }
      line.clear();
    };
    std::size_t i = 0;
    char command = 0;
    while (i < data.size()) {
      if (std::isalpha(static_cast<unsigned char>(data[i])) && data[i] != 'e' && data[i] != 'E') command = data[i++];
      std::size_t j = i;
      while (j < data.size() && (!std::isalpha(static_cast<unsigned char>(data[j])) || data[j] == 'e' || data[j] == 'E')) ++j;
      const auto v = numbers(data.substr(i, j - i));
      i = j;
      const bool relative = std::islower(static_cast<unsigned char>(command));
      const auto at = [&](double x, double y) { return relative ? pen + cv::Point2d(x, y) : cv::Point2d(x, y); };
      switch (std::toupper(static_cast<unsigned char>(command))) {
        case 'M':
          for (std::size_t k = 0; k + 1 < v.size(); k += 2) {
            const cv::Point2d p = at(v[k], v[k + 1]);
            if (k == 0) finish(false), start = p, line.push_back(place(p));
            else line.push_back(place(p));  // later pairs are line-tos
            pen = p;
          }
          break;
        case 'L':
          for (std::size_t k = 0; k + 1 < v.size(); k += 2) pen = at(v[k], v[k + 1]), line.push_back(place(pen));
          break;
        case 'H':
          for (double x : v) pen = relative ? pen + cv::Point2d(x, 0) : cv::Point2d(x, pen.y), line.push_back(place(pen));
          break;
        case 'V':
          for (double y : v) pen = relative ? pen + cv::Point2d(0, y) : cv::Point2d(pen.x, y), line.push_back(place(pen));
          break;
        case 'C':
          for (std::size_t k = 0; k + 5 < v.size(); k += 6) {
            const cv::Point2d p1 = at(v[k], v[k + 1]), p2 = at(v[k + 2], v[k + 3]), p3 = at(v[k + 4], v[k + 5]);
            const double length = cv::norm(p1 - pen) + cv::norm(p2 - p1) + cv::norm(p3 - p2);
            const int n = std::max(1, static_cast<int>(std::ceil(length / step)));
            for (int s = 1; s <= n; ++s) line.push_back(place(bezier(pen, p1, p2, p3, static_cast<double>(s) / n)));
            pen = p3;
          }
          break;
        case 'Z':
          finish(true);
          pen = start;
          break;
        case 0:
          break;
        default:
          throw InputError(path.string() + ": unsupported path command '" + std::string(1, command) + "'");
      }
    }
    finish(false);
  }
  return out;
}

}  // namespace celkit
