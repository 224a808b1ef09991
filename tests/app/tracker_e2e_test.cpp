// End to end: the vg-tracker command on the built-in synthetic camera, its JSONL record
// checked against the scene's ground truth, for every wired mode. The accuracy tests give
// --filter none: they measure the raw pose (the tracker's default is the One Euro filter).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::app {
namespace {

using nlohmann::json;
using testing::quote;
using testing::run_command;

class TrackerE2E : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::scratch_dir_for_test("vg-tracker-e2e"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  testing::CommandResult tracker(const std::string& args) {
    return run_command(std::string(VG_TRACKER_EXE) + " " + args, dir_);
  }
  std::vector<json> read_record(const std::filesystem::path& p) {
    std::vector<json> lines;
    std::ifstream in(p);
    std::string line;
    while (std::getline(in, line)) lines.push_back(json::parse(line));  // throws if invalid
    return lines;
  }
  std::filesystem::path dir_;
};

double angle_between_deg(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  const double dot = std::abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return 2.0 * std::acos(std::min(1.0, dot)) * 180.0 / std::numbers::pi;
}

int visible_leds(const synth::FrameTruth& t) {
  int n = 0;
  for (const auto& l : t.leds) n += l.visible && l.name != "Lt";
  return n;
}

TEST_F(TrackerE2E, Mouse6dAutocalConvergesToTheTruth) {
  // The thesis's focal auto-calibration (no camera file, no FOV): after a settling period the
  // poses match the truth (the worst errors are printed).
  const std::string scene = "mouse6d-lissajous";
  const auto rec = dir_ / "r.jsonl";
  const auto r = tracker("--mode mouse6d --autocal --filter none --source " +
                         quote("synthetic:" + scene + "?frames=240&fps=0") +
                         " --no-dds --quiet --record " + quote(rec.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const synth::SyntheticCamera camera(synth::make_scene(scene));
  int tracked = 0;
  double worst_mm = 0, worst_deg = 0;
  for (const auto& j : read_record(rec)) {
    if (j["topic"] != "pose6" || j["state"] != "tracking" || j["frame"] < 120) continue;
    ++tracked;
    const synth::FrameTruth truth = camera.truth(j["frame"].get<std::int64_t>());
    const auto p = j["position_m"].get<std::array<double, 3>>();
    worst_mm =
        std::max(worst_mm, 1000.0 * std::hypot(p[0] - truth.pose->t.x(), p[1] - truth.pose->t.y(),
                                               p[2] - truth.pose->t.z()));
    worst_deg =
        std::max(worst_deg, angle_between_deg(j["quaternion_wxyz"].get<std::array<double, 4>>(),
                                              truth.pose->quaternion_wxyz()));
  }
  std::printf("mouse6d --autocal %s frames 120-239: tracked %d, worst error %.2f mm, %.2f deg\n",
              scene.c_str(), tracked, worst_mm, worst_deg);
  EXPECT_GE(tracked, 110);  // measured 120, 0.37 mm, 0.19 deg
  EXPECT_LT(worst_mm, 3.0);
  EXPECT_LT(worst_deg, 1.0);
}

TEST_F(TrackerE2E, Mouse6dPosesMatchGroundTruth) {
  const std::string scene = "mouse6d-lissajous";
  const int frames = 120;
  const auto rec = dir_ / "r.jsonl";
  const auto r =
      tracker("--mode mouse6d --filter none --source " +
              quote("synthetic:" + scene + "?frames=" + std::to_string(frames) + "&fps=0") +
              " --no-dds --quiet --record " + quote(rec.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const synth::SyntheticCamera camera(synth::make_scene(scene));
  std::map<std::int64_t, json> poses;
  int presses = 0, releases = 0;
  for (const auto& j : read_record(rec)) {
    if (j["topic"] == "pose6") poses[j["frame"].get<std::int64_t>()] = j;
    if (j["topic"] == "trigger") (j["pressed"].get<bool>() ? presses : releases)++;
    EXPECT_EQ(j["device"], "mouse6d");
  }
  ASSERT_EQ(poses.size(), static_cast<std::size_t>(frames)) << "one pose6 sample per frame";
  int tracked = 0, identifiable = 0;
  double worst_mm = 0, worst_deg = 0;
  for (const auto& [frame, j] : poses) {
    const synth::FrameTruth truth = camera.truth(frame);
    ASSERT_TRUE(truth.pose);
    if (visible_leds(truth) == 5) ++identifiable;
    if (j["state"] != "tracking") {
      EXPECT_FALSE(j.contains("position_m")) << "a lost frame carries no pose";
      continue;
    }
    ++tracked;
    const auto p = j["position_m"].get<std::array<double, 3>>();
    const double err_mm = 1000.0 * std::hypot(p[0] - truth.pose->t.x(), p[1] - truth.pose->t.y(),
                                              p[2] - truth.pose->t.z());
    const double err_deg = angle_between_deg(j["quaternion_wxyz"].get<std::array<double, 4>>(),
                                             truth.pose->quaternion_wxyz());
    worst_mm = std::max(worst_mm, err_mm);
    worst_deg = std::max(worst_deg, err_deg);
  }
  std::printf(
      "mouse6d %s: tracked %d of %d frames (%d with all 5 pattern LEDs visible), worst "
      "error %.2f mm, %.2f deg\n",
      scene.c_str(), tracked, frames, identifiable, worst_mm, worst_deg);
  EXPECT_GE(tracked, identifiable * 9 / 10);
  EXPECT_LT(worst_mm, 8.0);  // thesis Table 5.1: +-6 mm X, +-8 mm Z at 30 cm
  EXPECT_LT(worst_deg, 3.0);
  EXPECT_GE(presses, 1);  // the scene presses the trigger every 120 frames
}

TEST_F(TrackerE2E, Mouse4dPosesMatchGroundTruth) {
  const std::string scene = "mouse4d-grid";
  const auto rec = dir_ / "r.jsonl";
  const auto r =
      tracker("--mode mouse4d --filter none --source " + quote("synthetic:" + scene + "?fps=0") +
              " --no-dds --quiet --record " + quote(rec.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const synth::SyntheticCamera camera(synth::make_scene(scene));
  int tracked = 0, both_visible = 0, samples = 0;
  double worst_xy = 0, worst_z = 0, worst_roll = 0;
  int status_lines = 0;
  for (const auto& j : read_record(rec)) {
    if (j["topic"] == "status") {  // the tracker's status reports, the final one at least
      ++status_lines;
      continue;
    }
    ASSERT_EQ(j["topic"], "pose4");
    ++samples;
    const synth::FrameTruth truth = camera.truth(j["frame"].get<std::int64_t>());
    if (visible_leds(truth) == 2) ++both_visible;
    if (j["state"] != "tracking") continue;
    ++tracked;
    const auto p = j["position_m"].get<std::array<double, 3>>();
    worst_xy = std::max(
        {worst_xy, std::abs(p[0] - truth.pose->t.x()), std::abs(p[1] - truth.pose->t.y())});
    worst_z = std::max(worst_z, std::abs(p[2] - truth.pose->t.z()));
    // Roll of the A->B direction about the camera z axis; LEDs alike: (-90, 90].
    const auto e = truth.pose->euler_deg();
    double d = j["roll_deg"].get<double>() - e[2];
    while (d > 90) d -= 180;
    while (d <= -90) d += 180;
    worst_roll = std::max(worst_roll, std::abs(d));
  }
  const auto n = camera.scene().frame_count();
  std::printf(
      "mouse4d %s: tracked %d of %lld frames (%d with both LEDs visible), worst X/Y "
      "%.2f mm, Z %.2f mm, roll %.2f deg\n",
      scene.c_str(), tracked, static_cast<long long>(n), both_visible, 1000 * worst_xy,
      1000 * worst_z, worst_roll);
  EXPECT_EQ(samples, n);
  EXPECT_GE(status_lines, 1);
  // Measured 75/75, X/Y 0.19 mm, Z 4.4 mm (thesis FOV model), roll 0.27 deg; thesis Table 4.1:
  // +-1 mm X/Y, +-3..5 mm Z, roll +-2 deg at 1 m.
  EXPECT_GE(tracked, both_visible * 95 / 100);
  EXPECT_LT(worst_xy, 0.001);
  EXPECT_LT(worst_z, 0.008);
  EXPECT_LT(worst_roll, 1.0);
}

// The shipped marked 4-DOF device file on vg-synth's marked device (LED B brighter and
// larger): every frame tracked, and the mark read, i.e. a roll of 170 degrees reads 170, not the
// -10 that identical LEDs would give. (With cue: peak the file tracked 1 of 10 frames: the
// marked LED saturates.)
TEST_F(TrackerE2E, ShippedMarkedDeviceFileTracksTheSyntheticMarkedDevice) {
  const char* src = std::getenv("VG_SOURCE_DIR");
  ASSERT_NE(src, nullptr);
  const std::string device = (std::filesystem::path(src) / "config/device-4dof-marked.yaml");
  for (const double roll : {10.0, 170.0, -100.0}) {
    const auto frames = dir_ / ("frames" + std::to_string(static_cast<int>(roll)));
    const auto synth = run_command(std::string(VG_SYNTH_EXE) +
                                       " --scene mouse4d-static --mark-b --frames 10 -q --pose "
                                       "0.02,0.01,1,0,0," +
                                       std::to_string(roll) + " --out " + quote(frames.string()),
                                   dir_);
    ASSERT_EQ(synth.code, 0) << synth.err;
    const auto rec = dir_ / "r.jsonl";
    const auto r = tracker("--mode mouse4d --filter none --device " + quote(device) + " --source " +
                           quote((frames / "%05d.png").string()) +
                           " --no-dds --quiet --overwrite --record " + quote(rec.string()));
    ASSERT_EQ(r.code, 0) << r.err;
    int tracked = 0;
    double worst_roll = 0;
    for (const auto& j : read_record(rec)) {
      if (j["topic"] != "pose4" || j["state"] != "tracking") continue;
      ++tracked;
      double d = j["roll_deg"].get<double>() - roll;
      d -= 360 * std::round(d / 360);
      worst_roll = std::max(worst_roll, std::abs(d));
    }
    EXPECT_EQ(tracked, 10) << "roll " << roll;
    EXPECT_LT(worst_roll, 1.0) << "roll " << roll;
  }
}

TEST_F(TrackerE2E, LaserScreenAndCursorMatchGroundTruth) {
  const auto rec = dir_ / "r.jsonl";
  const auto r = tracker("--mode laser --source " + quote("synthetic:laser?frames=80&fps=0") +
                         " --no-dds --quiet --record " + quote(rec.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const synth::SyntheticCamera camera(synth::make_scene("laser"));
  int screens = 0, visible = 0, truth_visible = 0;
  double worst_corner = 0, worst_cursor = 0, sum_sq = 0;
  for (const auto& j : read_record(rec)) {
    const synth::FrameTruth truth = camera.truth(j["frame"].get<std::int64_t>());
    if (j["topic"] == "screen") {
      ++screens;
      ASSERT_TRUE(truth.screen);
      const auto c = j["corners_px"].get<std::vector<std::array<double, 2>>>();
      for (int k = 0; k < 4; ++k)
        worst_corner = std::max(worst_corner, std::hypot(c[k][0] - truth.screen->corners_px[k].x,
                                                         c[k][1] - truth.screen->corners_px[k].y));
    } else if (j["topic"] == "cursor") {
      if (truth.cursor && truth.cursor->visible) ++truth_visible;
      if (!j["visible"].get<bool>()) continue;
      ++visible;
      ASSERT_TRUE(truth.cursor && truth.cursor->visible) << "cursor without a laser spot";
      const auto s = j["screen_px"].get<std::array<double, 2>>();
      const double e =
          std::hypot(s[0] - truth.cursor->screen_px.x, s[1] - truth.cursor->screen_px.y);
      worst_cursor = std::max(worst_cursor, e);
      sum_sq += e * e;
    }
  }
  std::printf(
      "laser: screen corners worst %.2f px; cursor visible %d of %d, worst %.2f screen px, "
      "RMS %.2f\n",
      worst_corner, visible, truth_visible, worst_cursor,
      visible ? std::sqrt(sum_sq / visible) : 0.0);
  EXPECT_EQ(screens, 1);
  EXPECT_LT(worst_corner, 2.0);
  // Measured: corners 0.19 px, 70/70 visible, worst 3.0 px, RMS 1.0 px; thesis Table 6.1:
  // +-2 / +-3 screen px average.
  EXPECT_GE(visible, truth_visible * 95 / 100);
  EXPECT_LT(worst_cursor, 5.0);
  EXPECT_LT(std::sqrt(sum_sq / std::max(visible, 1)), 2.0);
}

// A k1 = -0.2 lens: vg-synth renders the laser scene through it (plain slide) and writes its
// camera file; vg-tracker --camera undoes the lens. The screen sample's corners are the
// homography's own (undistorted px): the homography takes them to the screen's corners.
TEST_F(TrackerE2E, LaserWithTheCameraFileUndoesTheLens) {
  const auto frames = dir_ / "frames";
  const auto made = run_command(std::string(VG_SYNTH_EXE) +
                                    " --scene laser --k1 -0.2 --screen-contrast 0 --frames 50 -q "
                                    "--out " +
                                    quote(frames.string()),
                                dir_);
  ASSERT_EQ(made.code, 0) << made.err;
  const auto rec = dir_ / "r.jsonl";
  const auto r = tracker("--mode laser --source " + quote((frames / "%05d.png").string()) +
                         " --camera " + quote((frames / "camera.yaml").string()) +
                         " --no-dds --quiet --record " + quote(rec.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  std::map<std::int64_t, std::array<double, 2>> truth;
  std::ifstream in(frames / "truth.jsonl");
  for (std::string line; std::getline(in, line);) {
    const json t = json::parse(line);
    if (t["cursor"].contains("screen_px"))
      truth[t["frame"].get<std::int64_t>()] = t["cursor"]["screen_px"].get<std::array<double, 2>>();
  }
  int screens = 0, cursors = 0;
  double worst = 0;
  for (const auto& j : read_record(rec)) {
    if (j["topic"] == "screen") {
      ++screens;
      const auto c = j["corners_px"].get<std::vector<std::array<double, 2>>>();
      const auto h = j["homography"].get<std::array<double, 9>>();
      const double w = 1024, hh = 768;
      const std::array<std::array<double, 2>, 4> screen{{{0, 0}, {w, 0}, {w, hh}, {0, hh}}};
      for (int k = 0; k < 4; ++k) {
        const double z = h[6] * c[k][0] + h[7] * c[k][1] + h[8];
        EXPECT_NEAR((h[0] * c[k][0] + h[1] * c[k][1] + h[2]) / z, screen[k][0], 1e-3);
        EXPECT_NEAR((h[3] * c[k][0] + h[4] * c[k][1] + h[5]) / z, screen[k][1], 1e-3);
      }
    } else if (j["topic"] == "cursor" && j["visible"].get<bool>()) {
      const auto f = j["frame"].get<std::int64_t>();
      ASSERT_TRUE(truth.count(f)) << f;
      const auto s = j["screen_px"].get<std::array<double, 2>>();
      worst = std::max(worst, std::hypot(s[0] - truth[f][0], s[1] - truth[f][1]));
      ++cursors;
    }
  }
  std::printf("laser through a k1 = -0.2 lens with its camera file: %d cursors, worst %.2f px\n",
              cursors, worst);
  EXPECT_EQ(screens, 1);
  EXPECT_EQ(cursors, 40);
  EXPECT_LT(worst, 1.0);  // measured 0.3-0.4 (docs/protocol.md, "The lens")
}

// The laser's clicks reach the record as trigger edges of the laser device: the laser-clicks
// scene paced at 60 fps (capture stamps 1/60 s apart): a dwell on "play" completes 60 frames
// after the hold began (frame 25), a blink on "next" on the frame the spot returns (139).
// A frame the processor drops (a live source) can only move a click later, by a frame.
TEST_F(TrackerE2E, LaserDwellAndBlinkClicksArePublishedAsTriggerEdges) {
  const auto rec = dir_ / "r.jsonl";
  const auto r = tracker("--mode laser --source " + quote("synthetic:laser-clicks?fps=60") +
                         " --no-dds --quiet --record " + quote(rec.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<std::pair<std::int64_t, bool>> edges;
  std::int64_t last_cursor_frame = -1;
  for (const auto& j : read_record(rec)) {
    if (j["topic"] == "cursor") last_cursor_frame = j["frame"].get<std::int64_t>();
    if (j["topic"] != "trigger") continue;
    EXPECT_EQ(j["device"], "laser");
    edges.emplace_back(j["frame"].get<std::int64_t>(), j["pressed"].get<bool>());
    // The record keeps the publishing order: a click follows the cursor of its own frame, so
    // a subscriber clicks where the spot is (after a blink the cursor before was invisible).
    EXPECT_EQ(last_cursor_frame, edges.back().first) << "a click published before its cursor";
  }
  ASSERT_EQ(edges.size(), 4u);
  EXPECT_TRUE(edges[0].second && !edges[1].second && edges[2].second && !edges[3].second);
  EXPECT_GE(edges[0].first, 84);
  EXPECT_LE(edges[0].first, 87);
  EXPECT_GE(edges[2].first, 139);
  EXPECT_LE(edges[2].first, 141);
  for (int i : {1, 3}) EXPECT_GT(edges[static_cast<std::size_t>(i)].first, edges[i - 1].first);
}

TEST_F(TrackerE2E, SeveralDevicesFromOneConfigFile) {
  const auto cfg = dir_ / "two.yaml";
  const auto rec = dir_ / "r.jsonl";
  std::ofstream(cfg) << "dds: false\nquiet: true\nrecord: " << rec.string() << "\n"
                     << "devices:\n"
                     << "  - mode: mouse6d\n    source: synthetic:mouse6d-static?frames=20&fps=0\n"
                     << "    device_id: left-hand\n"
                     << "  - mode: mouse4d\n    source: synthetic:mouse4d-static?frames=15&fps=0\n";
  const auto r = tracker("--config " + quote(cfg.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  std::map<std::string, int> per_device;
  for (const auto& j : read_record(rec))
    ++per_device[j["device"].get<std::string>() + "/" + j["topic"].get<std::string>()];
  EXPECT_EQ(per_device["left-hand/pose6"], 20);
  EXPECT_EQ(per_device["mouse4d/pose4"], 15);
}

// The samples of the frames (not the status, which comes by the clock), without the publish
// stamp (when they left, which a replay cannot repeat).
std::vector<json> frame_samples(std::vector<json> lines) {
  std::erase_if(lines, [](const json& j) { return j["topic"] == "status"; });
  for (json& j : lines) j.erase("publish_ns");
  return lines;
}

std::vector<json> of_topic(const std::vector<json>& lines, const std::string& topic) {
  std::vector<json> out;
  for (const json& j : lines)
    if (j["topic"] == topic) out.push_back(j);
  return out;
}

// True time on replay: a run recorded with --record-video replays with the recorded capture
// stamps, so the One Euro filter sees the live run's intervals and gives the same filtered
// poses, bit for bit (the record holds doubles to the last bit). The live run is the file-like
// synthetic camera (fps=0: every frame processed, each stamped with the scene's 60 Hz time).
TEST_F(TrackerE2E, ARecordingReplaysToTheLiveRunsFilteredPosesBitForBit) {
  const auto live = dir_ / "live.jsonl", replay = dir_ / "replay.jsonl";
  const auto frames = dir_ / "frames";
  auto r =
      tracker("--mode mouse6d --source " + quote("synthetic:mouse6d-lissajous?fps=0&frames=120") +
              " --filter oneeuro --no-dds --quiet --record " + quote(live.string()) +
              " --record-video " + quote(frames.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(std::filesystem::exists(frames / "000119.png"));
  const std::string sequence = quote((frames / "%06d.png").string());
  r = tracker("--mode mouse6d --source " + sequence + " --filter oneeuro --no-dds --record " +
              quote(replay.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("a recording: its recorded stamps"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("latency n/a (replayed stamps)"), std::string::npos) << r.err;
  const auto a = frame_samples(read_record(live)), b = frame_samples(read_record(replay));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(a[i], b[i]) << i;  // stamps, state, position, quaternion, angles, trigger edges
  const auto poses = of_topic(a, "pose6");
  ASSERT_EQ(poses.size(), 120u);
  for (std::size_t i = 0; i < poses.size(); ++i)
    EXPECT_EQ(poses[i]["stamp_ns"].get<std::int64_t>() - poses[0]["stamp_ns"].get<std::int64_t>(),
              std::llround(static_cast<double>(i) * 1e9 / 60))
        << "frame " << i << ": the scene's 60 Hz";
  // The stamps matter: the same frames as a plain sequence at 30 fps filter otherwise.
  std::filesystem::remove(frames / "frames.csv");
  const auto plain = dir_ / "plain.jsonl";
  r = tracker("--mode mouse6d --source " + sequence + " --filter oneeuro --no-dds --quiet " +
              "--record " + quote(plain.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto c = of_topic(read_record(plain), "pose6");
  ASSERT_EQ(c.size(), poses.size());
  int differ = 0;
  for (std::size_t i = 0; i < c.size(); ++i) differ += poses[i]["position_m"] != c[i]["position_m"];
  EXPECT_GT(differ, 100);
}

// The laser's dwell and blink clicks on replay: a recording gives the live run's trigger edges
// (frame, stamp) and cursors exactly; the same frames as a plain sequence at --fps 60 give the
// same edges, and at the default 30 fps the dwell completes in half the frames.
TEST_F(TrackerE2E, ARecordingReplaysToTheLiveRunsLaserClicks) {
  const auto live = dir_ / "live.jsonl", replay = dir_ / "replay.jsonl";
  const auto frames = dir_ / "frames";
  auto r = tracker("--mode laser --source " + quote("synthetic:laser-clicks?fps=0") +
                   " --no-dds --quiet --record " + quote(live.string()) + " --record-video " +
                   quote(frames.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string sequence = quote((frames / "%06d.png").string());
  r = tracker("--mode laser --source " + sequence + " --no-dds --quiet --record " +
              quote(replay.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto a = frame_samples(read_record(live)), b = frame_samples(read_record(replay));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << i;
  const auto edges = [](const std::vector<json>& lines) {
    std::vector<std::pair<std::int64_t, bool>> out;
    for (const json& j : of_topic(lines, "trigger"))
      out.emplace_back(j["frame"].get<std::int64_t>(), j["pressed"].get<bool>());
    return out;
  };
  // Dwell: the hold from frame 25, 1 s = 60 frames of the scene's 60 Hz; blink: the spot back
  // on frame 139; each press released on the next frame.
  const std::vector<std::pair<std::int64_t, bool>> at_60{
      {85, true}, {86, false}, {139, true}, {140, false}};
  EXPECT_EQ(edges(a), at_60);
  std::filesystem::remove(frames / "frames.csv");
  const auto plain60 = dir_ / "plain60.jsonl", plain30 = dir_ / "plain30.jsonl";
  r = tracker("--mode laser --source " + sequence + " --fps 60 --no-dds --quiet --record " +
              quote(plain60.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(edges(read_record(plain60)), at_60);
  r = tracker("--mode laser --source " + sequence + " --no-dds --quiet --record " +
              quote(plain30.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto at_30 = edges(read_record(plain30));
  ASSERT_EQ(at_30.size(), 4u);
  EXPECT_EQ(at_30[0], (std::pair<std::int64_t, bool>{55, true}));
  EXPECT_EQ(at_30[2], (std::pair<std::int64_t, bool>{139, true}));
}

TEST_F(TrackerE2E, WithoutSourceItSaysItUsesTheSyntheticCamera) {
  const auto r = tracker("--mode mouse4d --no-dds --duration 0.5 --status-interval 0.2");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("no --source given: running on the built-in synthetic camera"),
            std::string::npos)
      << r.err;
  // The status line: frames in, processed, algorithm rate, processing time, latency, state.
  EXPECT_NE(r.err.find("[mouse4d] frames in "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("algorithm "), std::string::npos);
  EXPECT_NE(r.err.find("latency "), std::string::npos);
}

// The last status line after a stop reports the whole run (not the last partial interval,
// which may hold no frame) and why the run ended. The source is live (paced at 20/s, it drops
// to the newest frame): on a loaded machine a frame may be dropped, so the processed count is
// read from the line and checked against its tracked count and the record.
TEST_F(TrackerE2E, FinalStatusLineSummarisesTheWholeRun) {
  const auto rec = dir_ / "r.jsonl";
  const auto r =
      tracker("--mode mouse4d --source " + quote("synthetic:mouse4d-static?frames=20&fps=20") +
              " --no-dds --status-interval 0.25 --record " + quote(rec.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string last = r.err.substr(r.err.rfind('[', r.err.size() - 2));
  EXPECT_NE(last.find("[mouse4d] frames in 20 ("), std::string::npos) << last;
  int processed = 0;
  ASSERT_EQ(std::sscanf(last.c_str() + last.find(") processed "), ") processed %d", &processed), 1)
      << last;
  // A line of the last 0.25 s alone would count about 5 frames.
  EXPECT_GE(processed, 17) << last;
  EXPECT_LE(processed, 20) << last;
  EXPECT_NE(last.find("processed " + std::to_string(processed) + " | algorithm "),
            std::string::npos)
      << last;
  EXPECT_NE(last.find("(tracked " + std::to_string(processed) +
                      ", lost 0) | end of source; figures over the whole run"),
            std::string::npos)
      << last;
  EXPECT_EQ(last.find("0.00 ms"), std::string::npos) << last;
  EXPECT_EQ(r.err.find("stopped: stopped"), std::string::npos) << r.err;
  std::vector<json> status;
  for (const auto& j : read_record(rec))
    if (j["topic"] == "status") status.push_back(j);
  ASSERT_GE(status.size(), 2u);
  const json& final = status.back();
  EXPECT_EQ(final["frames_processed"], processed);
  EXPECT_GT(final["latency_us"].get<double>(), 0);
  EXPECT_GT(final["processing_us"].get<double>(), 0);
  // 20 frames paced at 20/s over the run: the whole run's rate (a later window's would be of
  // the frames since the previous line only).
  EXPECT_GT(final["capture_rate_hz"].get<double>(), 5);
  EXPECT_LT(final["capture_rate_hz"].get<double>(), 25);
}

// A run stopped by --duration says so in every device's final status line and record line
// (three devices, as in the demo: their nodes end before the status node is asked to stop).
TEST_F(TrackerE2E, FinalStatusAfterDurationSaysSo) {
  const char* src = std::getenv("VG_SOURCE_DIR");
  ASSERT_NE(src, nullptr);
  const auto rec = dir_ / "r.jsonl";
  const auto r =
      tracker("--config " + quote((std::filesystem::path(src) / "config/demo.yaml").string()) +
              " --no-dds --quiet --duration 1 --record " + quote(rec.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  std::map<std::string, std::string> last;  // device -> its last status message
  for (const auto& j : read_record(rec))
    if (j["topic"] == "status") last[j["device"]] = j["message"];
  ASSERT_EQ(last.size(), 3u);
  for (const auto& [device, message] : last)
    EXPECT_EQ(message, "stopped after --duration; figures over the whole run") << device;
}

TEST_F(TrackerE2E, SigintStopsCleanlyAndTheRecordIsComplete) {
  const auto rec = dir_ / "r.jsonl";
  const std::string cmd = std::string(VG_TRACKER_EXE) +
                          " --mode mouse6d --source 'synthetic:mouse6d-lissajous?loop=1' --no-dds "
                          "--quiet --record " +
                          quote(rec.string());
  // Interrupt once the tracker is well into its run (at most 10 s of waiting).
  const std::string wait_for_lines =
      "for i in $(seq 100); do n=$(cat " + quote(rec.string()) +
      " 2>/dev/null | wc -l); [ \"$n\" -ge 40 ] && break; sleep 0.1; done; ";
  const auto r = run_command(
      "sh -c " + quote(cmd + " & pid=$!; " + wait_for_lines + "kill -INT $pid; wait $pid"), dir_);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("stopped by signal 2"), std::string::npos) << r.err;
  const auto lines = read_record(rec);  // every line parses: nothing half-written
  EXPECT_GE(lines.size(), 40u);
  const std::string text = testing::slurp(rec);
  EXPECT_EQ(text.back(), '\n');
}

}  // namespace
}  // namespace vg::app

namespace vg::app {
namespace {

// Position standard deviation (m, norm of the per-axis deviations) of a static device.
double jitter_m(const std::vector<nlohmann::json>& lines, std::int64_t from_frame) {
  std::vector<std::array<double, 3>> p;
  for (const auto& j : lines)
    if (j["topic"] == "pose6" && j["state"] == "tracking" && j["frame"] >= from_frame)
      p.push_back(j["position_m"].get<std::array<double, 3>>());
  std::array<double, 3> mean{};
  for (const auto& x : p)
    for (int k = 0; k < 3; ++k) mean[k] += x[k] / static_cast<double>(p.size());
  double var = 0;
  for (const auto& x : p)
    for (int k = 0; k < 3; ++k) var += (x[k] - mean[k]) * (x[k] - mean[k]);
  return std::sqrt(var / static_cast<double>(p.size()));
}

TEST_F(TrackerE2E, OneEuroFilterReducesJitterOfAStaticDevice) {
  const auto raw = dir_ / "raw.jsonl", smooth = dir_ / "smooth.jsonl";
  const std::string src = " --source 'synthetic:mouse6d-static?frames=120' --no-dds --quiet";
  auto r = tracker("--mode mouse6d" + src + " --filter none --record " + quote(raw.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  r = tracker("--mode mouse6d" + src + " --filter oneeuro --record " + quote(smooth.string()));
  ASSERT_EQ(r.code, 0) << r.err;
  const double a = jitter_m(read_record(raw), 30), b = jitter_m(read_record(smooth), 30);
  std::printf("static mouse6d jitter (position std): none %.3f mm, oneeuro %.3f mm\n", a * 1000,
              b * 1000);
  EXPECT_GT(a, 0.0);
  EXPECT_LT(b, 0.7 * a);
}

// The detector's flags reach the 4-DOF mouse: frames from vg-synth at an analog gain of 8 (the
// dark background itself above the fixed threshold of 25 DN) are tracked only with
// --adaptive-threshold; 300 hot pixels (about 150 blobs) go over a cap of --max-blobs 16, said
// on the status line, and stay under --max-blobs 1024; tracked either way (the LED pair
// dominates every blob, those the cap left out too), and published: the ~150 plausible LEDs
// of the uncapped frames are a sample's `leds` of 64, its most.
TEST_F(TrackerE2E, DetectorFlagsAdaptiveThresholdAndMaxBlobsTakeEffect) {
  const auto frames = [this](const std::string& name, const std::string& effect) {
    const auto out = dir_ / name;
    const auto made =
        run_command(std::string(VG_SYNTH_EXE) + " -q --scene mouse4d-static --frames 3 " + effect +
                        " --out " + quote(out.string()),
                    dir_);
    EXPECT_EQ(made.code, 0) << made.err;
    return " --source " + quote((out / "%05d.png").string());
  };
  const auto tracked = [this](const std::string& args) {
    const auto rec = dir_ / "r.jsonl";
    std::filesystem::remove(rec);
    const auto r =
        tracker("--mode mouse4d --filter none --no-dds --record " + quote(rec.string()) + args);
    EXPECT_EQ(r.code, 0) << r.err;
    int n = 0;  // every frame published (a sample the record refuses is missing from it)
    for (const auto& j : read_record(rec)) n += j["topic"] == "pose4" && j["state"] == "tracking";
    return std::make_pair(n, r.err);
  };
  const std::string gain = frames("gain", "--analog-gain 8");
  EXPECT_EQ(tracked(gain).first, 0);
  EXPECT_EQ(tracked(gain + " --adaptive-threshold").first, 3);
  const std::string hot = frames("hot", "--hot-pixels 300 --hot-pixel-pairs 0.5");
  const auto [capped, capped_err] = tracked(hot + " --max-blobs 16");
  EXPECT_EQ(capped, 3);
  EXPECT_NE(capped_err.find("blob cap: 3 frames had more blobs than it"), std::string::npos)
      << capped_err;
  const auto [all, all_err] = tracked(hot + " --max-blobs 1024");
  EXPECT_EQ(all, 3);
  EXPECT_EQ(all_err.find("blob cap"), std::string::npos) << all_err;
}

}  // namespace
}  // namespace vg::app
