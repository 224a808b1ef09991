#include "vg/synth/rig.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "vg/camera/camera_file.hpp"
#include "vg/camera/rig_file.hpp"

namespace vg::synth {

Pose look_at(const Eigen::Vector3d& position, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - position).normalized();
  const Eigen::Vector3d down(0, 1, 0);
  const Eigen::Vector3d x_raw = down.cross(z);
  if (!(x_raw.norm() > 1e-6)) throw std::invalid_argument("look_at: a view along the vertical");
  const Eigen::Vector3d x = x_raw.normalized();
  const Eigen::Vector3d y = z.cross(x);
  Pose p;
  p.R.col(0) = x;
  p.R.col(1) = y;
  p.R.col(2) = z;
  p.t = position;
  return p;
}

camera::CameraModel rig_lens(int index, cv::Size image_size) {
  constexpr double kFovDeg[] = {37.0, 45.0, 40.0, 50.0};
  constexpr double kK1[] = {-0.2, -0.1, 0.0, -0.15};
  const int i = std::clamp(index, 0, 3);
  std::vector<double> distortion;
  if (kK1[i] != 0.0) distortion = {kK1[i], 0.0, 0.0, 0.0};
  return camera::from_fov(image_size.width, image_size.height,
                          kFovDeg[i] * std::numbers::pi / 180.0, distortion);
}

std::vector<RigCamera> make_rig(const RigSpec& spec, const Eigen::Vector3d& centre) {
  if (spec.cameras < 2 || spec.cameras > 4)
    throw std::invalid_argument("a rig has 2 to 4 cameras, not " + std::to_string(spec.cameras));
  if (!(spec.distance_m > 0.05 && spec.distance_m <= 20))
    throw std::invalid_argument("rig distance must be in (0.05, 20] m");
  constexpr double kDefaultSpread[] = {60.0, 60.0, 75.0};
  const double spread = spec.spread_deg < 0 ? kDefaultSpread[spec.cameras - 2] : spec.spread_deg;
  if (!(spread >= 0 && spread <= 170)) throw std::invalid_argument("rig spread must be 0..170 deg");
  const double deg = std::numbers::pi / 180.0;
  std::vector<RigCamera> rig;
  for (int i = 0; i < spec.cameras; ++i) {
    const double yaw = (-0.5 * spread + spread * i / (spec.cameras - 1)) * deg;
    const double elevation = (i % 2 == 0 ? 1.0 : -1.0) * spec.elevation_deg * deg;
    // From the centre towards the scene's own camera (-z), turned by yaw about y, raised by
    // elevation (up is -y).
    const Eigen::Vector3d dir(std::sin(yaw) * std::cos(elevation), -std::sin(elevation),
                              -std::cos(yaw) * std::cos(elevation));
    rig.push_back({"cam" + std::to_string(i), look_at(centre + spec.distance_m * dir, centre),
                   rig_lens(i, spec.image_size)});
  }
  return rig;
}

Eigen::Vector3d working_centre(const Scene& world) {
  const std::int64_t frames = world.frame_count() > 0 ? world.frame_count() : 1;
  const std::int64_t step = std::max<std::int64_t>(1, frames / 2000);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (std::int64_t k = 0; k < frames; k += step, ++n)
    sum += world.motion.at(static_cast<double>(k)).pose.t;
  return sum / n;
}

Scene camera_scene(const Scene& world, const RigCamera& cam, int index) {
  Scene s = world;
  s.name = world.name + "@" + cam.id;
  s.camera = cam.lens;
  s.seed = world.seed + 7919u * static_cast<std::uint64_t>(index + 1);
  const Eigen::Matrix3d r_cw = cam.world_from_camera.R.transpose();
  const Eigen::Vector3d t_cw = -r_cw * cam.world_from_camera.t;
  const Motion world_motion = world.motion;
  s.motion = Motion(world_motion.name(), world_motion.frame_count(),
                    [world_motion, r_cw, t_cw](double frame_time) {
                      MotionSample m = world_motion.at(frame_time);
                      m.pose.t = r_cw * m.pose.t + t_cw;
                      m.pose.R = r_cw * m.pose.R;
                      return m;
                    });
  s.distractors.clear();  // image positions of the world camera's view
  return s;
}

RigCameraOfFile read_rig_camera(const std::string& rig_path, const std::string& id) {
  camera::RigFile rig;
  try {
    rig = camera::read_rig_file(rig_path);
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string("rig: ") + e.what());
  }
  std::string known;
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    const camera::RigCameraPose& c = rig.cameras[i];
    known += (known.empty() ? "" : ", ") + c.id;
    if (c.id != id) continue;
    if (c.camera_file.empty())
      throw std::invalid_argument("rig file " + rig_path + ": camera '" + id +
                                  "' has no camera_file (its lens)");
    const std::filesystem::path lens =
        std::filesystem::path(rig_path).parent_path() / c.camera_file;
    Pose pose;
    pose.R = c.rotation;
    pose.t = c.position_m;
    try {
      return {{c.id, pose, camera::read_camera_file(lens.string())}, static_cast<int>(i)};
    } catch (const std::exception& e) {
      throw std::invalid_argument("rig file " + rig_path + ": camera '" + id + "': " + e.what());
    }
  }
  throw std::invalid_argument("rig file " + rig_path + ": no camera '" + id + "' (it has " + known +
                              ")");
}

double clock_frame_time(const Scene& scene, std::int64_t stamp_ns) {
  const std::int64_t frames = scene.frame_count();
  if (frames <= 0) return static_cast<double>(stamp_ns) * 1e-9 * scene.fps;
  const auto period_ns =
      static_cast<std::int64_t>(std::llround(static_cast<double>(frames) * 1e9 / scene.fps));
  std::int64_t phase = stamp_ns % period_ns;
  if (phase < 0) phase += period_ns;
  return std::min(static_cast<double>(phase) * 1e-9 * scene.fps, static_cast<double>(frames));
}

}  // namespace vg::synth
