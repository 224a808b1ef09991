#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "vg/camera/camera_model.hpp"
#include "vg/pose4/pinhole_model.hpp"
#include "vg/pose4/thesis_model.hpp"
#include "vg/pose4/tilt.hpp"

namespace vg::pose4 {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kB = 0.100;

camera::CameraModel distorted_camera() {
  return camera::from_fov(640, 480, 37 * kDeg, {-0.2, 0, 0, 0, 0});
}

TEST(ThesisModel, ExactOnAnIdealLensForAPerpendicularDevice) {
  const camera::CameraModel cam = camera::from_fov(640, 480, 37 * kDeg);
  const ThesisModel model(640, 480, 37 * kDeg, kB);
  for (double x : {-0.3, 0.0, 0.25})
    for (double y : {-0.2, 0.0, 0.15})
      for (double z : {0.5, 1.0, 2.0})
        for (double roll : {0.0, 30 * kDeg, -80 * kDeg}) {
          const auto [a, b] = project_device(cam, kB, {x, y, z}, roll, 0.0);
          const auto p = model.solve(a, b);
          ASSERT_TRUE(p);
          EXPECT_NEAR(p->position_m[0], x, 1e-9);
          EXPECT_NEAR(p->position_m[1], y, 1e-9);
          EXPECT_NEAR(p->position_m[2], z, 1e-9);
          EXPECT_NEAR(p->roll_rad, roll, 1e-9);
        }
}

TEST(ThesisModel, Eq413GivesTheKnownDepth) {
  // 640 px wide, 37 deg: f = 320 / tan(18.5 deg) = 956.5 px; a 100 mm baseline 95.65 px long
  // means the image is 669 mm wide there (eq. 4.1.1) and Z = 1 m (eq. 4.1.3).
  const ThesisModel model(640, 480, 37 * kDeg, kB);
  const double f = 320 / std::tan(18.5 * kDeg);
  const auto p = model.solve({319.5 - f * 0.05, 239.5}, {319.5 + f * 0.05, 239.5});
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->position_m[2], 1.0, 1e-12);
  EXPECT_NEAR(model.focal_px(), f, 1e-9);
}

TEST(ThesisModel, IsBiasedOnADistortedLens) {
  const camera::CameraModel cam = distorted_camera();
  const ThesisModel model(640, 480, 37 * kDeg, kB);
  const auto [a, b] = project_device(cam, kB, {0.25, 0.15, 1.0}, 0.0, 0.0);
  const auto p = model.solve(a, b);
  ASSERT_TRUE(p);
  EXPECT_GT(std::abs(p->position_m[0] - 0.25), 0.005);  // barrel distortion pulls inwards
}

TEST(PinholeModel, UndistortsAndRecoversThePoseOnADistortedLens) {
  const camera::CameraModel cam = distorted_camera();
  const PinholeModel model(cam, kB);
  for (double x : {-0.3, 0.0, 0.3})
    for (double y : {-0.22, 0.0, 0.2})
      for (double roll : {0.0, 45 * kDeg, 170 * kDeg}) {
        const auto [a, b] = project_device(cam, kB, {x, y, 1.0}, roll, 0.0);
        const auto p = model.solve(a, b);
        ASSERT_TRUE(p);
        EXPECT_NEAR(p->position_m[0], x, 1e-7);
        EXPECT_NEAR(p->position_m[1], y, 1e-7);
        EXPECT_NEAR(p->position_m[2], 1.0, 1e-6);
        EXPECT_NEAR(p->roll_rad, roll, 1e-7);
      }
}

TEST(PinholeModel, CoincidentPointsAreDegenerateNotAPose) {
  const PinholeModel model(distorted_camera(), kB);
  EXPECT_FALSE(model.solve({100, 100}, {100, 100}));
  const ThesisModel thesis(640, 480, 37 * kDeg, kB);
  EXPECT_FALSE(thesis.solve({100, 100}, {100, 100}));
}

TEST(Models, RejectBadParameters) {
  EXPECT_THROW(ThesisModel(0, 480, 37 * kDeg, kB), std::invalid_argument);
  EXPECT_THROW(ThesisModel(640, 480, 0.0, kB), std::invalid_argument);
  EXPECT_THROW(ThesisModel(640, 480, 37 * kDeg, -1), std::invalid_argument);
  // The camera itself refuses a zero focal length or a distortion vector of odd length.
  const camera::Intrinsics k = distorted_camera().intrinsics();
  EXPECT_THROW(
      PinholeModel(camera::CameraModel({0, k.fy, k.cx, k.cy}, {640, 480}, {-0.2, 0, 0, 0, 0}), kB),
      std::invalid_argument);
  EXPECT_THROW(PinholeModel(camera::CameraModel(k, {640, 480}, {0.1, 0.2, 0.3}), kB),
               std::invalid_argument);
  EXPECT_THROW(PinholeModel(distorted_camera(), 0.0), std::invalid_argument);
  EXPECT_THROW(camera::from_fov(640, 480, 4.0), std::invalid_argument);
}

}  // namespace
}  // namespace vg::pose4
