#include "vg/protocol/mouse6d_range.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace vg::protocol {

PoseCheck6 check_pose6(const Mouse6dSetup& setup, const synth::Pose& pose, int frames,
                       const HoldRule6& rule, const std::string& case_name,
                       std::vector<Record6>* records, const device::Mouse6dProcessing& processing) {
  PoseCheck6 c;
  c.min_led_flux_dn = c.min_led_peak_dn = std::numeric_limits<double>::infinity();
  c.visible_leds = std::numeric_limits<int>::max();
  std::vector<double> z_raw, z_filtered;
  const double tolerance_m =
      std::max(rule.min_position_tolerance_m, rule.position_tolerance_of_z * pose.t.z());
  run_mouse6d_frames(
      setup, synth::static_motion(pose, frames), {},
      [&](const Frame6& f) {
        if (records) records->push_back(make_record("range", case_name, f));
        ++c.frames;
        c.visible_leds = std::min(c.visible_leds, f.visible_leds);
        if (f.visible_leds > 0) {
          c.min_led_flux_dn = std::min(c.min_led_flux_dn, f.min_led_flux_dn);
          c.min_led_peak_dn = std::min(c.min_led_peak_dn, f.min_led_peak_dn);
        }
        if (!f.raw) {
          if (c.failure.empty()) c.failure = f.failure;
          return;
        }
        ++c.tracked;
        const double e_pos = (f.raw->position_m - pose.t).norm();
        const double e_ang = angle_error_deg(*f.raw, pose);
        c.position_m.add(e_pos);
        c.angle_deg.add(e_ang);
        if (e_pos > tolerance_m || e_ang > rule.angle_tolerance_deg) {
          ++c.false_poses;
          if (c.failure.empty()) {
            std::ostringstream os;
            os << std::fixed << std::setprecision(1) << "false pose (" << e_pos * 1e3 << " mm, "
               << e_ang << " deg off)";
            c.failure = os.str();
          }
        }
        z_raw.push_back(f.raw->position_m.z());
        if (f.filtered) z_filtered.push_back(f.filtered->position_m.z());
      },
      processing);
  if (c.visible_leds == std::numeric_limits<int>::max()) c.visible_leds = 0;
  if (!std::isfinite(c.min_led_flux_dn)) c.min_led_flux_dn = 0;
  if (!std::isfinite(c.min_led_peak_dn)) c.min_led_peak_dn = 0;
  c.z_raw = spread(z_raw);
  c.z_filtered = spread(z_filtered);
  return c;
}

RangeZ6 measure_range_z6(const Mouse6dSetup& setup, const std::array<double, 3>& euler_deg,
                         double start_z_m, const std::vector<double>& near_z_m,
                         const std::vector<double>& far_z_m, int frames_per_depth,
                         std::vector<Record6>* records,
                         const device::Mouse6dProcessing& processing) {
  RangeZ6 r;
  r.euler_deg = euler_deg;
  auto at = [&](double z) {
    std::ostringstream name;
    name << "z " << z << " m";
    DepthPoint6 p{z,
                  check_pose6(setup, pose_deg(euler_deg[0], euler_deg[1], euler_deg[2], {0, 0, z}),
                              frames_per_depth, {}, name.str(), records, processing)};
    r.points.push_back(p);
    return p;
  };
  if (!at(start_z_m).check.holds()) {
    r.below_min = r.above_max = describe_failure(r.points.back().check);
    return r;
  }
  r.min_z_m = r.max_z_m = start_z_m;
  for (double z : near_z_m) {
    const DepthPoint6 p = at(z);
    if (!p.check.holds()) {
      r.below_min = describe_failure(p.check);
      break;
    }
    r.min_z_m = z;
  }
  for (double z : far_z_m) {
    const DepthPoint6 p = at(z);
    if (!p.check.holds()) {
      r.above_max = describe_failure(p.check);
      break;
    }
    r.max_z_m = z;
  }
  std::sort(r.points.begin(), r.points.end(),
            [](const DepthPoint6& a, const DepthPoint6& b) { return a.z_m < b.z_m; });
  return r;
}

AngleRange6 measure_angle_range6(const Mouse6dSetup& setup, int axis, double z_m, double step_deg,
                                 double limit_deg, int frames_per_angle,
                                 std::vector<Record6>* records,
                                 const device::Mouse6dProcessing& processing) {
  AngleRange6 r;
  r.axis = axis;
  r.z_m = z_m;
  static constexpr const char* kAxis[] = {"rx", "ry", "rz"};
  auto at = [&](double angle) {
    std::array<double, 3> e{0, 0, 0};
    e[static_cast<std::size_t>(axis)] = angle;
    std::ostringstream name;
    name << kAxis[axis] << " " << angle << " deg";
    r.points.emplace_back(
        angle, check_pose6(setup, pose_deg(e[0], e[1], e[2], {0, 0, z_m}), frames_per_angle, {},
                           name.str(), records, processing));
    return r.points.back().second;
  };
  if (!at(0).holds()) {
    r.below_min = r.above_max = describe_failure(r.points.back().second);
    return r;
  }
  r.min_deg = r.max_deg = 0;
  const int steps = static_cast<int>(std::floor(limit_deg / step_deg + 1e-9));
  for (int sign : {-1, 1}) {
    for (int i = 1; i <= steps; ++i) {
      const double angle = sign * i * step_deg;
      const PoseCheck6 c = at(angle);
      if (!c.holds()) {
        (sign < 0 ? r.below_min : r.above_max) = describe_failure(c);
        break;
      }
      (sign < 0 ? r.min_deg : r.max_deg) = angle;
    }
  }
  std::sort(r.points.begin(), r.points.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  return r;
}

std::string describe_failure(const PoseCheck6& c) {
  std::ostringstream os;
  if (c.failure.empty())
    os << "holds";
  else
    os << c.failure;
  os << " (" << c.tracked << "/" << c.frames << " tracked; " << c.visible_leds
     << " LEDs in view, faintest " << std::fixed << std::setprecision(0) << c.min_led_flux_dn
     << " DN in all, peak " << c.min_led_peak_dn << " DN)";
  return os.str();
}

}  // namespace vg::protocol
