// ROI tracking of the laser spot against the full search on the same rendered frames: ROI
// never loses a frame that the full search keeps, and gives the same cursor; a second spot
// elsewhere on the screen is seen in ROI mode too, and handed the cursor only when clearly
// better (hysteresis).
#include <gtest/gtest.h>

#include <functional>
#include <optional>
#include <vector>

#include "vg/device/laser_processor.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::device {
namespace {

// The "laser" scene's sweep, with the laser switched off for a while and jumping across the
// screen (a new slide pointed at): the cases where the window must give way to the full search.
synth::Scene sweep_with_gaps() {
  synth::Scene s = synth::make_scene("laser");
  const auto sweep = s.laser_path;
  s.laser_path = [sweep](std::int64_t k) -> std::optional<cv::Point2d> {
    if (k >= 100 && k < 110) return std::nullopt;               // off
    if (k >= 150 && k < 160) return cv::Point2d(100.0, 650.0);  // jumped
    if (k >= 160 && k < 170) return cv::Point2d(900.0, 100.0);  // and again
    return sweep(k);
  };
  return s;
}

TEST(LaserRoi, NeverLosesAFrameTheFullSearchKeepsAndGivesTheSameCursor) {
  const synth::SyntheticCamera cam(sweep_with_gaps());
  LaserProcessing with_roi;
  with_roi.roi.enabled = true;
  LaserProcessor full, roi(with_roi);
  int from_roi = 0, tracked = 0;
  for (std::int64_t k = 0; k < cam.scene().frame_count(); ++k) {
    const synth::SyntheticFrame f = cam.render(k);
    const Frame frame{f.image, k, f.truth.stamp_ns, {}};
    const LaserResult a = full.process(frame);
    const LaserResult b = roi.process(frame);
    ASSERT_EQ(a.cursor_px.has_value(), b.cursor_px.has_value()) << k;
    EXPECT_EQ(a.state, b.state) << k;
    if (!a.cursor_px) continue;
    ++tracked;
    from_roi += b.from_roi;
    EXPECT_NEAR(a.cursor_px->x, b.cursor_px->x, 1e-6) << k;
    EXPECT_NEAR(a.cursor_px->y, b.cursor_px->y, 1e-6) << k;
  }
  EXPECT_EQ(tracked, 300 - 10);  // every frame with the laser on
  // The window serves every frame but the first after calibration, after the gap and after
  // each of the three jumps (frames 10, 110, 150, 160, 170).
  EXPECT_EQ(from_roi, tracked - 5);
}

// The laser at `laser(k)` (screen px, nullopt: off); from frame `second_from` on (until
// `second_until`) a second light at screen point `second` (diameter and peak: a second
// pointer, a glint or a larger spot).
struct TwoSpots {
  std::function<std::optional<cv::Point2d>(std::int64_t)> laser;
  cv::Point2d second;
  double diameter_px{4.0}, peak_dn{600.0};
  std::int64_t second_from{0}, second_until{1 << 30};
};

// Runs the frames 0..frames-1 and returns each frame's cursor (screen px) after calibration.
std::vector<std::optional<cv::Point2d>> run(const TwoSpots& t, std::int64_t frames,
                                            LaserProcessing cfg,
                                            std::vector<bool>* from_roi = nullptr) {
  synth::Scene plain = synth::make_scene("laser");
  plain.laser_path = t.laser;
  synth::Scene with = plain;
  const cv::Point2d c = plain.screen->to_camera(t.second);
  with.distractors.push_back({c.x, c.y, t.diameter_px, t.peak_dn, 0.05, 0.0});
  const synth::SyntheticCamera a(plain), b(with);
  LaserProcessor p(cfg);
  std::vector<std::optional<cv::Point2d>> cursors;
  for (std::int64_t k = 0; k < frames; ++k) {
    const bool second = k >= t.second_from && k < t.second_until && k >= 10;
    const synth::SyntheticFrame f = (second ? b : a).render(k);
    const LaserResult r = p.process(Frame{f.image, k, f.truth.stamp_ns, {}});
    if (k < 10) continue;
    cursors.push_back(r.cursor_px);
    if (from_roi) from_roi->push_back(r.from_roi);
  }
  return cursors;
}

bool near(const std::optional<cv::Point2d>& c, cv::Point2d at) {
  return c && cv::norm(*c - at) < 15.0;  // which spot holds the cursor (they are ~500 px apart)
}

LaserProcessing roi_on(bool on = true) {
  LaserProcessing cfg;
  cfg.roi.enabled = on;
  return cfg;
}

const cv::Point2d kA(300.0, 250.0), kB(750.0, 520.0);

// Two equal pointers: the one tracked first keeps the cursor while both are seen (no swap
// frame to frame), the other takes it when the first goes off and keeps it when it returns.
TEST(LaserRoi, TwoEqualPointersNeverSwapTheCursor) {
  TwoSpots t;
  t.laser = [](std::int64_t k) -> std::optional<cv::Point2d> {
    if (k >= 60 && k < 70) return std::nullopt;
    return kA;
  };
  t.second = kB;
  t.second_from = 20;
  for (const bool roi : {false, true}) {
    const auto cursors = run(t, 90, roi_on(roi));
    for (std::size_t i = 0; i < cursors.size(); ++i) {
      const auto k = static_cast<std::int64_t>(i) + 10;
      EXPECT_TRUE(near(cursors[i], k < 60 ? kA : kB)) << "roi " << roi << " frame " << k;
    }
  }
  // Without the hysteresis (brightest, then largest, every frame) the full search swaps.
  LaserProcessing plain = roi_on(false);
  plain.handover_peak_dn = 0;
  plain.handover_area_ratio = 1.0;
  const auto cursors = run(t, 60, plain);
  int swaps = 0;
  for (std::size_t i = 11; i < cursors.size(); ++i)
    swaps += near(cursors[i], kA) != near(cursors[i - 1], kA);
  EXPECT_GT(swaps, 0);
}

// The frame (counted from 10, the first after calibration) from which every cursor is at `to`,
// when every one from `from_frame` until then is at `from`; -1 when the cursors break that.
std::int64_t handed_over(const std::vector<std::optional<cv::Point2d>>& cursors,
                         std::int64_t from_frame, cv::Point2d from, cv::Point2d to) {
  std::int64_t h = -1;
  for (std::size_t i = static_cast<std::size_t>(from_frame - 10); i < cursors.size(); ++i) {
    const auto k = static_cast<std::int64_t>(i) + 10;
    if (h < 0 && near(cursors[i], to)) h = k;
    if (!near(cursors[i], h < 0 ? from : to)) return -1;
  }
  return h;
}

// The ROI locked onto a glint (a small saturated reflection, 3-5 px above the threshold: the
// only spot while the laser was off); the laser (~20 px) elsewhere on the screen gets the
// cursor within screen_check_frames (8) frames of appearing, and keeps it. Without the screen
// check the window keeps the glint.
TEST(LaserRoi, ALargerSpotElsewhereTakesTheCursorFromAGlint) {
  TwoSpots t;
  t.laser = [](std::int64_t k) -> std::optional<cv::Point2d> {
    if (k < 40) return std::nullopt;
    return kA;
  };
  t.second = kB;
  t.diameter_px = 2.0;
  t.peak_dn = 300.0;
  std::vector<bool> from_roi;
  const auto cursors = run(t, 70, roi_on(), &from_roi);
  const std::int64_t h = handed_over(cursors, 10, kB, kA);
  EXPECT_GE(h, 40);
  EXPECT_LT(h, 48);
  int window_before = 0, full_after = 0;
  for (std::size_t i = 0; i < cursors.size(); ++i) {
    const auto k = static_cast<std::int64_t>(i) + 10;
    if (k < 40) window_before += from_roi[i];
    if (k > h) full_after += !from_roi[i];
  }
  EXPECT_EQ(window_before, 29);  // all but the first frame after calibration
  // After the hand-over the glint is seen when the band checked holds it: ~1 frame in 8.
  EXPECT_GE(full_after, 2);
  EXPECT_LE(full_after, 8);
  LaserProcessing unchecked = roi_on();
  unchecked.roi.screen_check_frames = 0;
  const auto kept = run(t, 70, unchecked);
  EXPECT_EQ(handed_over(kept, 10, kB, kA), -1);
  EXPECT_TRUE(near(kept.back(), kB));  // never handed over: the window stays on the glint
}

// A clearly larger saturating spot (a pointer nearer the screen) takes the cursor: at once in
// the full search, within screen_check_frames (8) frames in ROI mode.
TEST(LaserRoi, AClearlyLargerSpotTakesTheCursor) {
  TwoSpots t;
  t.laser = [](std::int64_t) { return std::optional<cv::Point2d>(kA); };
  t.second = kB;
  t.diameter_px = 9.0;
  t.second_from = 30;
  EXPECT_EQ(handed_over(run(t, 50, roi_on(false)), 10, kA, kB), 30);
  const std::int64_t h = handed_over(run(t, 50, roi_on(true)), 10, kA, kB);
  EXPECT_GE(h, 30);
  EXPECT_LT(h, 38);
}

}  // namespace
}  // namespace vg::device
