#pragma once
// Fusion of several unsynchronised cameras' observations of one 6-DOF device into one pose in
// the rig's (world) frame. docs/fusion.md.
//  - Each camera's latest observation is kept; a new one from a camera replaces its previous
//    (one not newer than the previous is refused: out of order).
//  - On each accepted observation the pose is solved at the newest capture stamp t among the
//    cameras' latest observations, from every camera whose latest observation sees the device
//    (at least min_points points) and is at most match_window_ns older than t: a stale camera is
//    dropped.
//  - An older observation (stamp c < t) is used at t through the device's motion between c and
//    t, predicted at constant velocity (linear and angular, in the world frame) from the last
//    two fused poses; without them (start, a gap over velocity_window_ns) the device is taken
//    as still.
//  - The solve (multi_view_solver.hpp) starts from the best single-view pose (most points, then
//    newest) mapped through the rig and predicted to t. No camera sees the device: a pose that
//    is not tracking, never an invented one.
//  - Hand-over: when the contributing cameras change, the new solution differs from the old
//    one by the error of the cameras that left or joined (along a single camera's line of sight
//    up to a millimetre or more). That difference of positions, measured at one instant, is
//    added to the new solution and faded out linearly over handover_ns, so the position does
//    not jump (the orientation is the new solution's: its step is the smaller error): a camera
//    joining, the old cameras' solution now against all of them; a camera leaving, the last
//    fused pose against the remaining cameras' solution from the same (previous) views. Any
//    other change (one camera for another) starts without a fade.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vg/fusion/multi_view_solver.hpp"

namespace vg::fusion {

struct RigCamera {
  std::string id;
  RigidPose world_from_camera;  // p_world = R p_camera + t
};

// What one camera saw of the device in one frame.
struct Observation {
  std::string camera;
  std::int64_t capture_ns{0};
  std::int64_t frame{0};
  bool tracking{false};                         // the camera sees the device
  std::optional<RigidPose> camera_from_device;  // its single-view pose, while tracking
  std::vector<ViewPoint> points;
};

struct FuserOptions {
  std::int64_t match_window_ns{40'000'000};      // another camera's observation at most this old
  std::int64_t velocity_window_ns{100'000'000};  // fused poses this close give the velocity
  int min_points{4};                             // a camera with fewer does not contribute
  std::int64_t handover_ns{100'000'000};         // fade of a hand-over's difference (0: none)
  SolveOptions solve;
};

struct FusedPose {
  std::int64_t capture_ns{0};  // the newest contributing observation's stamp (t)
  std::int64_t frame{0};       // that observation's frame index
  bool tracking{false};
  RigidPose world_from_device;       // while tracking
  std::vector<std::string> cameras;  // the contributing cameras, in rig order
  int points{0};
  double rms_sigma{0};
  std::int64_t max_shift_ns{0};  // the largest t - c of a contributing observation
  bool predicted{false};         // a constant-velocity prediction was applied
  double handover_m{0};          // the fading hand-over difference still added (position)
};

enum class AddStatus { Fused, UnknownCamera, OutOfOrder };

class Fuser {
 public:
  // Throws std::invalid_argument for no camera or an id twice.
  explicit Fuser(std::vector<RigCamera> rig, FuserOptions options = {});

  // Takes one observation; `out` is the fused pose at the newest stamp when Fused.
  AddStatus add(const Observation& observation, FusedPose& out);

  // Index of the camera in the rig, -1 if not in it.
  int camera_index(const std::string& id) const;
  const std::vector<RigCamera>& rig() const { return rig_; }
  // The latest observation of rig camera `index`, nullptr before its first.
  const Observation* latest(std::size_t index) const {
    return latest_[index] ? &*latest_[index] : nullptr;
  }
  // Whether an observation can contribute (sees the device with enough points).
  bool usable(const Observation& o) const {
    return o.tracking && o.camera_from_device &&
           static_cast<int>(o.points.size()) >= options_.min_points;
  }
  const FuserOptions& options() const { return options_; }

 private:
  struct Motion {
    Eigen::Vector3d linear{Eigen::Vector3d::Zero()};   // m/s
    Eigen::Vector3d angular{Eigen::Vector3d::Zero()};  // rad/s, world frame
  };
  std::optional<Motion> velocity(std::int64_t t) const;
  FusedPose fuse(std::int64_t t);

  std::vector<RigCamera> rig_;
  FuserOptions options_;
  std::vector<std::optional<Observation>> latest_;  // per rig camera
  struct Stamped {
    std::int64_t t{0};
    RigidPose pose;
  };
  static constexpr std::size_t kHistory = 4;
  std::vector<Stamped> history_;  // the last kHistory tracking fused poses, oldest first
  struct CameraView {
    std::string id;
    View view;
  };
  void hand_over(std::int64_t t, const std::vector<CameraView>& views, const RigidPose& solved);
  RigidPose faded(std::int64_t t, const RigidPose& solved) const;
  std::vector<std::string> cameras_;    // of the last fused pose
  std::vector<CameraView> last_views_;  // its views (shifted to its stamp)
  RigidPose last_output_;
  std::int64_t handover_start_{0};
  Eigen::Vector3d handover_t_{Eigen::Vector3d::Zero()};
};

}  // namespace vg::fusion
