// Bad input gets a reason, never a crash, a NaN or an invented pose: random and hostile
// point sets through every solver.
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "synthetic_views.hpp"
#include "vg/pose6/autocal_pose_solver.hpp"
#include "vg/pose6/calibrated_pose_solver.hpp"
#include "vg/pose6/homography.hpp"

namespace vg::pose6 {
namespace {

void expect_sane(const Expected<Pose6>& pose) {
  if (!pose) {
    EXPECT_FALSE(pose.error().empty());
    return;
  }
  EXPECT_TRUE(pose->position_m.allFinite());
  EXPECT_TRUE(pose->rotation.allFinite());
  EXPECT_TRUE(pose->euler_deg.allFinite());
  EXPECT_GT(pose->position_m.z(), 0.0);
  EXPECT_LT((pose->rotation.transpose() * pose->rotation - Eigen::Matrix3d::Identity()).norm(),
            1e-9);
  EXPECT_TRUE(std::isfinite(pose->reprojection_rms_px));
  for (double q : pose->quaternion_wxyz) EXPECT_TRUE(std::isfinite(q));
}

TEST(Robustness, RandomAndHostilePointSetsNeverGiveNanPoses) {
  const auto synth = testing::SyntheticCamera::thesis(-0.2);
  CalibratedPoseSolver calibrated(synth.model());
  AutocalPoseSolver autocal(AutocalPoseSolver::options_for_image(640, 480));
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> px(-200.0, 840.0);
  std::uniform_int_distribution<int> hostile(0, 9);
  const double inf = std::numeric_limits<double>::infinity();
  int poses = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Correspondences c;
    for (const char* led : {"L2", "L3", "L4", "L5", "L1", "Lt"}) {
      c.model.push_back(testing::led_position(led));
      Eigen::Vector2d p(px(rng), px(rng));
      switch (hostile(rng)) {
        case 0:
          p.x() = std::nan("");
          break;
        case 1:
          p.y() = inf;
          break;
        case 2:
          p = Eigen::Vector2d(320, 240);
          break;  // coincident with others
        case 3:
          p.y() = 0.5 * p.x();
          break;  // towards collinear
        case 4:
          p *= 1e12;
          break;
        default:
          break;
      }
      c.image.push_back(p);
    }
    if (trial % 2) {
      c.model.resize(4);
      c.image.resize(4);
    }
    const auto a = calibrated.solve(c);
    const auto b = autocal.solve(c);
    expect_sane(a);
    expect_sane(b);
    poses += a.ok() + b.ok();
    const auto h = homography_dlt(c.model, c.image);
    if (h) {
      EXPECT_TRUE(h->allFinite());
    }
  }
  // Random points are mostly unexplainable by a rigid pattern: few poses, all sane.
  std::printf("random point sets: %d poses out of 4000 solves\n", poses);
  EXPECT_LT(poses, 400);
}

}  // namespace
}  // namespace vg::pose6
