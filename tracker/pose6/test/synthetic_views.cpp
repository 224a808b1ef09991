#include "synthetic_views.hpp"

#include <cmath>
#include <numbers>

#include <opencv2/calib3d.hpp>

#include "vg/identify/pattern.hpp"
#include "vg/pose6/rotation.hpp"

namespace vg::pose6::testing {

SyntheticCamera SyntheticCamera::thesis(double k1) {
  SyntheticCamera c;
  const double f = 0.5 * c.width / std::tan(0.5 * 37.0 * std::numbers::pi / 180.0);
  c.k = (cv::Mat_<double>(3, 3) << f, 0, 0.5 * (c.width - 1), 0, f, 0.5 * (c.height - 1), 0, 0, 1);
  c.dist = (cv::Mat_<double>(1, 5) << k1, 0, 0, 0, 0);
  return c;
}

std::vector<Eigen::Vector2d> project(const SyntheticCamera& camera,
                                     const std::vector<Eigen::Vector2d>& model,
                                     const Eigen::Matrix3d& r, const Eigen::Vector3d& t,
                                     double noise_px, std::mt19937& rng) {
  std::vector<cv::Point3d> object;
  for (const auto& m : model) object.emplace_back(m.x(), m.y(), 0.0);
  const Eigen::Vector3d rv = rotation_vector_from_rotation(r);
  const cv::Vec3d rvec(rv.x(), rv.y(), rv.z()), tvec(t.x(), t.y(), t.z());
  std::vector<cv::Point2d> px;
  cv::projectPoints(object, rvec, tvec, camera.k, camera.dist, px);
  std::normal_distribution<double> noise(0.0, noise_px);
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : px) {
    out.emplace_back(p.x + (noise_px > 0 ? noise(rng) : 0.0),
                     p.y + (noise_px > 0 ? noise(rng) : 0.0));
  }
  return out;
}

Eigen::Vector2d led_position(std::string_view name) {
  static const identify::Pattern pattern = identify::default_pattern();
  const cv::Point2d p =
      pattern.leds().at(static_cast<std::size_t>(pattern.index_of(name).value())).position_m;
  return {p.x, p.y};
}

Correspondences pattern_view(const SyntheticCamera& camera, const Eigen::Matrix3d& r,
                             const Eigen::Vector3d& t, double noise_px, std::mt19937& rng,
                             bool with_interior) {
  Correspondences c;
  for (const char* led : {"L2", "L3", "L4", "L5"}) c.model.push_back(led_position(led));
  if (with_interior) {
    c.model.push_back(led_position("L1"));
    c.model.push_back(led_position("Lt"));
  }
  c.image = project(camera, c.model, r, t, noise_px, rng);
  return c;
}

std::vector<ProtocolPose> protocol_poses(const SyntheticCamera& camera, double z_m,
                                         double angle_deg, double fraction) {
  const double a = angle_deg * std::numbers::pi / 180.0;
  const Eigen::Matrix3d r = rotation_from_euler_xyz({a, a, a});
  const double f = camera.focal_px();
  const double half_x = fraction * 0.5 * camera.width / f * z_m;
  const double half_y = fraction * 0.5 * camera.height / f * z_m;
  std::vector<ProtocolPose> poses;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      poses.push_back({r, {-half_x + half_x * 0.5 * i, -half_y + half_y * 0.5 * j, z_m}});
    }
  }
  return poses;
}

}  // namespace vg::pose6::testing
