#pragma once
// Error and jitter statistics of the measurement protocol (docs/design.md 7).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace vg::protocol {

// Errors (estimate - truth): the thesis reports the worst one, we add RMS and mean (bias).
struct ErrorStats {
  double worst{0};  // largest |error|
  double rms{0};
  double mean{0};
  int count{0};

  void add(double e) {
    worst = std::max(worst, std::abs(e));
    sum_ += e;
    sum2_ += e * e;
    ++count;
    mean = sum_ / count;
    rms = std::sqrt(sum2_ / count);
  }

  void merge(const ErrorStats& o) {
    if (o.count == 0) return;
    worst = std::max(worst, o.worst);
    sum_ += o.sum_;
    sum2_ += o.sum2_;
    count += o.count;
    mean = sum_ / count;
    rms = std::sqrt(sum2_ / count);
  }

 private:
  double sum_{0}, sum2_{0};
};

// Spread of repeated outputs of a static device: standard deviation and peak-to-peak.
struct Spread {
  double std{0};
  double peak_to_peak{0};
  int count{0};
};

inline Spread spread(const std::vector<double>& v) {
  Spread s;
  s.count = static_cast<int>(v.size());
  if (v.empty()) return s;
  double m = 0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - m) * (x - m);
  s.std = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  s.peak_to_peak = *hi - *lo;
  return s;
}

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace vg::protocol
