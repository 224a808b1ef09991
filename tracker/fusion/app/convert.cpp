#include "convert.hpp"

#include <cmath>

#include "vg/pose6/rotation.hpp"

namespace vg::fusion::app {

Observation observation_of(const record::Observation6Sample& s) {
  Observation o;
  o.camera = s.camera;
  o.capture_ns = s.header.capture_ns;
  o.frame = s.header.frame;
  o.tracking = s.state == record::TrackingState::Tracking;
  if (o.tracking && s.position_m && s.quaternion_wxyz) {
    const auto& p = *s.position_m;
    o.camera_from_device = RigidPose{pose6::rotation_from_quaternion_wxyz(*s.quaternion_wxyz),
                                     Eigen::Vector3d(p[0], p[1], p[2])};
  }
  for (const auto& l : s.points)
    o.points.push_back({Eigen::Vector3d(l.model_m[0], l.model_m[1], l.model_m[2]),
                        Eigen::Vector2d(l.normalised[0], l.normalised[1]), l.sigma});
  return o;
}

record::Pose6Sample pose6_of(const FusedPose& f, const std::string& device) {
  record::Pose6Sample s;
  s.header.device = device;
  s.header.frame = f.frame;
  s.header.capture_ns = f.capture_ns;
  s.state = f.tracking ? record::TrackingState::Tracking : record::TrackingState::Lost;
  if (!f.tracking) return s;
  const Eigen::Vector3d& t = f.world_from_device.translation;
  s.position_m = {t.x(), t.y(), t.z()};
  s.quaternion_wxyz = pose6::quaternion_wxyz_from_rotation(f.world_from_device.rotation);
  const Eigen::Vector3d e =
      pose6::euler_xyz_from_rotation(f.world_from_device.rotation) * (180.0 / M_PI);
  s.euler_deg = {e.x(), e.y(), e.z()};
  s.leds = f.points;
  return s;
}

std::string camera_list(const std::vector<std::string>& cameras) {
  if (cameras.empty()) return "none";
  std::string s;
  for (const auto& c : cameras) s += (s.empty() ? "" : "+") + c;
  return s;
}

}  // namespace vg::fusion::app
