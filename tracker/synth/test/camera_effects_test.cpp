// The camera effects of docs/synth.md "Camera effects": the halo's grain, hot pixels, the desk
// reflection and lights fixed to the device, and the scene's refusal of out-of-range values.
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "vg/synth/synthetic_camera.hpp"

namespace vg::synth {
namespace {

// The 6-DOF pattern at 35 cm, tilted, noise-free, on a black background.
Scene pattern_scene() {
  Scene s = make_scene("mouse6d-static");
  s.sensor = SensorModel::noise_free();
  s.motion = static_motion(Pose::from_euler_deg(10, -15, 5, {0.0, 0.0, 0.35}), 3);
  return s;
}

// Connected components (8-connected) of the pixels at or above the threshold, with their areas.
std::vector<int> component_areas(const cv::Mat& image, int threshold) {
  cv::Mat bright = image >= threshold, labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(bright, labels, stats, centroids, 8);
  std::vector<int> areas;
  for (int i = 1; i < n; ++i) areas.push_back(stats.at<int>(i, cv::CC_STAT_AREA));
  return areas;
}

TEST(CameraEffects, HaloGrainBreaksTheHaloIntoFragmentsAtTheThreshold) {
  Scene s = pattern_scene();
  s.led_halo_fraction = 0.5;
  const auto smooth = component_areas(SyntheticCamera(s).render(0).image, 25);
  EXPECT_EQ(smooth.size(), 5u);  // L1..L5 (Lt is off): a smooth halo only widens each spot
  s.led_halo_grain = 1.0;
  const auto grainy = component_areas(SyntheticCamera(s).render(0).image, 25);
  int fragments = 0;
  std::string areas;
  for (int a : grainy) fragments += a <= 4, areas += std::to_string(a) + " ";
  EXPECT_GE(fragments, 3) << areas;
  // The grain is a texture of the LED: the same in every frame of a static device.
  const SyntheticCamera cam(s);
  EXPECT_EQ(cv::norm(cam.render(0).image, cam.render(1).image, cv::NORM_INF), 0.0);
}

TEST(CameraEffects, HotPixelsAreFixedBySeedAndShowInEveryFrame) {
  Scene s = pattern_scene();
  s.hot_pixels = {50, 200.0, 0.5};
  const SyntheticCamera cam(s);
  const auto& hot = cam.hot_pixels();
  EXPECT_GT(hot.size(), 60u);  // 50, half of them with a neighbour
  EXPECT_LT(hot.size(), 90u);
  const cv::Mat f0 = cam.render(0).image, f2 = cam.render(2).image;
  for (const auto& h : hot) {
    EXPECT_GE(h.excess_dn, 50.0f);  // the pair's second pixel: in [level/4, level]
    EXPECT_LE(h.excess_dn, 200.0f);
    EXPECT_GE(f0.at<std::uint8_t>(h.y, h.x), 50) << h.x << "," << h.y;
    EXPECT_EQ(f0.at<std::uint8_t>(h.y, h.x), f2.at<std::uint8_t>(h.y, h.x));
  }
  Scene other = s;
  other.seed = s.seed + 1;
  const SyntheticCamera cam2(other);
  ASSERT_FALSE(cam2.hot_pixels().empty());
  EXPECT_FALSE(cam2.hot_pixels().front().x == hot.front().x &&
               cam2.hot_pixels().front().y == hot.front().y);
}

TEST(CameraEffects, DeskReflectionIsADimmerBlurredMirrorImageBelowEachLed) {
  Scene s = pattern_scene();
  s.motion = static_motion(Pose::from_euler_deg(0, 0, 0, {0.0, -0.02, 0.35}), 1);
  s.desk = DeskReflection{0.015, 0.3, 1.5};  // 5 mm below the pattern's lower edge
  const SyntheticCamera cam(s);
  const SyntheticFrame f = cam.render(0);
  ASSERT_EQ(f.truth.distractors.size(), 5u);  // one per lit LED
  const double fy = s.camera.fy();
  for (std::size_t i = 0; i < 5; ++i) {
    // Mirrored through y = 0.015 m: y' = 0.03 - y, so v' - v = fy (0.03 - 2 y) / z.
    const LedTruth* led = nullptr;
    for (const auto& l : f.truth.leds) {
      const double y = (l.uv.y - s.camera.cy()) * 0.35 / fy;
      if (l.on && std::abs(l.uv.x - f.truth.distractors[i].uv.x) < 1e-6 &&
          std::abs(f.truth.distractors[i].uv.y - l.uv.y - fy * (0.03 - 2 * y) / 0.35) < 0.05)
        led = &l;
    }
    ASSERT_NE(led, nullptr) << "reflection " << i << " is no LED's mirror image";
    const cv::Point p(static_cast<int>(std::lround(f.truth.distractors[i].uv.x)),
                      static_cast<int>(std::lround(f.truth.distractors[i].uv.y)));
    const int led_level = f.image.at<std::uint8_t>(static_cast<int>(std::lround(led->uv.y)),
                                                   static_cast<int>(std::lround(led->uv.x)));
    const int level = f.image.at<std::uint8_t>(p);
    EXPECT_GT(level, 20);
    EXPECT_LT(level, 0.5 * led_level);  // dimmer
  }
}

TEST(CameraEffects, DeviceLightsMoveWithTheDeviceAndAreTheTruthsDistractors) {
  Scene s = pattern_scene();
  Led light = s.device->leds.front();
  light.name = "watch";
  light.position_m = {0.08, 0.0, 0.0};
  s.device_lights = {light};
  const SyntheticFrame f = SyntheticCamera(s).render(0);
  ASSERT_EQ(f.truth.distractors.size(), 1u);
  const auto uv = s.camera.project_in_front(f.truth.pose->apply(light.position_m));
  ASSERT_TRUE(uv);
  EXPECT_NEAR(f.truth.distractors[0].uv.x, uv->x, 1e-9);
  EXPECT_NEAR(f.truth.distractors[0].uv.y, uv->y, 1e-9);
  EXPECT_GT(f.image.at<std::uint8_t>(static_cast<int>(std::lround(uv->y)),
                                     static_cast<int>(std::lround(uv->x))),
            100);
  EXPECT_EQ(f.truth.leds.size(), 6u);  // not one of the device's LEDs
}

void expect_refused(const Scene& s, const std::string& words) {
  try {
    SyntheticCamera cam(s);
    ADD_FAILURE() << "accepted; expected: " << words;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(CameraEffects, OutOfRangeValuesAreRefusedWithTheirName) {
  const Scene base = pattern_scene();
  Scene s = base;
  s.hot_pixels.count = -1;
  expect_refused(s, "hot pixel count");
  s = base, s.hot_pixels.level_dn = 2000;
  expect_refused(s, "hot pixel level");
  s = base, s.hot_pixels.pair_fraction = 1.5;
  expect_refused(s, "pair fraction");
  s = base, s.led_halo_fraction = 2;
  expect_refused(s, "halo fraction");
  s = base, s.led_halo_grain = std::nan("");
  expect_refused(s, "halo grain");
  s = base, s.led_halo_sigma_px = -1;
  expect_refused(s, "halo sigma");
  s = base, s.desk = DeskReflection{-0.1, 0.1, 1.5};
  expect_refused(s, "desk plane");
  s = base, s.desk = DeskReflection{0.1, 1.2, 1.5};
  expect_refused(s, "desk reflectance");
  s = base, s.desk = DeskReflection{0.1, 0.1, 80};
  expect_refused(s, "desk reflection blur");
  s = base, s.device_lights = {s.device->leds.front()};
  s.device_lights[0].radius_m = 0;
  expect_refused(s, "device light");
}

}  // namespace
}  // namespace vg::synth
