// The synthetic rig: cameras placed around the device's path, each camera's scene the world
// scene seen from it (truth = T_world<-cam^-1 T_world<-dev), the device in every view.
#include "vg/synth/rig.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace vg::synth {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(Rig, CamerasLookAtTheCentreFromTheirDistance) {
  const Eigen::Vector3d centre(0.01, -0.02, 0.35);
  for (int n = 2; n <= 4; ++n) {
    RigSpec spec;
    spec.cameras = n;
    const auto rig = make_rig(spec, centre);
    ASSERT_EQ(rig.size(), static_cast<std::size_t>(n));
    for (const auto& c : rig) {
      const Pose& p = c.world_from_camera;
      EXPECT_NEAR((p.t - centre).norm(), spec.distance_m, 1e-12) << c.id;
      EXPECT_LT(((centre - p.t).normalized() - p.R.col(2)).norm(), 1e-12) << c.id;
      EXPECT_NEAR(p.R.determinant(), 1.0, 1e-12);
      EXPECT_NEAR(p.R.col(0).y(), 0.0, 1e-12) << "image x stays horizontal";
      EXPECT_GT(p.R.col(1).y(), 0.9) << "image y points down";
    }
    // The outermost cameras' axes, projected on the horizontal plane, are `spread` apart.
    const Eigen::Vector3d a = rig.front().world_from_camera.R.col(2);
    const Eigen::Vector3d b = rig.back().world_from_camera.R.col(2);
    const double yaw = std::atan2(b.x(), b.z()) - std::atan2(a.x(), a.z());
    EXPECT_NEAR(std::fabs(yaw) / kDeg, n == 4 ? 75.0 : 60.0, 1e-9);
    EXPECT_EQ(rig[1].id, "cam1");
    EXPECT_NE(rig[0].lens.fx(), rig[1].lens.fx()) << "each camera its own lens";
  }
}

TEST(Rig, BadSpecsAreRefused) {
  RigSpec spec;
  spec.cameras = 5;
  EXPECT_THROW((void)make_rig(spec, Eigen::Vector3d::Zero()), std::invalid_argument);
  spec.cameras = 2;
  spec.distance_m = 0;
  EXPECT_THROW((void)make_rig(spec, Eigen::Vector3d::Zero()), std::invalid_argument);
  spec.distance_m = 0.7;
  spec.spread_deg = 180;
  EXPECT_THROW((void)make_rig(spec, Eigen::Vector3d::Zero()), std::invalid_argument);
}

TEST(Rig, EachCameraSeesTheWorldMotionFromWhereItIs) {
  const Scene world = make_scene("mouse6d-lissajous");
  RigSpec spec;
  spec.cameras = 3;
  const auto rig = make_rig(spec, working_centre(world));
  const SyntheticCamera world_camera(world);
  for (std::size_t k = 0; k < rig.size(); ++k) {
    const Scene s = camera_scene(world, rig[k], static_cast<int>(k));
    EXPECT_NE(s.seed, world.seed);
    const SyntheticCamera cam(s);
    int all_visible = 0;
    for (std::int64_t f = 0; f < 600; f += 5) {
      const FrameTruth w = world_camera.truth(f), c = cam.truth(f);
      ASSERT_TRUE(w.pose && c.pose);
      const Pose& wc = rig[k].world_from_camera;
      const Eigen::Matrix3d r = wc.R.transpose() * w.pose->R;
      const Eigen::Vector3d t = wc.R.transpose() * (w.pose->t - wc.t);
      EXPECT_LT((c.pose->R - r).norm(), 1e-12);
      EXPECT_LT((c.pose->t - t).norm(), 1e-12);
      int visible = 0;
      for (const auto& led : c.leds) visible += led.visible && led.name != "Lt";
      all_visible += visible == 5;
    }
    EXPECT_EQ(all_visible, 120) << rig[k].id << ": the pattern in view all along the path";
  }
}

}  // namespace
}  // namespace vg::synth
