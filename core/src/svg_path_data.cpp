#include <celkit/core/svg_path_data.h>

#include <cctype>
#include <cmath>
#include <cstdlib>

#include <celkit/core/error.h>

namespace celkit {
namespace {

// The path data's tokens: command letters, numbers, and the arcs' one-character flags (which
// need no separator: "a10 10 0 0120 0" is the flags 0 and 1, then 20 0).
class Cursor {
 public:
  explicit Cursor(const std::string& text) : text_(text) {}

  bool at_end() {
    skip_separators();
    return at_ >= text_.size();
  }
  bool at_number() {
    skip_separators();
    if (at_ >= text_.size()) return false;
    const char c = text_[at_];
    return std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.';
  }
  char command() {
    skip_separators();
    const char c = text_[at_++];
    if (!std::isalpha(static_cast<unsigned char>(c)))
      throw InputError("path data: a command letter expected at character " + std::to_string(at_) + ", not '" + c + "'");
    return c;
  }
  double number() {
    if (!at_number()) throw InputError("path data: a number expected at character " + std::to_string(at_ + 1));
    const char* begin = text_.c_str() + at_;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) throw InputError("path data: a number expected at character " + std::to_string(at_ + 1));
    at_ += static_cast<std::size_t>(end - begin);
    return v;
  }
  cv::Point2d point() {
    const double x = number();
    return {x, number()};
  }
  bool flag() {
    skip_separators();
    if (at_ < text_.size() && (text_[at_] == '0' || text_[at_] == '1')) return text_[at_++] == '1';
    throw InputError("path data: an arc flag (0 or 1) expected at character " + std::to_string(at_ + 1));
  }

 private:
  void skip_separators() {
    while (at_ < text_.size() && (std::isspace(static_cast<unsigned char>(text_[at_])) || text_[at_] == ',')) ++at_;
  }
  const std::string& text_;
  std::size_t at_ = 0;
};

cv::Point2d cubic_at(cv::Point2d a, cv::Point2d b, cv::Point2d c, cv::Point2d d, double t) {
  const double u = 1 - t;
  return u * u * u * a + 3 * u * u * t * b + 3 * u * t * t * c + t * t * t * d;
}

// The angle from u to v, in (-pi, pi].
double angle_from(cv::Point2d u, cv::Point2d v) { return std::atan2(u.x * v.y - u.y * v.x, u.dot(v)); }

class Flattener {
 public:
  Flattener(const cv::Matx23d& transform, double step, std::size_t& points)
      : transform_(transform), step_(step), points_(points) {
    // The transform's largest stretch: its linear part's largest singular value.
    const double a = transform(0, 0), b = transform(1, 0), c = transform(0, 1), d = transform(1, 1);
    const double sum = a * a + b * b + c * c + d * d, det = a * d - b * c;
    stretch_ = std::sqrt(0.5 * (sum + std::sqrt(std::max(0.0, sum * sum - 4 * det * det))));
  }

  std::vector<SvgSubpath> run(const std::string& data) {
    Cursor in(data);
    while (!in.at_end()) {
      char command = in.command();
      const bool relative = std::islower(static_cast<unsigned char>(command));
      const auto at = [&](cv::Point2d p) { return relative ? pen_ + p : p; };
      const char kind = static_cast<char>(std::toupper(static_cast<unsigned char>(command)));
      if (kind == 'Z') {
        finish(true);
        pen_ = start_, previous_ = 'Z';
        continue;
      }
      if (std::string("MLHVCSQTA").find(kind) == std::string::npos)
        throw InputError(std::string("path data: unsupported command '") + command + "'");
      bool first = true;
      do {
        if (kind == 'M') {
          const cv::Point2d p = at(in.point());
          if (first) {
            finish(false), start_ = pen_ = p;
          } else {
            line_to(p);
          }
        } else if (kind == 'L') {
          line_to(at(in.point()));
        } else if (kind == 'H') {
          const double x = in.number();
          line_to({relative ? pen_.x + x : x, pen_.y});
        } else if (kind == 'V') {
          const double y = in.number();
          line_to({pen_.x, relative ? pen_.y + y : y});
        } else if (kind == 'C') {
          const cv::Point2d c1 = at(in.point()), c2 = at(in.point());
          cubic_to(c1, c2, at(in.point()));
        } else if (kind == 'S') {
          const cv::Point2d c1 = (previous_ == 'C' || previous_ == 'S') ? 2 * pen_ - control_ : pen_;
          const cv::Point2d c2 = at(in.point());
          cubic_to(c1, c2, at(in.point()));
        } else if (kind == 'Q') {
          const cv::Point2d q = at(in.point());
          quadratic_to(q, at(in.point()));
        } else if (kind == 'T') {
          quadratic_to((previous_ == 'Q' || previous_ == 'T') ? 2 * pen_ - control_ : pen_, at(in.point()));
        } else {
          const double rx = in.number(), ry = in.number(), rotation = in.number();
          const bool large = in.flag(), sweep = in.flag();
          arc_to(rx, ry, rotation, large, sweep, at(in.point()));
        }
        previous_ = kind, first = false;
      } while (in.at_number());
    }
    finish(false);
    return std::move(out_);
  }

 private:
  cv::Point2d place(cv::Point2d p) const {
    const cv::Matx23d& t = transform_;
    return {t(0, 0) * p.x + t(0, 1) * p.y + t(0, 2), t(1, 0) * p.x + t(1, 1) * p.y + t(1, 2)};
  }

  // Every point made: within kMaxSvgCoordinate, and kMaxSvgPoints in all.
  void add(cv::Point2d p) {
    if (!(std::abs(p.x) <= kMaxSvgCoordinate && std::abs(p.y) <= kMaxSvgCoordinate))
      throw InputError("a coordinate that is not finite or beyond 1e6");
    if (++points_ > kMaxSvgPoints) throw InputError("more than 20 million points once curves are flattened");
    line_.points.push_back(p);
  }

  // A drawing command after Z (or first after M) starts from the pen.
  void start_line() {
    if (line_.points.empty()) add(place(pen_));
  }

  void line_to(cv::Point2d p) {
    start_line();
    pen_ = p;
    add(place(p));
  }

  // `count` points of a curve, point(s) for s = 1 .. count over count, checked against the
  // budget first. `length` bounds the curve's length after the transform.
  template <typename PointAt>
  void sample(double length, PointAt point) {
    if (!(length <= 8 * kMaxSvgCoordinate)) throw InputError("a curve with a coordinate that is not finite or beyond 1e6");
    const long count = std::max(1L, static_cast<long>(std::ceil(length / step_)));
    if (points_ + static_cast<std::size_t>(count) > kMaxSvgPoints)
      throw InputError("more than 20 million points once curves are flattened");
    start_line();
    for (long s = 1; s <= count; ++s) add(place(point(static_cast<double>(s) / static_cast<double>(count))));
  }

  void cubic_to(cv::Point2d c1, cv::Point2d c2, cv::Point2d p) {
    const cv::Point2d a = pen_;
    sample(cv::norm(place(c1) - place(a)) + cv::norm(place(c2) - place(c1)) + cv::norm(place(p) - place(c2)),
           [&](double t) { return cubic_at(a, c1, c2, p, t); });
    pen_ = p, control_ = c2;
  }

  // The quadratic as the cubic it equals (degree elevation).
  void quadratic_to(cv::Point2d q, cv::Point2d p) {
    const cv::Point2d a = pen_;
    cubic_to(a + (2.0 / 3) * (q - a), p + (2.0 / 3) * (q - p), p);
    control_ = q;
  }

  // SVG 1.1 Appendix F.6.5 (endpoint to centre parameterisation) and F.6.6 (radii too small).
  void arc_to(double rx, double ry, double rotation_degrees, bool large, bool sweep, cv::Point2d p) {
    const cv::Point2d a = pen_;
    if (a == p) return;  // F.6.2: no arc at all
    rx = std::abs(rx), ry = std::abs(ry);
    if (!(rx > 0 && ry > 0)) return line_to(p);  // F.6.2: a straight line (NaN radii too: the point is checked)
    const double phi = rotation_degrees * CV_PI / 180, cs = std::cos(phi), sn = std::sin(phi);
    const cv::Point2d half = 0.5 * (a - p);
    const cv::Point2d a1(cs * half.x + sn * half.y, -sn * half.x + cs * half.y);
    const double reach = a1.x * a1.x / (rx * rx) + a1.y * a1.y / (ry * ry);
    if (reach > 1) rx *= std::sqrt(reach), ry *= std::sqrt(reach);
    const double num = rx * rx * ry * ry - rx * rx * a1.y * a1.y - ry * ry * a1.x * a1.x;
    const double den = rx * rx * a1.y * a1.y + ry * ry * a1.x * a1.x;
    const double k = (large == sweep ? -1 : 1) * std::sqrt(std::max(0.0, den > 0 ? num / den : 0));
    const cv::Point2d c1(k * rx * a1.y / ry, -k * ry * a1.x / rx);
    const cv::Point2d centre = cv::Point2d(cs * c1.x - sn * c1.y, sn * c1.x + cs * c1.y) + 0.5 * (a + p);
    const cv::Point2d u((a1.x - c1.x) / rx, (a1.y - c1.y) / ry), v((-a1.x - c1.x) / rx, (-a1.y - c1.y) / ry);
    const double theta = angle_from({1, 0}, u);
    double delta = angle_from(u, v);
    if (!sweep && delta > 0) delta -= 2 * CV_PI;
    if (sweep && delta < 0) delta += 2 * CV_PI;
    sample(std::max(rx, ry) * std::abs(delta) * stretch_, [&](double t) {
      if (t == 1) return p;
      const double angle = theta + t * delta, x = rx * std::cos(angle), y = ry * std::sin(angle);
      return centre + cv::Point2d(cs * x - sn * y, sn * x + cs * y);
    });
    pen_ = p;
  }

  void finish(bool closed) {
    if (line_.points.size() >= 2) {
      if (closed && line_.points.back() != line_.points.front()) line_.points.push_back(line_.points.front());
      line_.closed = closed;
      out_.push_back(std::move(line_));
    }
    line_ = {};
  }

  cv::Matx23d transform_;
  double step_, stretch_ = 1;
  std::size_t& points_;
  std::vector<SvgSubpath> out_;
  SvgSubpath line_;
  cv::Point2d pen_{0, 0}, start_{0, 0}, control_{0, 0};  // control_: the last curve's, for S and T
  char previous_ = 0;
};

}  // namespace

std::vector<SvgSubpath> flatten_path_data(const std::string& data, const cv::Matx23d& transform, double step,
                                          std::size_t& points) {
  return Flattener(transform, step, points).run(data);
}

}  // namespace celkit
