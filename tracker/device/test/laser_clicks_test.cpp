// Dwell and blink clicks of the laser: scripted cursor sequences (LaserClicks alone) and a
// scripted spot path on the synthetic laser scene through the whole LaserProcessor, with the
// frame of every edge known in advance.
#include "vg/device/laser_clicks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vg/device/laser_processor.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::device {
namespace {

constexpr Nanos kStart = 1'000'000'000;
// The synthetic camera's stamps at 60 fps.
Nanos stamp(std::int64_t k) {
  return kStart + static_cast<Nanos>(std::llround(static_cast<double>(k) * 1e9 / 60.0));
}

// A hand holding still trembles: a few screen px at a few Hz.
cv::Point2d tremble(const cv::Point2d& at, std::int64_t k) {
  const auto t = static_cast<double>(k);
  return at + cv::Point2d(3.0 * std::sin(1.7 * t), 3.0 * std::cos(2.3 * t));
}

using Edges = std::vector<std::pair<std::int64_t, bool>>;  // frame, pressed

TEST(LaserClicks, DwellPressesOnTheFrameTheTimeIsReachedAndReleasesOnTheNext) {
  LaserClicks c(LaserClickConfig{}, 1024, 768);
  Edges edges;
  for (std::int64_t k = 0; k < 200; ++k) {
    // A miss on frame 50 (a gap of two frame periods) does not break the hold.
    const std::optional<cv::Point2d> p =
        k == 50 ? std::nullopt : std::optional(tremble({400, 300}, k));
    if (const auto e = c.update(stamp(k), p)) {
      edges.emplace_back(k, e->pressed);
      EXPECT_EQ(e->kind, ClickKind::Dwell);
    }
  }
  EXPECT_EQ(edges, (Edges{{60, true}, {61, false}}));  // one click per hold
}

TEST(LaserClicks, AHoldShorterThanTheDwellTimeOrAMovingSpotNeverClicks) {
  LaserClicks c(LaserClickConfig{}, 1024, 768);
  int edges = 0;
  for (std::int64_t k = 0; k < 59; ++k)
    edges += c.update(stamp(k), tremble({400, 300}, k)).has_value();
  for (std::int64_t k = 59; k < 300; ++k)  // 3 px a frame
    edges += c.update(stamp(k), cv::Point2d(100.0 + 3.0 * static_cast<double>(k - 59), 400.0))
                 .has_value();
  EXPECT_EQ(edges, 0);
}

TEST(LaserClicks, BlinkPressesOnTheFrameTheSpotReturnsWithinTheWindow) {
  // Off for 5 frames (a gap of 6 periods, 0.1 s: the shortest blink), for 29 (0.5 s: the
  // longest), for 30 (too long), for 3 (a miss), and back 60 px away (another place).
  for (const auto& [off, back_at, expected] : std::vector<std::tuple<int, double, bool>>{
           {5, 0, true}, {29, 0, true}, {30, 0, false}, {3, 0, false}, {10, 60, false}}) {
    SCOPED_TRACE(off);
    LaserClicks c(LaserClickConfig{}, 1024, 768);
    Edges edges;
    std::int64_t k = 0;
    for (; k < 20; ++k) ASSERT_FALSE(c.update(stamp(k), cv::Point2d(500, 400)));
    for (int i = 0; i < off; ++i, ++k) ASSERT_FALSE(c.update(stamp(k), std::nullopt));
    const std::int64_t back = k;
    for (; k < back + 10; ++k)
      if (const auto e = c.update(stamp(k), cv::Point2d(500 + back_at, 400)))
        edges.emplace_back(k, e->pressed);
    EXPECT_EQ(edges, expected ? (Edges{{back, true}, {back + 1, false}}) : Edges{});
  }
}

TEST(LaserClicks, ASpotLeavingTheScreenAndComingBackIsNoBlink) {
  LaserClicks c(LaserClickConfig{}, 1024, 768);
  int edges = 0;
  std::int64_t k = 0;
  for (; k < 20; ++k)  // towards the right edge, 20 px a frame, last seen at x = 1010
    edges +=
        c.update(stamp(k), cv::Point2d(630.0 + 20.0 * static_cast<double>(k), 400)).has_value();
  for (int i = 0; i < 10; ++i, ++k) edges += c.update(stamp(k), std::nullopt).has_value();
  for (int i = 0; i < 10; ++i, ++k) edges += c.update(stamp(k), cv::Point2d(1005, 400)).has_value();
  EXPECT_EQ(edges, 0);
}

TEST(LaserClicks, BadSettingsAreRefusedNamingTheField) {
  const auto refused = [](LaserClickConfig c, const std::string& field) {
    try {
      LaserClicks clicks(c, 1024, 768);
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "accepted: " << field;
  };
  LaserClickConfig c;
  c.dwell_s = 0.05;
  refused(c, "dwell time");
  c = {};
  c.dwell_radius_px = -1;
  refused(c, "dwell radius");
  c = {};
  c.blink_min_s = 0.6;  // above the window
  refused(c, "blink minimum");
  c = {};
  c.blink_max_s = std::nan("");
  refused(c, "blink window");
  c = {};
  c.blink_radius_px = 0;
  refused(c, "blink radius");
  c = {};
  c.dwell_s = 0;  // off is allowed, and so is no blink
  c.blink_max_s = 0;
  EXPECT_NO_THROW(LaserClicks(c, 1024, 768));
}

// The synthetic laser scene with a scripted spot (60 fps, 10 white frames first): a sweep, a
// trembling hold of 1.5 s at (300, 300) from frame 40 (a dwell: press at 100, release at 101),
// a trembling hold of 0.8 s at (700, 450) (too short), the laser off for 12 frames and on
// again there (a blink: press at 190, release at 191), then the spot run off the screen's
// right edge and back 0.2 s later beside where it left (no click).
std::optional<cv::Point2d> scripted(std::int64_t k) {
  const auto t = static_cast<double>(k);
  if (k < 40) return cv::Point2d(200.0 + 20.0 * (t - 10.0), 600.0);
  if (k < 130) return tremble({300, 300}, k);
  if (k < 178) return tremble({700, 450}, k);
  if (k < 190) return std::nullopt;
  if (k < 220) return tremble({700, 450}, k);
  if (k < 233) return cv::Point2d(700.0 + 25.0 * (t - 220.0), 450.0);  // last at 1000
  if (k < 245) return cv::Point2d(1060.0, 450.0);                      // beside the screen
  return cv::Point2d(1010.0 - 20.0 * (t - 245.0), 450.0);
}

TEST(LaserClicks, ScriptedSpotOnTheSyntheticScreenClicksOnTheExpectedFrames) {
  synth::Scene scene = synth::make_scene("laser");
  scene.laser_path = scripted;
  scene.motion = synth::static_motion(synth::Pose{}, 270);
  const synth::SyntheticCamera cam(scene);
  LaserProcessor p;
  Edges edges;
  std::vector<ClickKind> kinds;
  int cursors_off_screen = 0;
  for (std::int64_t k = 0; k < 270; ++k) {
    const synth::SyntheticFrame f = cam.render(k);
    const LaserResult r = p.process(Frame{f.image, k, f.truth.stamp_ns, {}});
    if (k >= 233 && k < 245) cursors_off_screen += r.cursor_px.has_value();
    if (!r.click) continue;
    edges.emplace_back(k, r.click->pressed);
    if (r.click->pressed) kinds.push_back(r.click->kind);
  }
  EXPECT_EQ(cursors_off_screen, 0);
  EXPECT_EQ(edges, (Edges{{100, true}, {101, false}, {190, true}, {191, false}}));
  EXPECT_EQ(kinds, (std::vector<ClickKind>{ClickKind::Dwell, ClickKind::Blink}));
}

}  // namespace
}  // namespace vg::device
