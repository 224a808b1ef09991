// The laser pointer through the measurement protocol (thesis Table 6.1) on the synthetic
// camera: the tracker's device::LaserProcessor against the renderer's ground truth. Margins:
// each bound sits above the figure measured (docs/protocol.md) with room for other seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "vg/protocol/laser_protocol.hpp"
#include "vg/protocol/laser_report.hpp"

namespace vg::protocol {
namespace {

TEST(LaserProtocol, AccuracyOnTheThesisSetupBeatsTheThesis) {
  LaserSetup s;  // 2 m, 15 degrees off-axis, indoor ambient
  LaserRecords records;
  const LaserAccuracy a = measure_laser_accuracy(s, 1, &records);
  ASSERT_TRUE(a.screen.found);
  EXPECT_LT(a.screen.worst_px, 0.5);  // camera px (measured 0.19)
  EXPECT_EQ(a.frames, 25);
  EXPECT_EQ(a.missed, 0);
  // Thesis: +-2 (X) and +-3 (Y) screen px on average; ours worst 1.6, RMS 0.7.
  EXPECT_LT(a.x.worst, 2.5);
  EXPECT_LT(a.y.worst, 2.5);
  EXPECT_LT(a.x.rms, 1.2);
  EXPECT_LT(a.y.rms, 1.2);
  EXPECT_LT(std::abs(a.x.mean), 0.5);
  EXPECT_LT(std::abs(a.y.mean), 0.5);
  ASSERT_EQ(records.size(), 25u);
  EXPECT_TRUE(records.front().laser_on && records.front().cursor);
}

// A k1 = -0.2 lens at 15 degrees off-axis, with the camera file and self-calibrated from the
// screen's sides: average <= 0.3 screen px, worst <= 1 px over the whole 9 x 9 grid (out to
// the screen's sides); the ideal lens no worse; with no lens model at all the bent edges and
// spots cost more than a pixel (the problem the lens model removes, measured so that the test
// shows it).
TEST(LaserProtocol, TheLensIsUndoneBeforeTheHomography) {
  const auto rows = measure_laser_lens(LaserSetup{}, {-0.2, 0.0, 0.0, 0.0});
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& r : rows) {
    SCOPED_TRACE(r.lens);
    ASSERT_TRUE(r.accuracy.screen.found);
    EXPECT_EQ(r.accuracy.frames, 81);
    EXPECT_EQ(r.accuracy.missed, 0);
    if (r.lens.find("no lens model") != std::string::npos) {
      EXPECT_GT(r.accuracy.dist.worst, 1.5);
      continue;
    }
    EXPECT_LE(r.accuracy.dist.mean, 0.3);
    EXPECT_LE(r.accuracy.dist.worst, 1.0);
    EXPECT_LT(r.accuracy.screen.worst_px, 0.5);  // the corners as seen, camera px
  }
}

TEST(LaserProtocol, StaticSpotJittersWellBelowAScreenPixel) {
  const LaserJitter j = measure_laser_jitter(LaserSetup{}, 60);
  EXPECT_EQ(j.missed, 0);
  EXPECT_EQ(j.x.count, 60);
  // Thesis: +-1 screen px; ours std ~0.05, peak-to-peak ~0.25.
  EXPECT_LT(j.x.std, 0.2);
  EXPECT_LT(j.y.std, 0.2);
  EXPECT_LT(j.x.peak_to_peak, 1.0);
  EXPECT_LT(j.y.peak_to_peak, 1.0);
  EXPECT_GT(j.x.std, 0.0);  // the sensor noise reaches the cursor: the figure is measured
}

TEST(LaserProtocol, WorksAtThirtyDegreesOffAxisAndBeyond) {
  const auto rows = measure_off_axis(LaserSetup{}, 50, 10);
  ASSERT_EQ(rows.size(), 6u);
  for (const auto& r : rows) {
    SCOPED_TRACE(r.off_axis_deg);
    ASSERT_TRUE(r.accuracy.screen.found);
    EXPECT_EQ(r.accuracy.missed, 0);
    EXPECT_LT(r.accuracy.dist.worst, 3.5);
  }
}

TEST(LaserProtocol, AmbientLightAndDistractorsNeverGiveAFalseCursor) {
  const auto rows = measure_laser_susceptibility(LaserSetup{});
  ASSERT_EQ(rows.size(), 7u);
  for (const auto& r : rows) {
    SCOPED_TRACE(r.condition);
    EXPECT_TRUE(r.accuracy.screen.found);
    EXPECT_EQ(r.false_cursors, 0);
    EXPECT_EQ(r.laser_off_frames, 30);
  }
  // Dark, indoor and bright rooms, lamps beside the screen, a glint on it: every spot found.
  for (std::size_t i : {0u, 1u, 2u, 5u, 6u}) {
    SCOPED_TRACE(rows[i].condition);
    EXPECT_EQ(rows[i].accuracy.missed, 0);
    EXPECT_LT(rows[i].accuracy.dist.worst, 3.0);
  }
  // A screen so bright that the spot cannot stand out: no cursor at all rather than a guess.
  for (std::size_t i : {3u, 4u}) {
    SCOPED_TRACE(rows[i].condition);
    EXPECT_EQ(rows[i].accuracy.missed, rows[i].accuracy.frames);
  }
}

TEST(LaserProtocol, TheRoomChangingAfterCalibrationNeverGivesAFalseCursor) {
  const auto rows = measure_room_changes(LaserSetup{});
  ASSERT_EQ(rows.size(), 10u);
  for (const auto& r : rows) {
    SCOPED_TRACE(r.change.name);
    ASSERT_TRUE(r.screen_found);
    EXPECT_EQ(r.before.missed, 0);
    EXPECT_EQ(r.laser_off_frames, 30);
    // The last row is the documented limit (docs/protocol.md): a light grey slide puts the
    // threshold just above the floor, under a small white icon's noise (measured 1 of 30).
    if (&r == &rows.back())
      EXPECT_LE(r.false_cursors, 3);
    else
      EXPECT_EQ(r.false_cursors, 0);
    if (r.change.usable_after) {
      // Lights on or off, a dark slide then a white one: every spot found, within the thesis's
      // +-2 / +-3 screen px (measured worst 2.08, RMS < 1).
      EXPECT_EQ(r.washed_out_frames, 0);
      EXPECT_EQ(r.after.missed, 0);
      EXPECT_LT(r.after.x.worst, 2.5);
      EXPECT_LT(r.after.y.worst, 2.5);
      EXPECT_LT(r.after.x.rms, 1.2);
      EXPECT_LT(r.after.y.rms, 1.2);
    } else {
      // Too bright to tell the spot from the screen: said so, and no cursor at all.
      EXPECT_EQ(r.after.missed, r.after.frames);
      EXPECT_EQ(r.washed_out_frames, r.laser_off_frames + r.after.frames);
    }
  }
  // The lights switched on: the threshold follows them up; switched off, down.
  EXPECT_GT(rows[0].threshold_after, rows[0].threshold_before + 15);
  EXPECT_LT(rows[4].threshold_after, rows[4].threshold_before - 15);
  // The small white icon on a dark slide: the threshold at the floor, spots must saturate.
  EXPECT_EQ(rows[7].threshold_after, 200);
  EXPECT_EQ(rows[8].threshold_after, 200);
}

TEST(LaserProtocol, AThresholdFixedAtCalibrationFailsWhenTheLightsGoOn) {
  // What following the background fixes (docs/protocol.md): the blinds opened after
  // calibration, and the calibration's threshold gives a cursor on the laser-off screen.
  LaserSetup fixed;
  fixed.processing.follow_background = false;
  const auto changes = default_room_changes();
  EXPECT_GT(measure_room_change(fixed, changes[5]).false_cursors, 10);
  // The lights on: the noise above the calibration's threshold forms blobs, and with the
  // laser off the largest of them is taken for the spot (10 of 30 frames).
  EXPECT_GT(measure_room_change(fixed, changes[0]).false_cursors, 5);
}

TEST(LaserProtocol, ReportHasTheThesisColumnAndTheCsvEveryFrame) {
  LaserReport r;
  r.accuracy = measure_laser_accuracy(r.setup, 1, &r.records);
  r.rate = measure_laser_rate(r.setup, 10, 1);
  EXPECT_TRUE(std::isfinite(r.rate.frames_per_s));
  EXPECT_GT(r.rate.frames_per_s, 0.0);
  LaserSetup roi;
  roi.processing.roi.enabled = true;
  r.rate_roi = measure_laser_rate(roi, 10, 1);
  EXPECT_TRUE(std::isfinite(r.rate_roi.frames_per_s));  // every frame tracked with ROI too
  std::ostringstream md, csv;
  write_laser_markdown(r, md, "vg-measure laser");
  write_laser_csv(r.records, csv);
  EXPECT_NE(md.str().find("| X accuracy (25 points) | ±2 screen px average |"), std::string::npos);
  EXPECT_NE(md.str().find("605 Hz"), std::string::npos);
  EXPECT_NE(md.str().find("ROI: "), std::string::npos);
  std::size_t lines = 0;
  for (char c : csv.str()) lines += c == '\n';
  EXPECT_EQ(lines, 1 + r.records.size());
}

TEST(LaserProtocol, ABadSetupIsAClearError) {
  LaserSetup s;
  s.distance_m = 0.3;  // turned 80 degrees so close, the screen's far edge is behind the camera
  s.off_axis_deg = 80;
  EXPECT_THROW(laser_scene(s, {}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace vg::protocol
