#include "image_effects.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vg::synth::detail {

cv::Mat vignetting_map(const camera::CameraModel& camera, double corner) {
  if (corner >= 1.0) return {};
  const int w = camera.width(), h = camera.height();
  const double cx = camera.cx(), cy = camera.cy();
  double far2 = 0.0;
  for (const double x : {-0.5, w - 0.5})
    for (const double y : {-0.5, h - 0.5})
      far2 = std::max(far2, (x - cx) * (x - cx) + (y - cy) * (y - cy));
  const double a = 1.0 / std::sqrt(corner) - 1.0;
  cv::Mat map(h, w, CV_32FC1);
  for (int j = 0; j < h; ++j) {
    auto* row = map.ptr<float>(j);
    const double dy2 = (j - cy) * (j - cy);
    for (int i = 0; i < w; ++i) {
      const double q = 1.0 + a * ((i - cx) * (i - cx) + dy2) / far2;
      row[i] = static_cast<float>(1.0 / (q * q));
    }
  }
  return map;
}

namespace {

// Spreads amount[k] from pixel k of a line both ways (half each), each pixel on the way filled
// to the full well before the rest passes on.
void spill_line(float* p, std::ptrdiff_t stride, int n, const float* amount,
                std::ptrdiff_t amount_stride, float full_well) {
  auto pass = [&](int k0, int k1, int dk) {
    double carry = 0.0;
    for (int k = k0; k != k1; k += dk) {
      float& v = p[k * stride];
      if (carry > 0.0) {
        const double take = std::min(carry, std::max(0.0, static_cast<double>(full_well - v)));
        v = static_cast<float>(v + take);
        carry -= take;
      }
      carry += 0.5 * amount[k * amount_stride];
    }
  };
  pass(0, n, 1);
  pass(n - 1, -1, -1);
}

}  // namespace

void apply_blooming(cv::Mat& signal, const Blooming& blooming) {
  if (blooming.full_well_dn <= 0.0) return;
  CV_Assert(signal.type() == CV_32FC1 && signal.isContinuous());
  const auto fw = static_cast<float>(blooming.full_well_dn);
  const int w = signal.cols, h = signal.rows;
  cv::Mat excess;
  std::vector<char> column_has(static_cast<std::size_t>(w), 0),
      row_has(static_cast<std::size_t>(h), 0);
  for (int j = 0; j < h; ++j) {
    auto* row = signal.ptr<float>(j);
    for (int i = 0; i < w; ++i) {
      if (row[i] <= fw) continue;
      if (excess.empty()) excess = cv::Mat::zeros(h, w, CV_32FC1);
      excess.at<float>(j, i) = row[i] - fw;
      row[i] = fw;
      column_has[static_cast<std::size_t>(i)] = row_has[static_cast<std::size_t>(j)] = 1;
    }
  }
  if (excess.empty()) return;
  const double along_rows = blooming.along_rows;
  cv::Mat column_share = excess * (1.0 - along_rows), row_share = excess * along_rows;
  auto* base = signal.ptr<float>(0);
  for (int i = 0; i < w; ++i)
    if (column_has[static_cast<std::size_t>(i)] && along_rows < 1.0)
      spill_line(base + i, w, h, column_share.ptr<float>(0) + i, w, fw);
  for (int j = 0; j < h; ++j)
    if (row_has[static_cast<std::size_t>(j)] && along_rows > 0.0)
      spill_line(signal.ptr<float>(j), 1, w, row_share.ptr<float>(j), 1, fw);
}

double row_time_offset(double readout, int j, int rows) {
  if (readout == 0.0 || rows < 2) return 0.0;
  return readout * (static_cast<double>(j) / (rows - 1) - 0.5);
}

std::vector<double> flicker_rows(const MainsFlicker& flicker, double fps, double exposure_fraction,
                                 double readout, std::int64_t frame, int rows) {
  std::vector<double> out(static_cast<std::size_t>(rows), 1.0);
  if (flicker.depth <= 0.0) return out;
  const double f = 2.0 * flicker.mains_hz;  // the light peaks twice per mains cycle
  const double x = std::numbers::pi * f * exposure_fraction / fps;
  const double averaged = x == 0.0 ? 1.0 : std::sin(x) / x;  // the exposure's mean of the cosine
  const double phase = flicker.phase_deg * std::numbers::pi / 180.0;
  for (int j = 0; j < rows; ++j) {
    const double t = (static_cast<double>(frame) + row_time_offset(readout, j, rows)) / fps;
    out[static_cast<std::size_t>(j)] =
        1.0 + flicker.depth * averaged * std::cos(2.0 * std::numbers::pi * f * t + phase);
  }
  return out;
}

double defocused_psf(double psf_sigma_px, double defocus_radius_px) {
  const double d = 0.5 * defocus_radius_px;
  return std::sqrt(psf_sigma_px * psf_sigma_px + d * d);
}

}  // namespace vg::synth::detail
