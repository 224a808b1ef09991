#pragma once
// Test helper: the image of a pattern through an ideal 640x480, 37-degree camera.
#include <cmath>
#include <numbers>
#include <vector>

#include <opencv2/calib3d.hpp>

#include "vg/detect/target.hpp"
#include "vg/identify/pattern.hpp"

namespace vg::identify::test {

constexpr double kDeg = std::numbers::pi / 180;

inline cv::Matx33d thesis_k() {
  const double f = 320 / std::tan(18.5 * kDeg);
  return {f, 0, 319.5, 0, f, 239.5, 0, 0, 1};
}

// R = Rx(rx) Ry(ry) Rz(rz) (docs/design.md 4), angles in degrees.
inline cv::Matx33d rotation(double rx, double ry, double rz) {
  const double a = rx * kDeg, b = ry * kDeg, c = rz * kDeg;
  const cv::Matx33d X(1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a));
  const cv::Matx33d Y(std::cos(b), 0, std::sin(b), 0, 1, 0, -std::sin(b), 0, std::cos(b));
  const cv::Matx33d Z(std::cos(c), -std::sin(c), 0, std::sin(c), std::cos(c), 0, 0, 0, 1);
  return X * Y * Z;
}

// One blob per LED, in pattern order, skipping the LEDs whose names are in `hidden`.
inline std::vector<detect::Target> project(const Pattern& p, const cv::Matx33d& r, cv::Vec3d t,
                                           const std::vector<std::string>& hidden = {}) {
  std::vector<detect::Target> out;
  for (const PatternLed& l : p.leds()) {
    bool skip = false;
    for (const auto& h : hidden) skip = skip || h == l.name;
    if (skip) continue;
    const cv::Vec3d pc = r * cv::Vec3d(l.position_m.x, l.position_m.y, 0) + t;
    const cv::Vec3d uv = thesis_k() * pc;
    out.push_back(detect::Target{{uv[0] / uv[2], uv[1] / uv[2]}, 12, {}, 220});
  }
  return out;
}

}  // namespace vg::identify::test
