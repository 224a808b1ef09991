#pragma once
// Several synthetic cameras around one working volume (a rig): one scripted device seen from two
// to four cameras, each with its own pose in the world and its own lens. The world frame is the
// frame the scene's motion is given in (the frame of the scene's own camera); each camera's
// scene is the same device and motion seen from where that camera is:
//   T_cam<-dev(t) = T_world<-cam^-1 T_world<-dev(t)
// so SyntheticCamera renders it unchanged. docs/synth.md, "Several cameras".
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vg/camera/camera_model.hpp"
#include "vg/synth/pose.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::synth {

struct RigCamera {
  std::string id;          // "cam0", "cam1", ... (its folder and DDS camera id)
  Pose world_from_camera;  // p_world = R p_cam + t: the camera's pose in the world
  camera::CameraModel lens;
};

struct RigSpec {
  int cameras{2};             // 2..4
  double distance_m{0.7};     // each camera to the working centre
  double spread_deg{-1};      // yaw between the outermost cameras; < 0: 60, 60, 75 for 2, 3, 4
  double elevation_deg{8.0};  // cameras alternately this much above and below the centre
  cv::Size image_size{640, 480};
};

// A camera at `position` (world) looking at `target`, its image y axis as close to the world's
// +y (down) as the view allows. Throws std::invalid_argument when the view is along +-y.
Pose look_at(const Eigen::Vector3d& position, const Eigen::Vector3d& target);

// The rig of `spec` around `centre` (world): cameras on an arc at yaw -spread/2 .. +spread/2
// about the world's -z direction from the centre (where the scene's own camera looks from), each
// looking at the centre, with the lenses of rig_lens(i). Throws std::invalid_argument for a
// camera count outside 2..4, a distance outside (0.05, 20] m or a spread outside [0, 170].
std::vector<RigCamera> make_rig(const RigSpec& spec, const Eigen::Vector3d& centre);

// Camera i's lens: horizontal FOV 37, 45, 40, 50 degrees with k1 = -0.2, -0.1, 0, -0.15.
camera::CameraModel rig_lens(int index, cv::Size image_size);

// The middle of the device's path: the mean of its positions over the scene's frames (at most
// 2000 sampled); the device's position when it has no path.
Eigen::Vector3d working_centre(const Scene& world);

// The scene camera `cam` sees: `world`'s device and motion re-expressed in that camera's frame,
// its lens, and its own noise seed (world.seed + 7919 * (index + 1)), so no two cameras share
// their noise.
Scene camera_scene(const Scene& world, const RigCamera& cam, int index);

// Camera `id` of the rig file `rig_path` (docs/camera.md, "Rig file"; its frame the scene's world
// frame, as vg-synth --rig writes it): its pose, and its lens from its camera_file (relative to
// the rig file); also its place in the file (the index camera_scene takes). Throws
// std::invalid_argument naming the file and the camera: an unreadable rig or camera file, no
// camera `id` (listing the rig's), no camera_file.
struct RigCameraOfFile {
  RigCamera camera;
  int index{0};
};
RigCameraOfFile read_rig_camera(const std::string& rig_path, const std::string& id);

// The script's time (frames) of a camera whose motion runs on the capture clock: the stamp
// (ns) modulo the motion's period (frame_count / fps seconds), times the scene's fps; the stamp
// times the fps for an endless motion. Processes that read one clock (CLOCK_MONOTONIC of one
// kernel, or any clock the machines keep in step) see the device where it is at that stamp,
// whenever each of them started: the script's epoch is the clock's zero.
double clock_frame_time(const Scene& scene, std::int64_t stamp_ns);

}  // namespace vg::synth
