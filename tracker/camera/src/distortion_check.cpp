#include "vg/camera/distortion_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <tuple>

namespace vg::camera {
namespace {

constexpr std::array<const char*, 14> kNames = {"k1", "k2", "p1", "p2", "k3", "k4", "k5",
                                                "k6", "s1", "s2", "s3", "s4", "tx", "ty"};

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

double bound_of(std::size_t index) {
  if (index == 2 || index == 3 || (index >= 8 && index <= 11)) return kMaxTangentialCoefficient;
  if (index >= 12) return kMaxTiltRad;
  return kMaxRadialCoefficient;
}

struct Radial {
  double k[6]{};  // k1..k6

  double numerator(double r2) const { return 1 + r2 * (k[0] + r2 * (k[1] + r2 * k[2])); }
  double denominator(double r2) const { return 1 + r2 * (k[3] + r2 * (k[4] + r2 * k[5])); }
  // Distorted radius of an undistorted normalised radius r (OpenCV's radial factor).
  double distorted(double r) const { return r * numerator(r * r) / denominator(r * r); }

  std::string names() const {
    std::string s;
    for (int i = 0; i < 6; ++i)
      if (k[i] != 0) s += (s.empty() ? "k" : ", k") + std::to_string(i + 1) + " " + number(k[i]);
    return s;
  }
};

// Largest normalised (distorted) radius of the image: its farthest corner pixel's outer edge.
double corner_radius(const Intrinsics& k, cv::Size size) {
  double radius = 0;
  for (double u : {-0.5, size.width - 0.5})
    for (double v : {-0.5, size.height - 0.5}) {
      const double y = (v - k.cy) / k.fy;
      const double x = (u - k.cx - k.skew * y) / k.fx;
      radius = std::max(radius, std::hypot(x, y));
    }
  return radius;
}

// Beyond the walk's checks: a polynomial model's k1 beyond any lens.
std::optional<std::string> polynomial_problem(std::span<const double> d) {
  for (std::size_t i = 5; i < 8 && i < d.size(); ++i)
    if (d[i] != 0) return std::nullopt;  // rational: k1 may cancel with k4
  if (!d.empty() && std::abs(d[0]) > kMaxPolynomialK1)
    return "'distortion_coefficients' k1 = " + number(d[0]) + " is beyond +-" +
           number(kMaxPolynomialK1) + " for a polynomial (plumb_bob) model: no real lens";
  return std::nullopt;
}

}  // namespace

std::optional<std::string> field_of_view_problem(const Intrinsics& k, cv::Size size) {
  const auto fov_deg = [](double pixels, double focal) {
    return 2 * std::atan(pixels / (2 * focal)) * 180 / std::numbers::pi;
  };
  const double horizontal = fov_deg(size.width, k.fx), vertical = fov_deg(size.height, k.fy);
  for (const auto& [name, focal, fov, px] : {std::tuple{"fx", k.fx, horizontal, size.width},
                                             std::tuple{"fy", k.fy, vertical, size.height}})
    if (!(fov >= kMinFovDeg && fov <= kMaxFovDeg))
      return "'camera_matrix' " + std::string(name) + " " + number(focal) +
             " px gives a field of view of " + number(fov) + " degrees over " + std::to_string(px) +
             " px (" + number(kMinFovDeg) + " to " + number(kMaxFovDeg) +
             " are allowed; a focal length in another unit?)";
  return std::nullopt;
}

std::optional<std::string> distortion_problem(const CameraModel& model) {
  return distortion_problem(model.intrinsics(), model.image_size(), model.distortion());
}

std::optional<std::string> distortion_problem(const Intrinsics& intrinsics, cv::Size image_size,
                                              std::span<const double> d) {
  for (std::size_t i = 0; i < d.size() && i < kNames.size(); ++i)
    if (!(std::abs(d[i]) <= bound_of(i)))
      return "'distortion_coefficients' " + std::string(kNames[i]) + " = " + number(d[i]) +
             " is beyond +-" + number(bound_of(i)) + " (no real lens; a unit or file mix-up?)";

  Radial radial;
  const std::array<std::size_t, 6> radial_index = {0, 1, 4, 5, 6, 7};
  for (int i = 0; i < 6; ++i)
    if (radial_index[i] < d.size()) radial.k[i] = d[radial_index[i]];
  const std::string coefficients = "'distortion_coefficients' (" + radial.names() + ")";

  // Walk out from the centre until the distorted radius reaches the image corner's: on the way
  // it must grow at every step (else two radii map to one and undistortion is ambiguous).
  const double corner = corner_radius(intrinsics, image_size);
  const double r_end = kMaxCornerStretch * corner;
  constexpr int kSteps = 4000;
  double previous = 0;
  for (int i = 1; i <= kSteps; ++i) {
    const double r = r_end * i / kSteps;
    if (!(radial.denominator(r * r) > 0))
      return coefficients + ": the rational model's denominator reaches 0 at normalised radius " +
             number(r) + ", inside the image (corner " + number(corner) + ")";
    const double rho = radial.distorted(r);
    if (!(rho > previous))
      return coefficients + ": the distorted radius stops growing at " + number(previous) +
             " (normalised), inside the image corner's " + number(corner) +
             ": undistortion is not defined there";
    if (rho >= corner) {
      if (corner / r > kMaxCornerStretch)
        return coefficients + ": the image corner is stretched " + number(corner / r) +
               " times its undistorted radius (a real lens: under " + number(kMaxCornerStretch) +
               ")";
      return polynomial_problem(d);
    }
    previous = rho;
  }
  return coefficients + ": the image corner is squeezed to under 1/" + number(kMaxCornerStretch) +
         " of its undistorted radius";
}

}  // namespace vg::camera
