// The camera effects of the lens and the sensor's timing (docs/synth.md "Camera effects"):
// analog gain, rolling shutter, defocus, vignetting, mains flicker, blooming.
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "../src/image_effects.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::synth {
namespace {

Scene pattern_scene() {
  Scene s = make_scene("mouse6d-static");
  s.sensor = SensorModel::noise_free();
  s.motion = static_motion(Pose::from_euler_deg(0, 0, 0, {0.0, 0.0, 0.35}), 3);
  return s;
}

Scene ambient_scene(double ambient_dn) {
  Scene s = make_scene("mouse6d-static");
  s.device.reset();
  s.sensor.ambient_dn = ambient_dn;
  return s;
}

struct Blob {
  cv::Point2d centre;
  double var_u{0}, var_v{0};  // intensity-weighted second moments (px^2)
  cv::Rect box;
};

// The intensity-weighted centres and spreads of the 8-connected blobs at or above threshold.
std::vector<Blob> blobs(const cv::Mat& image, int threshold) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(image >= threshold, labels, stats, centroids, 8);
  std::vector<Blob> out(static_cast<std::size_t>(std::max(0, n - 1)));
  std::vector<double> w(out.size()), su(out.size()), sv(out.size()), suu(out.size()),
      svv(out.size());
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const int l = labels.at<int>(y, x);
      if (l == 0) continue;
      const auto k = static_cast<std::size_t>(l - 1);
      const double v = image.at<std::uint8_t>(y, x);
      w[k] += v, su[k] += v * x, sv[k] += v * y, suu[k] += v * x * x, svv[k] += v * y * y;
    }
  for (std::size_t k = 0; k < out.size(); ++k) {
    const double u = su[k] / w[k], v = sv[k] / w[k];
    out[k] = {{u, v},
              suu[k] / w[k] - u * u,
              svv[k] / w[k] - v * v,
              {stats.at<int>(static_cast<int>(k) + 1, cv::CC_STAT_LEFT),
               stats.at<int>(static_cast<int>(k) + 1, cv::CC_STAT_TOP),
               stats.at<int>(static_cast<int>(k) + 1, cv::CC_STAT_WIDTH),
               stats.at<int>(static_cast<int>(k) + 1, cv::CC_STAT_HEIGHT)}};
  }
  return out;
}

TEST(CameraOptics, AnalogGainScalesSignalAndNoiseAndSaturatesSooner) {
  Scene s = ambient_scene(20.0);
  cv::Scalar mean1, sd1, mean4, sd4;
  cv::meanStdDev(SyntheticCamera(s).render(0).image, mean1, sd1);
  s.sensor.analog_gain = 4.0;
  cv::meanStdDev(SyntheticCamera(s).render(0).image, mean4, sd4);
  // Shot and read noise are both in the amplified signal: mean and sigma both x 4.
  EXPECT_NEAR(mean4[0] / mean1[0], 4.0, 0.05);
  EXPECT_NEAR(sd4[0] / sd1[0], 4.0, 0.15);
  EXPECT_NEAR(sd1[0], std::sqrt(20.0 / 4.0 + 1.0), 0.1);  // 4 e-/DN, read noise 1 DN

  Scene p = pattern_scene();
  const auto saturated = [](const cv::Mat& m) { return cv::countNonZero(m == 255); };
  const int at1 = saturated(SyntheticCamera(p).render(0).image);
  p.sensor.analog_gain = 2.0;  // the 230 DN faces become 460: white
  const int at2 = saturated(SyntheticCamera(p).render(0).image);
  EXPECT_GT(at2, 5 * std::max(at1, 1));
}

// The pattern at 35 cm sliding right at 0.65 m/s (60 fps): about 30 px per frame.
Scene sliding_scene(double readout) {
  Scene s = pattern_scene();
  const double speed = 0.0109;  // m per frame: about 30 px per frame at 35 cm
  s.motion = Motion("slide", 3, [speed](double t) {
    return MotionSample{Pose::from_euler_deg(0, 0, 0, {speed * (t - 1.0), 0.0, 0.35}), false};
  });
  s.rolling_shutter_readout = readout;
  return s;
}

TEST(CameraOptics, RollingShutterDrawsEachRowAtItsTimeSoAMovingPatternSkews) {
  const SyntheticCamera global(sliding_scene(0.0)), rolling(sliding_scene(0.8));
  const SyntheticFrame g = global.render(1), r = rolling.render(1);
  const auto bg = blobs(g.image, 25), br = blobs(r.image, 25);
  ASSERT_EQ(bg.size(), 5u);
  ASSERT_EQ(br.size(), 5u);
  const double du_per_frame = global.scene().camera.fx() * 0.0109 / 0.35;
  for (const Blob& b : br) {
    const Blob* same = nullptr;
    for (const Blob& o : bg)
      if (same == nullptr || cv::norm(o.centre - b.centre) < cv::norm(same->centre - b.centre))
        same = &o;
    ASSERT_NE(same, nullptr);
    // Row v is exposed readout (v / (H - 1) - 1/2) frames after the middle row.
    const double expected = du_per_frame * 0.8 * (b.centre.y / 479.0 - 0.5);
    EXPECT_NEAR(b.centre.x - same->centre.x, expected, 0.15) << b.centre;
  }
  // A still device: the same bytes as a global shutter.
  Scene still = pattern_scene();
  const cv::Mat a = SyntheticCamera(still).render(0).image;
  still.rolling_shutter_readout = 1.0;
  EXPECT_EQ(cv::norm(a, SyntheticCamera(still).render(0).image, cv::NORM_INF), 0.0);
}

TEST(CameraOptics, DefocusWidensEachSpotByItsBlurCircleWithoutMovingIt) {
  Scene s = pattern_scene();
  const auto sharp = blobs(SyntheticCamera(s).render(0).image, 3);
  s.defocus_radius_px = 4.0;
  const auto soft = blobs(SyntheticCamera(s).render(0).image, 3);
  ASSERT_EQ(sharp.size(), 5u);
  ASSERT_EQ(soft.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR(soft[i].centre.x, sharp[i].centre.x, 0.02);
    EXPECT_NEAR(soft[i].centre.y, sharp[i].centre.y, 0.02);
    // A blur circle of radius 4 px adds its variance, 4 px^2 per axis (the 3 DN cut and the
    // halo's wider tail leave a little less).
    EXPECT_NEAR(soft[i].var_u - sharp[i].var_u, 4.0, 1.0);
    EXPECT_NEAR(soft[i].var_v - sharp[i].var_v, 4.0, 1.0);
  }
}

TEST(CameraOptics, VignettingDimsTheCornersToTheGivenShare) {
  Scene s = ambient_scene(200.0);
  s.sensor.noise = false;
  s.vignetting_corner = 0.5;
  const cv::Mat f = SyntheticCamera(s).render(0).image;
  EXPECT_NEAR(f.at<std::uint8_t>(240, 320), 200, 1);
  EXPECT_NEAR(f.at<std::uint8_t>(0, 0), 100, 2);      // the corner pixel's centre is nearly
  EXPECT_NEAR(f.at<std::uint8_t>(479, 639), 100, 2);  // the corner
  EXPECT_LT(f.at<std::uint8_t>(240, 0), f.at<std::uint8_t>(240, 160));  // falls off radially
  EXPECT_GT(f.at<std::uint8_t>(240, 0), f.at<std::uint8_t>(0, 0));
}

double mean_level(const SyntheticCamera& cam, std::int64_t frame) {
  return cv::mean(cam.render(frame).image)[0];
}

TEST(CameraOptics, MainsFlickerBeatsAgainstTheFrameRateAndWholePeriodsCancelIt) {
  Scene s = ambient_scene(100.0);
  s.sensor.noise = false;
  s.flicker = {50.0, 0.3, 0.0};
  s.exposure_fraction = 0.25;  // 60 fps: 4.2 ms, 100 Hz: sinc(pi 0.417) = 0.74
  const SyntheticCamera cam(s);
  // 100 Hz against 60 fps: 5/3 flicker periods per frame, so frames repeat the phases 0, 2/3
  // and 1/3 of a period: levels 1 + m, 1 - m / 2, 1 - m / 2 (m: the exposure-averaged depth).
  const double x = 3.14159265358979 * 100.0 * 0.25 / 60.0;
  const double m = 100.0 * 0.3 * std::sin(x) / x;
  for (int k = 0; k < 6; ++k)
    EXPECT_NEAR(mean_level(cam, k), k % 3 == 0 ? 100.0 + m : 100.0 - 0.5 * m, 0.6) << k;
  // 50 fps, exposure 10 ms: one whole flicker period per exposure, no flicker at all.
  s.fps = 50.0, s.exposure_fraction = 0.5;
  const SyntheticCamera whole(s);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(mean_level(whole, k), 100.0, 0.6);
  // A rolling shutter turns the flicker into bands down the image.
  s.fps = 60.0, s.exposure_fraction = 0.1, s.rolling_shutter_readout = 1.0;
  const cv::Mat f = SyntheticCamera(s).render(0).image;
  cv::Mat rows;
  cv::reduce(f, rows, 1, cv::REDUCE_AVG, CV_64F);
  double rmin = 0, rmax = 0;
  cv::minMaxLoc(rows, &rmin, &rmax);
  EXPECT_GT(rmax - rmin, 40.0);  // 100 Hz over a 16.7 ms readout: 1.7 bands, depth +-29 DN
}

TEST(CameraOptics, BloomingSpillsTheExcessAlongTheColumnAndKeepsTheCharge) {
  cv::Mat signal(40, 30, CV_32FC1, cv::Scalar(10.0f));
  signal.at<float>(20, 15) = 1000.0f;
  const double before = cv::sum(signal)[0];
  cv::Mat columns = signal.clone(), mixed = signal.clone();
  detail::apply_blooming(columns, {200.0, 0.0});
  EXPECT_NEAR(cv::sum(columns)[0], before, 1e-2);
  double top = 0;
  cv::minMaxLoc(columns, nullptr, &top);
  EXPECT_LE(top, 200.0);
  // 800 DN of excess, 190 DN of room per pixel: two pixels up and two down filled, some left.
  for (int dy : {-2, -1, 0, 1, 2}) EXPECT_FLOAT_EQ(columns.at<float>(20 + dy, 15), 200.0f);
  EXPECT_GT(columns.at<float>(17, 15), 10.0f);
  EXPECT_FLOAT_EQ(columns.at<float>(20, 14), 10.0f);  // nothing sideways
  detail::apply_blooming(mixed, {200.0, 0.5});
  EXPECT_NEAR(cv::sum(mixed)[0], before, 1e-2);
  EXPECT_FLOAT_EQ(mixed.at<float>(20, 14), 200.0f);
  // Off: untouched.
  cv::Mat off = signal.clone();
  detail::apply_blooming(off, {});
  EXPECT_EQ(cv::norm(off, signal, cv::NORM_INF), 0.0);
}

TEST(CameraOptics, BloomingInASceneStreaksASaturatedLightDownItsColumn) {
  Scene s = pattern_scene();
  s.device.reset();
  s.distractors = {Spot{320.0, 240.0, 6.0, 3000.0, 0.0, 0.0}};
  const auto plain = blobs(SyntheticCamera(s).render(0).image, 128);
  s.blooming = {400.0, 0.0};
  const auto bloomed = blobs(SyntheticCamera(s).render(0).image, 128);
  ASSERT_EQ(plain.size(), 1u);
  ASSERT_EQ(bloomed.size(), 1u);
  EXPECT_EQ(bloomed[0].box.width, plain[0].box.width);
  EXPECT_GT(bloomed[0].box.height, 3 * plain[0].box.height);
}

void expect_refused(const Scene& s, const std::string& words) {
  try {
    SyntheticCamera cam(s);
    ADD_FAILURE() << "accepted; expected: " << words;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(CameraOptics, OutOfRangeValuesAreRefusedWithTheirName) {
  const Scene base = pattern_scene();
  Scene s = base;
  s.sensor.analog_gain = 0;
  expect_refused(s, "analog_gain");
  s = base, s.rolling_shutter_readout = 1.5;
  expect_refused(s, "rolling shutter");
  s = base, s.defocus_radius_px = -1;
  expect_refused(s, "defocus");
  s = base, s.vignetting_corner = 0.0;
  expect_refused(s, "vignetting");
  s = base, s.flicker.depth = 2;
  expect_refused(s, "flicker depth");
  s = base, s.flicker.mains_hz = 0;
  expect_refused(s, "mains frequency");
  s = base, s.blooming.full_well_dn = 10;
  expect_refused(s, "full well");
  s = base, s.blooming.along_rows = -0.1;
  expect_refused(s, "along rows");
}

}  // namespace
}  // namespace vg::synth
