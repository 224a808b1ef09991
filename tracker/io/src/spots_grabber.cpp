#include "vg/io/spots_grabber.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>

#include <opencv2/core.hpp>

namespace vg::io {

namespace {
constexpr Nanos kMaxSleepSliceNs = 10'000'000;  // stop requests are seen within 10 ms
}

SpotsGrabber::SpotsGrabber(SpotsOptions options, std::string node_name)
    : graph::Grabber<Frame>(std::move(node_name)), opt_(options) {
  if (opt_.width < 16 || opt_.height < 16 || opt_.width > 8192 || opt_.height > 8192)
    throw std::invalid_argument("synthetic spots: image size must be 16..8192 pixels");
  if (opt_.spots < 0 || opt_.spots > 64)
    throw std::invalid_argument("synthetic spots: spot count must be 0..64");
  if (!(opt_.radius_px > 0.0) || opt_.radius_px * 4.0 > std::min(opt_.width, opt_.height))
    throw std::invalid_argument("synthetic spots: radius must be > 0 and fit the image");
  if (opt_.frames < 0) throw std::invalid_argument("synthetic spots: frames must be >= 0");
  if (!(opt_.fps >= 0.0) || opt_.fps > 10000.0)
    throw std::invalid_argument("synthetic spots: fps must be 0..10000");
  if (!(opt_.noise_sigma >= 0.0))
    throw std::invalid_argument("synthetic spots: noise must be >= 0");
  if (opt_.background < 0 || opt_.brightness > 255 || opt_.background >= opt_.brightness)
    throw std::invalid_argument("synthetic spots: need 0 <= background < brightness <= 255");

  // Each spot follows its own Lissajous path inside the image, at most ~2 px per frame.
  std::mt19937 rng(opt_.seed);
  const double margin = opt_.radius_px + 2.0;
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<>(lo, hi)(rng);
  };
  for (int i = 0; i < opt_.spots; ++i) {
    Motion m{};
    const double half_w = opt_.width / 2.0 - margin;
    const double half_h = opt_.height / 2.0 - margin;
    m.ax = uniform(0.2, 0.5) * half_w;
    m.ay = uniform(0.2, 0.5) * half_h;
    m.cx = opt_.width / 2.0 + uniform(-1.0, 1.0) * (half_w - m.ax);
    m.cy = opt_.height / 2.0 + uniform(-1.0, 1.0) * (half_h - m.ay);
    m.wx = uniform(0.3, 1.0) * 2.0 / std::max(m.ax, 1.0);
    m.wy = uniform(0.3, 1.0) * 2.0 / std::max(m.ay, 1.0);
    m.phase_x = uniform(0.0, 2.0 * std::numbers::pi);
    m.phase_y = uniform(0.0, 2.0 * std::numbers::pi);
    motion_.push_back(m);
  }
}

std::vector<cv::Point2d> SpotsGrabber::spot_centres(std::int64_t index) const {
  std::vector<cv::Point2d> out;
  const double t = static_cast<double>(index);
  for (const Motion& m : motion_)
    out.emplace_back(m.cx + m.ax * std::sin(m.wx * t + m.phase_x),
                     m.cy + m.ay * std::sin(m.wy * t + m.phase_y));
  return out;
}

Frame SpotsGrabber::render(std::int64_t index) const {
  cv::Mat_<float> img(opt_.height, opt_.width, static_cast<float>(opt_.background));
  const float span = static_cast<float>(opt_.brightness - opt_.background);
  const double r = opt_.radius_px;
  for (const cv::Point2d& c : spot_centres(index)) {
    const int x0 = std::max(0, static_cast<int>(std::floor(c.x - r - 1)));
    const int x1 = std::min(opt_.width - 1, static_cast<int>(std::ceil(c.x + r + 1)));
    const int y0 = std::max(0, static_cast<int>(std::floor(c.y - r - 1)));
    const int y1 = std::min(opt_.height - 1, static_cast<int>(std::ceil(c.y + r + 1)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        // Antialiased disc: coverage falls from 1 to 0 over the pixel straddling the rim.
        const double d = std::hypot(x - c.x, y - c.y);
        const double coverage = std::clamp(r + 0.5 - d, 0.0, 1.0);
        const float v = static_cast<float>(opt_.background) + span * static_cast<float>(coverage);
        img(y, x) = std::max(img(y, x), v);
      }
  }
  if (opt_.noise_sigma > 0.0) {
    cv::Mat_<float> noise(img.size());
    cv::RNG rng(static_cast<std::uint64_t>(opt_.seed) * 0x9E3779B97F4A7C15ULL +
                static_cast<std::uint64_t>(index));
    rng.fill(noise, cv::RNG::NORMAL, 0.0, opt_.noise_sigma);
    img += noise;
  }
  Frame f;
  img.convertTo(f.image, CV_8U);  // rounds and saturates to 0..255
  f.index = index;
  f.source = "synthetic:spots";
  return f;
}

std::optional<Frame> SpotsGrabber::grab() {
  if (opt_.frames > 0 && next_ >= opt_.frames) return std::nullopt;
  if (next_ == 0) start_ns_ = monotonic_now_ns();
  if (opt_.fps > 0.0) {
    const Nanos due = start_ns_ + static_cast<Nanos>(static_cast<double>(next_) * 1e9 / opt_.fps);
    for (Nanos now = monotonic_now_ns(); now < due && !stop_requested(); now = monotonic_now_ns())
      std::this_thread::sleep_for(std::chrono::nanoseconds(std::min(due - now, kMaxSleepSliceNs)));
    if (stop_requested()) return std::nullopt;
  }
  Frame f = render(next_++);
  f.capture_ns = monotonic_now_ns();
  return f;
}

}  // namespace vg::io
