#include <cmath>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "vg/synth/synthetic_camera.hpp"

namespace vg::synth {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Moments {
  double sum{0}, u{0}, v{0}, uu{0}, vv{0};
};

Moments moments(const cv::Mat& img, cv::Point2d c, int half) {
  Moments m;
  for (int j = std::max(0, static_cast<int>(c.y) - half);
       j <= std::min(img.rows - 1, static_cast<int>(c.y) + half); ++j)
    for (int i = std::max(0, static_cast<int>(c.x) - half);
         i <= std::min(img.cols - 1, static_cast<int>(c.x) + half); ++i) {
      const double w = img.at<std::uint8_t>(j, i);
      m.sum += w;
      m.u += w * i;
      m.v += w * j;
      m.uu += w * i * i;
      m.vv += w * j * j;
    }
  m.u /= m.sum;
  m.v /= m.sum;
  m.uu = m.uu / m.sum - m.u * m.u;
  m.vv = m.vv / m.sum - m.v * m.v;
  return m;
}

Scene single_led_scene(const Pose& pose, double radiance = 100.0) {
  Scene s;
  s.sensor = SensorModel::noise_free();
  s.led_halo_fraction = 0.0;
  LedDevice d;
  d.name = "probe";
  Led led;
  led.name = "P";
  led.radiance_dn = radiance;
  d.leds = {led};
  s.device = d;
  s.motion = static_motion(pose, 1);
  return s;
}

TEST(SyntheticCamera, SameSeedSameBytesInAnyOrder) {
  Scene scene = make_scene("mouse6d-lissajous");
  scene.seed = 42;
  const SyntheticCamera cam(scene);
  const cv::Mat f5 = cam.render(5).image;
  const cv::Mat f2 = cam.render(2).image;
  EXPECT_EQ(cv::norm(cam.render(5).image, f5, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(cam.render(2).image, f2, cv::NORM_INF), 0.0);
  scene.seed = 43;
  EXPECT_GT(cv::norm(SyntheticCamera(scene).render(5).image, f5, cv::NORM_L1), 0.0);
  // Noise is independent from frame to frame, even for a static device.
  const SyntheticCamera still(make_scene("mouse6d-static"));
  EXPECT_GT(cv::norm(still.render(0).image, still.render(1).image, cv::NORM_L1), 0.0);
}

TEST(SyntheticCamera, LedCentroidsMatchTheirTrueImagePositions) {
  Scene scene = make_scene("mouse6d-static");
  scene.sensor = SensorModel::noise_free();
  const SyntheticFrame f = SyntheticCamera(scene).render(0);
  ASSERT_EQ(f.truth.leds.size(), 6u);
  int seen = 0;
  for (const LedTruth& led : f.truth.leds) {
    if (!led.visible) continue;
    ++seen;
    const Moments m = moments(f.image, led.uv, 6);
    EXPECT_NEAR(m.u, led.uv.x, 0.02) << led.name;
    EXPECT_NEAR(m.v, led.uv.y, 0.02) << led.name;
    EXPECT_GT(led.diameter_px, 3.0);
  }
  EXPECT_EQ(seen, 5);  // Lt is off: the trigger is up
  EXPECT_FALSE(f.truth.led("Lt")->on);
  // The truth positions are the projections of the pattern through the pose.
  const LedTruth* l2 = f.truth.led("L2");
  const auto uv = scene.camera.project_in_front(f.truth.pose->apply({-0.04, -0.03, 0.0}));
  EXPECT_NEAR(l2->uv.x, uv->x, 1e-9);
  EXPECT_NEAR(l2->uv.y, uv->y, 1e-9);
}

TEST(SyntheticCamera, FluxFallsWithTheInverseSquareOfDistance) {
  const auto near =
      SyntheticCamera(single_led_scene(Pose::from_euler(0, 0, 0, {0, 0, 0.5}))).render(0);
  const auto far =
      SyntheticCamera(single_led_scene(Pose::from_euler(0, 0, 0, {0, 0, 1.0}))).render(0);
  EXPECT_NEAR(near.truth.leds[0].flux_dn / far.truth.leds[0].flux_dn, 4.0, 1e-9);
  EXPECT_NEAR(near.truth.leds[0].diameter_px / far.truth.leds[0].diameter_px, 2.0, 1e-9);
  const double ratio = cv::sum(near.image)[0] / cv::sum(far.image)[0];
  EXPECT_NEAR(ratio, 4.0, 0.1);
  // Off axis at the same depth: further away, so dimmer by (z/d)^2 in flux.
  const auto side =
      SyntheticCamera(single_led_scene(Pose::from_euler(0, 0, 0, {0.2, 0, 0.5}))).render(0);
  // The LED axis is -z, so off-axis the emission angle is the ray angle too.
  const double cos_a = 0.5 / std::hypot(0.2, 0.5);
  EXPECT_NEAR(side.truth.leds[0].flux_dn / near.truth.leds[0].flux_dn,
              std::pow(cos_a, 4.0) * cos_a * cos_a, 1e-9);
}

TEST(SyntheticCamera, BrightnessFollowsTheEmissionCone) {
  const auto frontal =
      SyntheticCamera(single_led_scene(Pose::from_euler(0, 0, 0, {0, 0, 0.5}))).render(0);
  for (double deg : {30.0, 60.0}) {
    const auto tilted =
        SyntheticCamera(single_led_scene(Pose::from_euler(0, deg * kDeg, 0, {0, 0, 0.5})))
            .render(0);
    const double expected = std::pow(std::cos(deg * kDeg), 4.0);
    EXPECT_NEAR(tilted.truth.leds[0].flux_dn / frontal.truth.leds[0].flux_dn, expected, 1e-9);
    EXPECT_NEAR(cv::sum(tilted.image)[0] / cv::sum(frontal.image)[0], expected,
                0.03 + 0.02 * expected);
  }
  // Facing away: not lit in the image, reported not visible.
  const auto away =
      SyntheticCamera(single_led_scene(Pose::from_euler(0, 120 * kDeg, 0, {0, 0, 0.5}))).render(0);
  EXPECT_FALSE(away.truth.leds[0].facing);
  EXPECT_FALSE(away.truth.leds[0].visible);
  EXPECT_EQ(cv::countNonZero(away.image), 0);
}

TEST(SyntheticCamera, BrightLedsSaturate) {
  const auto f =
      SyntheticCamera(single_led_scene(Pose::from_euler(0, 0, 0, {0, 0, 0.3}), 800.0)).render(0);
  double peak = 0;
  cv::minMaxLoc(f.image, nullptr, &peak);
  EXPECT_EQ(peak, 255.0);
  // The clipped spot stays centred.
  const Moments m = moments(f.image, f.truth.leds[0].uv, 10);
  EXPECT_NEAR(m.u, f.truth.leds[0].uv.x, 0.02);
  EXPECT_NEAR(m.v, f.truth.leds[0].uv.y, 0.02);
}

TEST(SyntheticCamera, TriggerLedLightsOnlyWhilePressed) {
  Scene scene = make_scene("mouse6d-lissajous");  // pressed for frames 0-29 of every 120
  scene.sensor = SensorModel::noise_free();
  const SyntheticCamera cam(scene);
  const SyntheticFrame pressed = cam.render(10);
  const SyntheticFrame released = cam.render(60);
  EXPECT_TRUE(pressed.truth.trigger);
  EXPECT_FALSE(released.truth.trigger);
  const LedTruth* on = pressed.truth.led("Lt");
  const LedTruth* off = released.truth.led("Lt");
  EXPECT_TRUE(on->visible);
  EXPECT_FALSE(off->on);
  EXPECT_FALSE(off->visible);
  EXPECT_GT(pressed.image.at<std::uint8_t>(cv::Point(cvRound(on->uv.x), cvRound(on->uv.y))), 100);
  EXPECT_EQ(released.image.at<std::uint8_t>(cv::Point(cvRound(off->uv.x), cvRound(off->uv.y))), 0);
}

TEST(SyntheticCamera, MarkedLedIsBrighterAndLarger) {
  Scene scene = make_scene("mouse4d-static");
  scene.device = mouse4d_device(/*mark_b=*/true);
  scene.sensor = SensorModel::noise_free();
  const SyntheticFrame f = SyntheticCamera(scene).render(0);
  const LedTruth* a = f.truth.led("A");
  const LedTruth* b = f.truth.led("B");
  EXPECT_NEAR(b->diameter_px / a->diameter_px, 1.4, 0.01);
  EXPECT_GT(b->flux_dn, 2.5 * a->flux_dn);
  EXPECT_GT(moments(f.image, b->uv, 6).sum, 2.5 * moments(f.image, a->uv, 6).sum);
  // Roll: 10 degrees in the static scene, A -> B direction from +u.
  EXPECT_NEAR(std::atan2(b->uv.y - a->uv.y, b->uv.x - a->uv.x) / kDeg, 10.0, 0.2);
}

TEST(SyntheticCamera, MotionBlurSmearsAlongTheMotionAroundTheMidExposurePose) {
  Scene scene = single_led_scene(Pose{}, 150.0);
  // Moving right at 0.3 m per frame period at 0.5 m: long streaks.
  scene.motion = Motion("slide", 10, [](double t) {
    return MotionSample{Pose::from_euler(0, 0, 0, {-0.05 + 0.01 * t, 0.0, 0.5}), false};
  });
  scene.exposure_fraction = 1.0;
  const SyntheticFrame sharp = SyntheticCamera(scene).render(5);
  scene.motion_blur_samples = 16;
  const SyntheticFrame blurred = SyntheticCamera(scene).render(5);
  const Moments ms = moments(sharp.image, sharp.truth.leds[0].uv, 20);
  const Moments mb = moments(blurred.image, blurred.truth.leds[0].uv, 20);
  EXPECT_NEAR(mb.u, blurred.truth.leds[0].uv.x, 0.05);
  EXPECT_NEAR(mb.v, blurred.truth.leds[0].uv.y, 0.05);
  EXPECT_GT(mb.uu, 4.0 * ms.uu);           // smeared along u ...
  EXPECT_NEAR(mb.vv, ms.vv, 0.2 * ms.vv);  // ... not along v
  EXPECT_NEAR(mb.sum, ms.sum, 0.02 * ms.sum);
}

TEST(SyntheticCamera, ScreenCornersLandWhereProjected) {
  Scene scene = make_scene("laser");
  scene.sensor = SensorModel::noise_free();
  const SyntheticCamera cam(scene);
  const SyntheticFrame white = cam.render(0);  // calibration frames: plain white, no laser
  ASSERT_TRUE(white.truth.screen);
  EXPECT_FALSE(white.truth.cursor->visible);
  const auto& q = white.truth.screen->corners_px;
  cv::Point2d centre(0, 0);
  for (const auto& c : q) centre += c * 0.25;
  const double level = scene.screen->level_dn;
  for (const auto& c : q) {
    const cv::Point2d dir = (centre - c) * (1.0 / cv::norm(centre - c));
    const cv::Point2d in = c + dir * 2.5, out = c - dir * 2.5;
    EXPECT_NEAR(white.image.at<std::uint8_t>(cvRound(in.y), cvRound(in.x)), level, 1.0);
    EXPECT_EQ(white.image.at<std::uint8_t>(cvRound(out.y), cvRound(out.x)), 0);
  }
  // Area-integrated: the total signal is the level times the quadrilateral's area.
  double area2 = 0;
  for (std::size_t i = 0; i < 4; ++i)
    area2 += q[i].x * q[(i + 1) % 4].y - q[(i + 1) % 4].x * q[i].y;
  EXPECT_NEAR(cv::sum(white.image)[0] / (level * std::abs(area2) / 2.0), 1.0, 0.002);
  // The corners are the projections of the physical rectangle.
  const Pose pose = Pose::from_euler_deg(0.0, 15.0, 0.0, {0.0, 0.0, 2.0});
  const auto tl = scene.camera.project_in_front(pose.apply({-0.5, -0.375, 0.0}));
  EXPECT_NEAR(q[0].x, tl->x, 1e-9);
  EXPECT_NEAR(q[0].y, tl->y, 1e-9);
}

// Through a lens with k1 = -0.2 a flat screen's edges curve: every screen point (and the laser
// spot) lies where the lens projects the physical point, and the painted area is the curved
// outline's.
TEST(SyntheticCamera, ScreenSeenThroughADistortedLensIsTheLensImageOfTheRectangle) {
  const camera::CameraModel lens =
      camera::from_fov(640, 480, 37.0 * std::numbers::pi / 180.0, {-0.2, 0.0, 0.0, 0.0});
  Scene scene = make_scene("laser", lens);
  scene.sensor = SensorModel::noise_free();
  ASSERT_TRUE(scene.screen->lens);
  const Pose pose = Pose::from_euler_deg(0.0, 15.0, 0.0, {0.0, 0.0, 2.0});
  const auto physical = [](double x, double y) {
    return Eigen::Vector3d((x / 1024.0 - 0.5) * 1.0, (y / 768.0 - 0.5) * 0.75, 0.0);
  };
  std::vector<cv::Point> outline;
  for (int side = 0; side < 4; ++side)
    for (int i = 0; i < 64; ++i) {
      const double f = i / 64.0;
      const cv::Point2d sp = side == 0   ? cv::Point2d(1024 * f, 0)
                             : side == 1 ? cv::Point2d(1024, 768 * f)
                             : side == 2 ? cv::Point2d(1024 * (1 - f), 768)
                                         : cv::Point2d(0, 768 * (1 - f));
      const cv::Point2d c = scene.screen->to_camera(sp);
      const auto truth = lens.project_in_front(pose.apply(physical(sp.x, sp.y)));
      ASSERT_NEAR(c.x, truth->x, 1e-6);
      ASSERT_NEAR(c.y, truth->y, 1e-6);
      const cv::Point2d back = scene.screen->to_screen(c);
      ASSERT_NEAR(back.x, sp.x, 1e-6);
      ASSERT_NEAR(back.y, sp.y, 1e-6);
      outline.emplace_back(cvRound(c.x * 256), cvRound(c.y * 256));
    }
  const auto& q = scene.screen->corners_px;
  const cv::Point2d mid = scene.screen->to_camera({1024, 384});  // the right side's middle
  EXPECT_GT(cv::norm(mid - (q[1] + q[2]) * 0.5), 1.5);           // curved: 2 px from the chord
  const SyntheticFrame white = SyntheticCamera(scene).render(0);
  const cv::Point2d centre = scene.screen->to_camera({512, 384});
  const cv::Point2d dir = (centre - mid) * (1.0 / cv::norm(centre - mid));
  const cv::Point2d in = mid + dir * 2.5, out = mid - dir * 2.5;
  EXPECT_NEAR(white.image.at<std::uint8_t>(cvRound(in.y), cvRound(in.x)), scene.screen->level_dn,
              1.0);
  EXPECT_EQ(white.image.at<std::uint8_t>(cvRound(out.y), cvRound(out.x)), 0);
  const double area = cv::contourArea(outline) / (256.0 * 256.0);
  EXPECT_NEAR(cv::sum(white.image)[0] / (scene.screen->level_dn * area), 1.0, 0.003);
}

TEST(SyntheticCamera, LaserSpotMarksTheTrueCursor) {
  Scene scene = make_scene("laser");
  scene.sensor = SensorModel::noise_free();
  scene.screen->content_contrast = 0.0;  // plain screen, so the spot stands out alone
  const SyntheticFrame f = SyntheticCamera(scene).render(40);
  ASSERT_TRUE(f.truth.cursor);
  ASSERT_TRUE(f.truth.cursor->visible);
  const cv::Point2d c = f.truth.cursor->camera_px;
  const cv::Point2d back = scene.screen->to_screen(c);
  EXPECT_NEAR(back.x, f.truth.cursor->screen_px.x, 1e-6);
  EXPECT_NEAR(back.y, f.truth.cursor->screen_px.y, 1e-6);
  cv::Mat above;
  cv::threshold(f.image, above, scene.screen->level_dn + 20, 255, cv::THRESH_BINARY);
  cv::Mat bright_pixels;
  cv::findNonZero(above, bright_pixels);
  ASSERT_GT(bright_pixels.total(), 3u);
  const cv::Scalar mean = cv::mean(bright_pixels);
  EXPECT_NEAR(mean[0], c.x, 0.3);
  EXPECT_NEAR(mean[1], c.y, 0.3);
}

TEST(SyntheticCamera, DistractorsAppearInImageAndTruth) {
  Scene scene = make_scene("mouse6d-static");
  scene.sensor = SensorModel::noise_free();
  scene.distractors = {{50.0, 60.0, 12.0, 240.0}};
  const SyntheticFrame f = SyntheticCamera(scene).render(0);
  ASSERT_EQ(f.truth.distractors.size(), 1u);
  EXPECT_EQ(f.image.at<std::uint8_t>(60, 50), 240);
}

TEST(SyntheticCamera, TruthIsWrittenAsOneJsonObject) {
  Scene scene = make_scene("mouse6d-static");
  const FrameTruth t = SyntheticCamera(scene).truth(3);
  const std::string line = to_jsonl(t);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const auto j = nlohmann::json::parse(line);
  EXPECT_EQ(j["frame"], 3);
  EXPECT_EQ(j["device"], "mouse6d");
  EXPECT_EQ(j["stamp_ns"], scene.start_stamp_ns + 50'000'000);  // 3 frames at 60 fps
  EXPECT_NEAR(j["pose"]["position_m"][2].get<double>(), 0.3, 1e-12);
  EXPECT_NEAR(j["pose"]["euler_deg"][1].get<double>(), -15.0, 1e-9);
  EXPECT_EQ(j["pose"]["quaternion_wxyz"].size(), 4u);
  ASSERT_EQ(j["leds"].size(), 6u);
  EXPECT_EQ(j["leds"][1]["name"], "L2");
  EXPECT_EQ(j["leds"][1]["uv"].size(), 2u);
  EXPECT_TRUE(j["leds"][1]["visible"].get<bool>());
  EXPECT_FALSE(j.contains("screen"));
}

TEST(SyntheticCamera, TruthReadsBackFromItsJson) {
  for (const char* name : {"mouse6d-lissajous", "laser"}) {
    Scene scene = make_scene(name);
    scene.distractors = {{50.0, 60.0, 12.0, 240.0}};
    const FrameTruth t = SyntheticCamera(scene).truth(20);
    const FrameTruth back = truth_from_jsonl(to_jsonl(t));
    // Everything but the rotation comes back exactly; the rotation to rounding.
    auto a = nlohmann::json::parse(to_jsonl(back)), b = nlohmann::json::parse(to_jsonl(t));
    a.erase("pose");
    b.erase("pose");
    EXPECT_EQ(a, b) << name;
    ASSERT_EQ(back.pose.has_value(), t.pose.has_value());
    if (t.pose) {
      EXPECT_TRUE(back.pose->R.isApprox(t.pose->R, 1e-12));
      EXPECT_EQ(back.pose->t, t.pose->t);
    }
  }
  EXPECT_THROW(truth_from_jsonl("{\"frame\":1}"), std::invalid_argument);
  EXPECT_THROW(truth_from_jsonl("not json"), std::invalid_argument);
  EXPECT_THROW(truth_from_jsonl(R"({"frame":1,"stamp_ns":2,"device":"x","leds":[{"name":"A"}]})"),
               std::invalid_argument);
}

TEST(SyntheticCamera, NamedScenesRenderAndUnknownNamesAreRefused) {
  for (const auto& name : scene_names()) {
    const SyntheticCamera cam(make_scene(name));
    const SyntheticFrame f = cam.render(0);
    EXPECT_EQ(f.image.cols, 640) << name;
    EXPECT_EQ(f.image.type(), CV_8UC1) << name;
    EXPECT_GT(cam.scene().frame_count(), 0) << name;
    if (cam.scene().device) {
      int visible = 0;
      for (const auto& l : f.truth.leds) visible += l.visible ? 1 : 0;
      EXPECT_GE(visible, 2) << name;
    }
  }
  try {
    make_scene("mouse7d");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mouse6d-grid"), std::string::npos);
  }
}

TEST(SyntheticCamera, GridScenesKeepEveryLedInFrame) {
  for (const char* name : {"mouse6d-grid", "mouse4d-grid"}) {
    const SyntheticCamera cam(make_scene(name));
    ASSERT_EQ(cam.scene().frame_count(), 75) << name;
    for (std::int64_t k = 0; k < cam.scene().frame_count(); ++k) {
      const FrameTruth t = cam.truth(k);
      for (const auto& l : t.leds)
        if (l.on) {
          EXPECT_TRUE(l.visible) << name << " frame " << k << " " << l.name;
        }
    }
  }
}

TEST(SyntheticCamera, BadScenesAreRefused) {
  Scene s = make_scene("mouse6d-static");
  s.device->leds[0].radius_m = -1.0;
  EXPECT_THROW(SyntheticCamera{s}, std::invalid_argument);
  s = make_scene("mouse6d-static");
  s.motion_blur_samples = 0;
  EXPECT_THROW(SyntheticCamera{s}, std::invalid_argument);
  s = make_scene("laser");
  std::swap(s.screen->corners_px[1], s.screen->corners_px[2]);  // self-intersecting
  EXPECT_THROW(SyntheticCamera{s}, std::invalid_argument);
  s = make_scene("mouse6d-static");
  s.device->trigger_led = "nope";
  EXPECT_THROW(SyntheticCamera{s}, std::invalid_argument);
}

}  // namespace
}  // namespace vg::synth
