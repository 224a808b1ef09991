// The fuser's time alignment: unsynchronised cameras on a moving device (the older view used
// at the newer stamp through the predicted motion), a stale camera dropped, one camera alone,
// no camera: not tracking; unknown cameras and out-of-order observations refused.
#include <gtest/gtest.h>

#include <algorithm>

#include "fusion_scene.hpp"

namespace vg::fusion {
namespace {

using test::camera_around;
using test::observe;
using test::pose;

const Eigen::Vector3d kCentre(0, 0, 0.7);
constexpr std::int64_t kPeriod = 16'666'667;  // 60 Hz

std::vector<RigCamera> two_cameras() {
  return {{"cam0", camera_around(kCentre, 0.7, -37.5)},
          {"cam1", camera_around(kCentre, 0.7, 37.5)}};
}

// The device at time t (ns): 0.3 m/s along x, 0.2 m/s along y, turning 1 rad/s about z.
RigidPose moving(std::int64_t t) {
  const double s = static_cast<double>(t) * 1e-9;
  return pose(10, -15, s * 180 / 3.14159265358979323846,
              kCentre + Eigen::Vector3d(-0.05 + 0.3 * s, 0.2 * s, 0));
}

// Two cameras at 60 Hz, the second half a period after the first; the worst position error of
// the fused poses after the first half second.
double worst_error_staggered(const FuserOptions& options, int* fused_two = nullptr) {
  Fuser f(two_cameras(), options);
  std::mt19937 rng(1);
  double worst = 0;
  for (int i = 0; i < 45; ++i) {
    for (int k = 0; k < 2; ++k) {
      const std::int64_t t = i * kPeriod + k * kPeriod / 2;
      FusedPose out;
      const RigCamera& c = f.rig()[static_cast<std::size_t>(k)];
      if (f.add(observe(c.id, t, c.world_from_camera, moving(t), 0, rng), out) !=
          AddStatus::Fused) {
        ADD_FAILURE() << "refused at " << t;
        return 1;
      }
      EXPECT_TRUE(out.tracking);
      EXPECT_EQ(out.capture_ns, t);
      if (i < 30) continue;  // the first fade (cam1 joining) and the velocity settle in 0.5 s
      if (fused_two && out.cameras.size() == 2) ++*fused_two;
      worst = std::max(worst, (out.world_from_device.translation - moving(t).translation).norm());
    }
  }
  return worst;
}

TEST(Fuser, TheOlderCameraIsUsedAtTheNewerStampThroughThePredictedMotion) {
  int two = 0;
  const double predicted = worst_error_staggered({}, &two);
  FuserOptions still;
  still.velocity_window_ns = 0;  // no prediction: the device taken as still between stamps
  const double unpredicted = worst_error_staggered(still);
  std::printf(
      "cameras half a period apart, device at 0.36 m/s and 1 rad/s: worst %.6f mm "
      "predicted, %.4f mm taken as still\n",
      1e3 * predicted, 1e3 * unpredicted);
  EXPECT_EQ(two, 30);            // every fused pose used both cameras
  EXPECT_LT(predicted, 1e-6);    // constant velocity: exact
  EXPECT_GT(unpredicted, 5e-4);  // 8.3 ms of 0.36 m/s is 3 mm, shared between the two views
}

// cam1's rig pose 3 mm and 0.3 degrees off, so that cam1 alone and both cameras disagree by
// over 1 mm; cam0 does not see the device in frames 30..59. The largest change of the fused
// pose's error from one pose to the next, and the largest at the two hand-overs.
struct Jumps {
  double anywhere{0}, at_handover{0};
  int one_camera{0};
};
Jumps handover_jumps(const FuserOptions& options) {
  std::vector<RigCamera> believed = two_cameras();
  const std::vector<RigCamera> real = two_cameras();
  believed[1].world_from_camera =
      test::compose(believed[1].world_from_camera, pose(0, 0.3, 0, {0.003, 0, 0}));
  Fuser f(believed, options);
  std::mt19937 rng(6);
  Jumps j;
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  std::size_t previous_cameras = 0;
  for (int i = 0; i < 90; ++i) {
    for (int k = 0; k < 2; ++k) {
      const std::int64_t t = i * kPeriod + k * kPeriod / 2;
      Observation o =
          observe(real[static_cast<std::size_t>(k)].id, t,
                  real[static_cast<std::size_t>(k)].world_from_camera, moving(t), 0, rng);
      if (k == 0 && i >= 30 && i < 60) o = Observation{"cam0", t, i, false, std::nullopt, {}};
      FusedPose out;
      if (f.add(o, out) != AddStatus::Fused || !out.tracking) {
        ADD_FAILURE() << "no pose at " << t;
        return j;
      }
      const Eigen::Vector3d error = out.world_from_device.translation - moving(t).translation;
      if (i >= 25) {  // after the start's own fade (cam1 joining cam0)
        const double jump = (error - previous).norm();
        j.anywhere = std::max(j.anywhere, jump);
        if (out.cameras.size() != previous_cameras) j.at_handover = std::max(j.at_handover, jump);
      }
      j.one_camera += out.cameras.size() == 1;
      previous = error;
      previous_cameras = out.cameras.size();
    }
  }
  return j;
}

TEST(Fuser, AHandOverFadesTheDifferenceInsteadOfJumping) {
  const Jumps faded = handover_jumps({});
  FuserOptions sharp;
  sharp.handover_ns = 0;
  const Jumps jumped = handover_jumps(sharp);
  std::printf(
      "rig 3 mm / 0.3 deg off, cam0 out for 0.5 s: largest change of the error between "
      "poses %.4f mm faded (%.4f at a hand-over), %.4f mm without fading (%.4f)\n",
      1e3 * faded.anywhere, 1e3 * faded.at_handover, 1e3 * jumped.anywhere,
      1e3 * jumped.at_handover);
  // The very first pose (cam0 alone, cam1 not heard yet), then cam1 alone while cam0 is out.
  EXPECT_EQ(faded.one_camera, 1 + 60);
  EXPECT_GT(jumped.at_handover, 1.2e-3);
  EXPECT_LT(faded.anywhere, 0.5e-3);
}

TEST(Fuser, AStaleCameraIsDroppedAndOneCameraAloneStillGivesThePose) {
  Fuser f(two_cameras());
  std::mt19937 rng(2);
  FusedPose out;
  const RigidPose d = moving(0);
  ASSERT_EQ(f.add(observe("cam1", 0, f.rig()[1].world_from_camera, d, 0, rng), out),
            AddStatus::Fused);
  EXPECT_EQ(out.cameras, std::vector<std::string>{"cam1"});
  const std::int64_t later = 100'000'000;  // beyond the 40 ms window
  ASSERT_EQ(f.add(observe("cam0", later, f.rig()[0].world_from_camera, moving(later), 0, rng), out),
            AddStatus::Fused);
  EXPECT_TRUE(out.tracking);
  EXPECT_EQ(out.cameras, std::vector<std::string>{"cam0"});
  EXPECT_EQ(out.max_shift_ns, 0);
  EXPECT_LT((out.world_from_device.translation - moving(later).translation).norm(), 1e-9);
}

TEST(Fuser, NoCameraSeeingTheDeviceGivesNoPose) {
  Fuser f(two_cameras());
  std::mt19937 rng(3);
  FusedPose out;
  ASSERT_EQ(f.add(observe("cam0", 10, f.rig()[0].world_from_camera, moving(0), 0, rng), out),
            AddStatus::Fused);
  ASSERT_TRUE(out.tracking);
  Observation lost;
  lost.camera = "cam0";
  lost.capture_ns = 20;
  ASSERT_EQ(f.add(lost, out), AddStatus::Fused);
  EXPECT_FALSE(out.tracking);
  EXPECT_TRUE(out.cameras.empty());
  // Three points are too few for a camera to contribute.
  Observation few = observe("cam1", 30, f.rig()[1].world_from_camera, moving(0), 0, rng);
  few.points.resize(3);
  ASSERT_EQ(f.add(few, out), AddStatus::Fused);
  EXPECT_FALSE(out.tracking);
}

TEST(Fuser, UnknownCamerasAndOutOfOrderObservationsAreRefused) {
  Fuser f(two_cameras());
  std::mt19937 rng(4);
  FusedPose out;
  EXPECT_EQ(f.add(observe("cam9", 10, f.rig()[0].world_from_camera, moving(0), 0, rng), out),
            AddStatus::UnknownCamera);
  ASSERT_EQ(f.add(observe("cam0", 10, f.rig()[0].world_from_camera, moving(0), 0, rng), out),
            AddStatus::Fused);
  EXPECT_EQ(f.add(observe("cam0", 10, f.rig()[0].world_from_camera, moving(0), 0, rng), out),
            AddStatus::OutOfOrder);
  EXPECT_EQ(f.add(observe("cam0", 5, f.rig()[0].world_from_camera, moving(0), 0, rng), out),
            AddStatus::OutOfOrder);
  EXPECT_EQ(f.camera_index("cam1"), 1);
  EXPECT_EQ(f.camera_index("cam9"), -1);
  EXPECT_THROW(Fuser({}), std::invalid_argument);
  EXPECT_THROW(Fuser({{"a", {}}, {"a", {}}}), std::invalid_argument);
}

TEST(Fuser, ABadSingleViewStartStillConvergesOnTheOtherCamerasPoints) {
  Fuser f(two_cameras());
  std::mt19937 rng(5);
  FusedPose out;
  const RigidPose d = moving(0);
  // cam0's own pose is 2 cm and 5 degrees off; the points are right.
  const RigidPose off = test::compose(test::inverse(f.rig()[0].world_from_camera),
                                      test::compose(pose(0, 5, 0, {0.02, 0, 0}), d));
  ASSERT_EQ(f.add(observe("cam1", 0, f.rig()[1].world_from_camera, d, 0, rng), out),
            AddStatus::Fused);
  Observation o = observe("cam0", 1, f.rig()[0].world_from_camera, d, 0, rng, &off);
  o.points.push_back(o.points.front());  // more points than cam1: the start is cam0's
  ASSERT_EQ(f.add(o, out), AddStatus::Fused);
  ASSERT_TRUE(out.tracking);
  EXPECT_EQ(out.cameras.size(), 2u);
  EXPECT_LT((out.world_from_device.translation - d.translation).norm(), 1e-6);
}

}  // namespace
}  // namespace vg::fusion
