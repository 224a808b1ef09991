#include "vg/pose4/fov.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace vg::pose4 {
namespace {

std::vector<double> image_widths(std::span<const FovSample> samples, int image_width,
                                 double baseline_m) {
  if (image_width <= 0) throw std::invalid_argument("FOV: image width must be positive");
  if (!(baseline_m > 0)) throw std::invalid_argument("FOV: baseline must be positive");
  std::vector<double> tiw;
  tiw.reserve(samples.size());
  for (const FovSample& s : samples) {
    if (!(s.baseline_px > 0) || !std::isfinite(s.baseline_px) || !std::isfinite(s.distance_m))
      throw std::invalid_argument("FOV: sample at " + std::to_string(s.distance_m) +
                                  " m has no valid baseline");
    tiw.push_back(image_width * baseline_m / s.baseline_px);  // eq. 4.1.1
  }
  return tiw;
}

FovEstimate finish(double slope, double intercept, std::span<const FovSample> samples,
                   const std::vector<double>& tiw) {
  if (!(slope > 0)) throw std::invalid_argument("FOV: image width does not grow with distance");
  FovEstimate e;
  e.hfov_rad = 2 * std::atan(slope / 2);  // eq. 4.1.2: TIW / 2 = Z tan(FOV / 2)
  e.distance_offset_m = intercept / slope;
  double ss = 0;
  for (std::size_t i = 0; i < tiw.size(); ++i) {
    const double r = tiw[i] - (slope * samples[i].distance_m + intercept);
    ss += r * r;
  }
  e.rms_residual_m = std::sqrt(ss / static_cast<double>(tiw.size()));
  e.samples = static_cast<int>(tiw.size());
  return e;
}

}  // namespace

FovEstimate estimate_fov(std::span<const FovSample> samples, int image_width, double baseline_m) {
  const auto tiw = image_widths(samples, image_width, baseline_m);
  const double n = static_cast<double>(samples.size());
  double sd = 0, sw = 0;
  for (std::size_t i = 0; i < tiw.size(); ++i) sd += samples[i].distance_m, sw += tiw[i];
  const double md = sd / n, mw = sw / n;
  double sdd = 0, sdw = 0;
  for (std::size_t i = 0; i < tiw.size(); ++i) {
    const double dd = samples[i].distance_m - md;
    sdd += dd * dd;
    sdw += dd * (tiw[i] - mw);
  }
  if (samples.size() < 2 || !(sdd > 1e-12))
    throw std::invalid_argument("FOV: need samples at two or more distinct distances");
  const double slope = sdw / sdd;
  return finish(slope, mw - slope * md, samples, tiw);
}

FovEstimate estimate_fov_through_origin(std::span<const FovSample> samples, int image_width,
                                        double baseline_m) {
  const auto tiw = image_widths(samples, image_width, baseline_m);
  double sdd = 0, sdw = 0;
  for (std::size_t i = 0; i < tiw.size(); ++i) {
    sdd += samples[i].distance_m * samples[i].distance_m;
    sdw += samples[i].distance_m * tiw[i];
  }
  if (samples.empty() || !(sdd > 1e-12))
    throw std::invalid_argument("FOV: need at least one sample at a positive distance");
  return finish(sdw / sdd, 0.0, samples, tiw);
}

}  // namespace vg::pose4
