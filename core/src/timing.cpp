#include <celkit/core/timing.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <string>

#include <celkit/core/error.h>

namespace celkit {
namespace {

constexpr int kMaxInbetweens = 10000;

[[noreturn]] void bad_chart(std::string_view chart, std::string_view why) {
  std::string message = "timing '";
  message += chart;
  message += "': ";
  message += why;
  message += " (expected a list of t in (0,1), even:N or slow-in-out:N)";
  throw InputError(message);
}

int parse_count(std::string_view chart, std::string_view digits) {
  int n = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
  if (ec != std::errc() || end != digits.data() + digits.size() || n < 1 || n > kMaxInbetweens) {
    bad_chart(chart, "N must be a whole number from 1 to 10000");
  }
  return n;
}

double parse_t(std::string_view chart, std::string_view text) {
  // std::from_chars for double is in GCC 12's libstdc++.
  double t = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), t);
  if (ec != std::errc() || end != text.data() + text.size()) bad_chart(chart, "not a number");
  if (!(t > 0.0 && t < 1.0)) bad_chart(chart, "every t must lie strictly between 0 and 1");
  return t;
}

}  // namespace

std::vector<double> parse_timing(std::string_view chart) {
  std::vector<double> ts;
  const auto colon = chart.find(':');
  if (colon != std::string_view::npos) {
    const std::string_view kind = chart.substr(0, colon);
    const int n = parse_count(chart, chart.substr(colon + 1));
    for (int i = 1; i <= n; ++i) {
      const double u = static_cast<double>(i) / (n + 1);
      if (kind == "even") {
        ts.push_back(u);
      } else if (kind == "slow-in-out") {
        // Rounded to 12 decimals, so the middle of an odd count is 0.5 and not 0.49999999999999994.
        ts.push_back(std::round(0.5e12 * (1.0 - std::cos(std::numbers::pi * u))) / 1e12);
      } else {
        bad_chart(chart, "unknown spacing");
      }
    }
    return ts;
  }
  std::size_t start = 0;
  while (start <= chart.size()) {
    const auto comma = std::min(chart.find(',', start), chart.size());
    ts.push_back(parse_t(chart, chart.substr(start, comma - start)));
    start = comma + 1;
  }
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
  return ts;
}

}  // namespace celkit
