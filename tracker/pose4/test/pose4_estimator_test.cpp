#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "vg/camera/camera_model.hpp"
#include "vg/pose4/pinhole_model.hpp"
#include "vg/pose4/pose4_estimator.hpp"
#include "vg/pose4/tilt.hpp"

namespace vg::pose4 {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kB = 0.100;

class EstimatorTest : public ::testing::Test {
 protected:
  camera::CameraModel cam = camera::from_fov(640, 480, 37 * kDeg);
  std::shared_ptr<const Pose4Model> model = std::make_shared<PinholeModel>(cam, kB);

  std::vector<detect::Target> device_spots(cv::Vec3d pos, double roll, int area_a = 20,
                                           std::uint8_t peak_a = 200, int area_b = 20,
                                           std::uint8_t peak_b = 200) {
    const auto [a, b] = project_device(cam, kB, pos, roll, 0.0);
    return {detect::Target{a, area_a, {}, peak_a}, detect::Target{b, area_b, {}, peak_b}};
  }
};

TEST_F(EstimatorTest, IdenticalLedsGiveRollInMinus90To90) {
  const Pose4Estimator est(model, Device4{});
  for (double roll_deg : {0.0, 45.0, 90.0, 135.0, 180.0, -135.0, -90.0, -30.0}) {
    auto spots = device_spots({0.05, -0.02, 1.0}, roll_deg * kDeg);
    const Result r = est.estimate(spots);
    ASSERT_TRUE(r.tracking()) << roll_deg;
    double expect = roll_deg;
    while (expect > 90) expect -= 180;
    while (expect <= -90) expect += 180;
    EXPECT_NEAR(r.pose->roll_rad / kDeg, expect, 1e-6) << roll_deg;
    EXPECT_GT(r.pose->roll_rad, -std::numbers::pi / 2);
    EXPECT_LE(r.pose->roll_rad, std::numbers::pi / 2 + 1e-12);
    EXPECT_FALSE(r.quality.full_roll_range);
    EXPECT_NEAR(r.pose->position_m[0], 0.05, 1e-9);
    // The reported A->B order matches the roll.
    const cv::Point2d d = spots[r.spot_index[1]].centre - spots[r.spot_index[0]].centre;
    EXPECT_NEAR(std::atan2(d.y, d.x), r.pose->roll_rad, 1e-9);
  }
}

TEST_F(EstimatorTest, MarkedLedGivesTheFullRollRange) {
  Device4 dev;
  dev.marked = MarkedLed::B;
  dev.cue = MarkCue::Peak;
  const Pose4Estimator est(model, dev);
  for (double roll_deg : {0.0, 135.0, 180.0, -135.0, -60.0}) {
    auto spots = device_spots({0, 0, 0.8}, roll_deg * kDeg, 20, 120, 20, 240);
    // Present them in the "wrong" order too: the estimator must not depend on input order.
    std::swap(spots[0], spots[1]);
    const Result r = est.estimate(spots);
    ASSERT_TRUE(r.tracking()) << roll_deg;
    const double expect = roll_deg == 180.0 ? 180.0 : roll_deg;
    EXPECT_NEAR(r.pose->roll_rad / kDeg, expect, 1e-6);
    EXPECT_TRUE(r.quality.full_roll_range);
    EXPECT_EQ(r.spot_index[1], 0);  // B is the brighter one, now first in the input
  }
}

TEST_F(EstimatorTest, MarkedByAreaWorksToo) {
  Device4 dev;
  dev.marked = MarkedLed::A;
  dev.cue = MarkCue::Area;
  const Pose4Estimator est(model, dev);
  const auto spots = device_spots({0, 0, 1.0}, 100 * kDeg, 40, 200, 20, 200);
  const Result r = est.estimate(spots);
  ASSERT_TRUE(r.tracking());
  EXPECT_NEAR(r.pose->roll_rad / kDeg, 100, 1e-6);
}

TEST_F(EstimatorTest, MarkedDeviceWithLookAlikeSpotsIsLostNotGuessed) {
  Device4 dev;
  dev.marked = MarkedLed::B;
  const Pose4Estimator est(model, dev);
  const Result r = est.estimate(device_spots({0, 0, 1.0}, 0.3, 20, 200, 21, 205));
  EXPECT_FALSE(r.tracking());
  EXPECT_EQ(r.reason, LostReason::MarkAmbiguous);
}

TEST_F(EstimatorTest, LostWithFewerThanTwoLeds) {
  const Pose4Estimator est(model, Device4{});
  EXPECT_EQ(est.estimate({}).reason, LostReason::TooFewLeds);
  auto spots = device_spots({0, 0, 1}, 0);
  spots.pop_back();
  const Result r = est.estimate(spots);
  EXPECT_FALSE(r.tracking());
  EXPECT_EQ(r.reason, LostReason::TooFewLeds);
}

TEST_F(EstimatorTest, LostWithAThirdLookAlikeLed) {
  const Pose4Estimator est(model, Device4{});
  auto spots = device_spots({0, 0, 1}, 0);
  spots.push_back(detect::Target{spots[1].centre + cv::Point2d(0, 60), 20, {}, 200});
  const Result r = est.estimate(spots);
  EXPECT_FALSE(r.tracking());
  EXPECT_EQ(r.reason, LostReason::TooManyLeds);
  EXPECT_EQ(r.quality.plausible_leds, 3);
}

TEST_F(EstimatorTest, TheExpectedPairIsChosenAmongLookAlikes) {
  const Pose4Estimator est(model, Device4{});
  auto spots = device_spots({0.02, 0, 1}, 0.1);
  spots.push_back(detect::Target{spots[1].centre + cv::Point2d(0, 60), 20, {}, 200});
  // The LEDs where the last frame's pair was: that pair, and its pose.
  const ExpectedPair e{{spots[0].centre + cv::Point2d(1, 0), spots[1].centre}, 8.0};
  const Result r = est.estimate(spots, e);
  ASSERT_TRUE(r.tracking()) << to_string(r.reason);
  EXPECT_NEAR(r.pose->position_m[0], 0.02, 1e-9);
  EXPECT_EQ(r.quality.plausible_leds, 3);
  // Expected somewhere else: no pair near it, still lost.
  const ExpectedPair far{{cv::Point2d(10, 10), cv::Point2d(40, 10)}, 8.0};
  EXPECT_EQ(est.estimate(spots, far).reason, LostReason::TooManyLeds);
  // Two look-alikes equally near the expectation: no choice.
  spots.push_back(detect::Target{spots[1].centre + cv::Point2d(3, 0), 20, {}, 200});
  EXPECT_EQ(
      est.estimate(spots,
                   ExpectedPair{{spots[0].centre, spots[1].centre + cv::Point2d(1.5, 0)}, 8.0})
          .reason,
      LostReason::TooManyLeds);
}

TEST_F(EstimatorTest, TheLedPairIsChosenAmongMuchSmallerSpots) {
  const Pose4Estimator est(model, Device4{});
  auto spots = device_spots({-0.05, 0.03, 1}, -0.3, 12, 200, 12, 200);
  // Hot pixel pairs (area 2, as bright as the LEDs): they pair with each other at a plausible
  // depth, but the LEDs are 6x larger than any of them.
  for (int k = 0; k < 10; ++k)
    spots.push_back(detect::Target{{30.0 + 55 * k, 40.0 + 37 * k}, 2, {}, 200});
  const Result r = est.estimate(spots);
  ASSERT_TRUE(r.tracking()) << to_string(r.reason);
  EXPECT_NEAR(r.pose->position_m[0], -0.05, 1e-9);
  EXPECT_EQ(std::min(r.spot_index[0], r.spot_index[1]), 0);
  EXPECT_EQ(std::max(r.spot_index[0], r.spot_index[1]), 1);
  // Off: lost, never a guess.
  PlausibilityRules off;
  off.dominance_ratio = 0;
  EXPECT_EQ(Pose4Estimator(model, Device4{}, off).estimate(spots).reason, LostReason::TooManyLeds);
}

TEST_F(EstimatorTest, IgnoresADistractorThatCannotBeAnLed) {
  const Pose4Estimator est(model, Device4{});
  auto spots = device_spots({0.1, 0.05, 1}, 0.2);
  spots.push_back(detect::Target{{500, 400}, 900, {}, 255});  // a lamp: 45x the LEDs' area
  spots.push_back(detect::Target{{20, 20}, 20, {}, 40});      // a dim reflection: 5x dimmer
  const Result r = est.estimate(spots);
  ASSERT_TRUE(r.tracking());
  EXPECT_EQ(r.quality.plausible_leds, 2);
  EXPECT_NEAR(r.pose->position_m[0], 0.1, 1e-9);
}

TEST_F(EstimatorTest, PairOutsideTheDepthRangeIsNotTheDevice) {
  PlausibilityRules rules;
  rules.min_depth_m = 0.135;
  rules.max_depth_m = 3.0;
  const Pose4Estimator est(model, Device4{}, rules);
  EXPECT_TRUE(est.estimate(device_spots({0, 0, 2.9}, 0)).tracking());
  EXPECT_EQ(est.estimate(device_spots({0, 0, 3.2}, 0)).reason, LostReason::TooFewLeds);
  // Two spots 600 px apart would put the device at 16 cm; 5 px apart at 19 m.
  const std::vector<detect::Target> far{{{300, 200}, 20, {}, 200}, {{305, 200}, 20, {}, 200}};
  EXPECT_FALSE(est.estimate(far).tracking());
}

TEST_F(EstimatorTest, NonFiniteSpotsAreRejected) {
  const Pose4Estimator est(model, Device4{});
  auto spots = device_spots({0, 0, 1}, 0);
  spots[0].centre.x = std::nan("");
  EXPECT_FALSE(est.estimate(spots).tracking());
}

TEST_F(EstimatorTest, KnownLedSizeRevealsTilt) {
  // Resolved LED discs of 18 pixels (about 5 mm at 1 m): the LED's diameter is the one whose
  // image at 1 m covers that many pixels. Their area follows the depth, not the yaw.
  constexpr int kArea = 18;
  const double f = model->focal_px();
  Device4 dev;
  dev.led_diameter_m = 2 * std::sqrt(kArea / std::numbers::pi) * 1.0 / f;
  const Pose4Estimator est(model, dev);
  for (double yaw_deg : {0.0, 30.0, 50.0}) {
    const auto [a, b] = project_device(cam, kB, {0, 0, 1.0}, 0.0, yaw_deg * kDeg);
    const std::vector<detect::Target> spots{{a, kArea, {}, 200}, {b, kArea, {}, 200}};
    const Result r = est.estimate(spots);
    ASSERT_TRUE(r.tracking());
    ASSERT_TRUE(r.quality.tilt_from_size_rad);
    EXPECT_NEAR(*r.quality.size_depth_m, 1.0, 1e-9);
    EXPECT_NEAR(*r.quality.tilt_from_size_rad / kDeg, yaw_deg, 1.0) << yaw_deg;
  }
}

TEST(Pose4Estimator, RejectsInconsistentConfiguration) {
  const auto model = std::make_shared<PinholeModel>(camera::from_fov(640, 480, 0.6), kB);
  PlausibilityRules rules;
  rules.min_depth_m = 2;
  rules.max_depth_m = 1;
  EXPECT_THROW(Pose4Estimator(model, Device4{}, rules), std::invalid_argument);
  EXPECT_THROW(Pose4Estimator(nullptr, Device4{}), std::invalid_argument);
}

}  // namespace
}  // namespace vg::pose4
