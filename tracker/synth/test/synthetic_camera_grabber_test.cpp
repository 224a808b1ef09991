#include "vg/synth/synthetic_camera_grabber.hpp"

#include <cmath>
#include <filesystem>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "vg/camera/camera_file.hpp"
#include "vg/camera/rig_file.hpp"
#include "vg/graph/graph.hpp"
#include "vg/io/source_error.hpp"
#include "vg/io/source_node.hpp"
#include "vg/io/source_registry.hpp"
#include "vg/synth/rig.hpp"

namespace vg::synth {
namespace {

struct FrameSink final : graph::Writer<Frame> {
  using Writer::Writer;
  std::vector<Frame> frames;
  void write(const Frame& f) override { frames.push_back(f); }
};

io::SourceRegistry registry() {
  auto r = io::SourceRegistry::with_builtins();
  register_synthetic_sources(r);
  return r;
}

TEST(SyntheticCameraGrabber, EveryNamedSceneIsASource) {
  const auto r = registry();
  for (const auto& name : scene_names()) EXPECT_TRUE(r.has("synthetic:" + name)) << name;
  EXPECT_TRUE(r.has("synthetic:spots"));  // the built-ins stay
}

TEST(SyntheticCameraGrabber, DeliversEveryFrameOfAGridInOrderWithItsTruth) {
  graph::NodeManager m;
  io::OpenedSource src = registry().open("synthetic:mouse6d-grid?seed=5&fps=0");
  EXPECT_FALSE(src.live);
  auto* grabber = dynamic_cast<SyntheticCameraGrabber*>(src.grabber.get());
  ASSERT_NE(grabber, nullptr);
  const SyntheticCamera& cam = grabber->camera();
  EXPECT_EQ(grabber->frames(), 75);
  io::SourceNodes s = io::add_source(m, std::move(src));
  auto& sink = m.make<FrameSink>("sink");
  graph::connect(s.frames, sink.input);
  EXPECT_EQ(m.run().outcome, graph::GraphOutcome::Finished);
  ASSERT_EQ(sink.frames.size(), 75u);
  for (std::size_t k = 0; k < sink.frames.size(); ++k) {
    const Frame& f = sink.frames[k];
    EXPECT_EQ(f.index, static_cast<std::int64_t>(k));
    EXPECT_EQ(f.image.type(), CV_8UC1);
    EXPECT_EQ(f.source, "synthetic:mouse6d-grid");
    // File-like: stamped with the scene's time (60 Hz), not when it was rendered.
    EXPECT_EQ(f.capture_ns - sink.frames[0].capture_ns,
              std::llround(static_cast<double>(k) * 1e9 / cam.scene().fps));
  }
  // The frames are the renderer's, byte for byte (same seed), so the truth applies to them.
  EXPECT_EQ(cv::norm(sink.frames[30].image, cam.render(30).image, cv::NORM_INF), 0.0);
}

TEST(SyntheticCameraGrabber, ParametersAndErrors) {
  const auto r = registry();
  io::OpenedSource paced = r.open("synthetic:laser?fps=120&frames=3&noise=0");
  EXPECT_TRUE(paced.live);
  auto* g = dynamic_cast<SyntheticCameraGrabber*>(paced.grabber.get());
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->frames(), 3);
  EXPECT_FALSE(g->camera().scene().sensor.noise);
  EXPECT_THROW(r.open("synthetic:mouse6d-grid?bogus=1"), io::SourceError);
  EXPECT_THROW(r.open("synthetic:mouse6d-grid?frames=abc"), io::SourceError);
  EXPECT_THROW(r.open("synthetic:mouse6d-grid?blur=0"), io::SourceError);
}

TEST(SyntheticCameraGrabber, DefaultsToTheScenesRateAsALiveCamera) {
  io::OpenedSource src = registry().open("synthetic:laser");
  EXPECT_TRUE(src.live);
  auto* g = dynamic_cast<SyntheticCameraGrabber*>(src.grabber.get());
  ASSERT_NE(g, nullptr);
  EXPECT_TRUE(g->paced());
  EXPECT_EQ(g->frames(), g->camera().scene().frame_count());
  EXPECT_EQ(src.description,
            "built-in synthetic camera, scene laser (640x480, 310 frames at 60 fps)");
}

TEST(SyntheticCameraGrabber, LoopRepeatsTheSceneWithIndicesCounting) {
  graph::NodeManager m;
  io::OpenedSource src = registry().open("synthetic:mouse4d-static?frames=7&fps=0&loop=1");
  auto* g = dynamic_cast<SyntheticCameraGrabber*>(src.grabber.get());
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->frames(), 7);
  EXPECT_NE(src.description.find("looped"), std::string::npos);
  // A 300-frame scene looped: frame 305 shows scene frame 5.
  EXPECT_EQ(g->truth(305).frame, 5);
  io::SourceNodes s = io::add_source(m, std::move(src));
  auto& sink = m.make<FrameSink>("sink");
  graph::connect(s.frames, sink.input);
  EXPECT_EQ(m.run().outcome, graph::GraphOutcome::Finished);
  ASSERT_EQ(sink.frames.size(), 7u);
  EXPECT_EQ(sink.frames.back().index, 6);
  // Without loop, frames beyond the scene are cut to its length; endless with loop alone.
  auto* cut = dynamic_cast<SyntheticCameraGrabber*>(
      registry().open("synthetic:laser-calibration?frames=50&fps=0").grabber.get());
  ASSERT_NE(cut, nullptr);
  EXPECT_EQ(cut->frames(), 10);
  EXPECT_EQ(
      dynamic_cast<SyntheticCameraGrabber*>(registry().open("synthetic:laser?loop=1").grabber.get())
          ->frames(),
      -1);
}

TEST(SyntheticCameraGrabber, UnknownSceneAndBadCountsAreClearErrors) {
  const auto r = registry();
  try {
    r.open("synthetic:nope");
    FAIL() << "no error";
  } catch (const io::SourceError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown synthetic scene 'nope'"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(r.open("synthetic:laser?frames=0"), io::SourceError);
  EXPECT_THROW(r.open("synthetic:laser?fps=-1"), io::SourceError);
  EXPECT_THROW(r.open("synthetic:laser?fps=20000"), io::SourceError);
}

TEST(SyntheticCameraGrabber, PacedSourceRunsAsALiveCamera) {
  graph::NodeManager m;
  io::SourceNodes s =
      io::add_source(m, registry().open("synthetic:mouse4d-static?fps=200&frames=6"));
  EXPECT_TRUE(s.live);
  auto& sink = m.make<FrameSink>("sink");
  graph::connect(s.frames, sink.input);
  EXPECT_EQ(m.run().outcome, graph::GraphOutcome::Finished);
  ASSERT_FALSE(sink.frames.empty());
  EXPECT_LE(sink.frames.size(), 6u);
  EXPECT_EQ(sink.frames.back().index, 5);  // a live buffer may drop, never reorders
}

// A two-camera rig of the lissajous scene as vg-synth --rig writes it: rig.yaml, camK/camera.yaml.
std::filesystem::path write_rig(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("vg-synth-source-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const Scene world = make_scene("mouse6d-lissajous");
  RigSpec spec;
  spec.spread_deg = 75;
  camera::RigFile file;
  file.frame = "world";
  for (const RigCamera& c : make_rig(spec, working_centre(world))) {
    std::filesystem::create_directories(dir / c.id);
    camera::write_camera_file((dir / c.id / "camera.yaml").string(), c.lens);
    file.cameras.push_back(
        {c.id, c.id + "/camera.yaml", c.world_from_camera.R, c.world_from_camera.t, std::nullopt});
  }
  camera::write_rig_file((dir / "rig.yaml").string(), file);
  return dir;
}

struct Delivered {
  std::vector<Frame> frames;
  const SyntheticCameraGrabber* grabber{nullptr};
  std::unique_ptr<graph::NodeManager> graph;  // owns the grabber
};

Delivered run_source(const std::string& uri) {
  Delivered d;
  d.graph = std::make_unique<graph::NodeManager>();
  io::OpenedSource src = registry().open(uri);
  EXPECT_TRUE(src.live) << uri;
  d.grabber = dynamic_cast<SyntheticCameraGrabber*>(src.grabber.get());
  io::SourceNodes s = io::add_source(*d.graph, std::move(src));
  auto& sink = d.graph->make<FrameSink>("sink");
  graph::connect(s.frames, sink.input);
  EXPECT_EQ(d.graph->run().outcome, graph::GraphOutcome::Finished);
  d.frames = sink.frames;
  return d;
}

// The device in the world frame as camera `g` saw it in frame f (its truth through its pose).
Pose world_pose(const Delivered& d, const Frame& f, const Pose& world_from_camera) {
  const FrameTruth t = d.grabber->truth(f.index, f.capture_ns);
  EXPECT_EQ(t.stamp_ns, f.capture_ns);
  Pose p;
  p.R = world_from_camera.R * t.pose->R;
  p.t = world_from_camera.R * t.pose->t + world_from_camera.t;
  return p;
}

TEST(SyntheticCameraGrabber, ClockFrameTimeIsTheStampModuloTheScriptsPeriod) {
  const Scene s = make_scene("mouse6d-lissajous");  // 600 frames at 60 fps: a 10 s period
  EXPECT_DOUBLE_EQ(clock_frame_time(s, 0), 0.0);
  EXPECT_DOUBLE_EQ(clock_frame_time(s, 500'000'000), 30.0);
  EXPECT_DOUBLE_EQ(clock_frame_time(s, 123'410'500'000'000), 30.0);  // 12341 periods later
  EXPECT_NEAR(clock_frame_time(s, 9'999'000'000), 599.94, 1e-9);
  EXPECT_DOUBLE_EQ(clock_frame_time(s, -500'000'000), 570.0);
}

// Two trackers' sources, one per camera of a rig, started one after the other at different
// rates: every frame of each is drawn at its capture stamp's script time, so both see the
// device where the world script has it at that stamp, whenever each started.
TEST(SyntheticCameraGrabber, RigCamerasOfSeparateSourcesSeeOneDevicePoseAtOneStamp) {
  const auto dir = write_rig("clocked");
  const std::string rig = (dir / "rig.yaml").string();
  const Delivered a =
      run_source("synthetic:mouse6d-lissajous?rig=" + rig + "&camera=cam0&fps=120&frames=8");
  const Delivered b =
      run_source("synthetic:mouse6d-lissajous?rig=" + rig + "&camera=cam1&fps=90&frames=8");
  ASSERT_NE(a.grabber, nullptr);
  ASSERT_NE(b.grabber, nullptr);
  ASSERT_GE(a.frames.size(), 2u);
  ASSERT_GE(b.frames.size(), 2u);
  EXPECT_TRUE(a.grabber->clocked());
  EXPECT_EQ(a.grabber->frames(), 8);
  EXPECT_EQ(a.grabber->camera().scene().name, "mouse6d-lissajous@cam0");
  const RigCameraOfFile cam0 = read_rig_camera(rig, "cam0"), cam1 = read_rig_camera(rig, "cam1");
  EXPECT_EQ(cam1.index, 1);
  EXPECT_EQ(a.grabber->camera().scene().camera.fx(), cam0.camera.lens.fx());
  EXPECT_EQ(b.grabber->camera().scene().camera.fx(), cam1.camera.lens.fx());
  const Scene world = make_scene("mouse6d-lissajous");
  double worst_m = 0, worst_rad = 0;
  int moved = 0;
  for (const auto* d : {&a, &b})
    for (const Frame& f : d->frames) {
      const double time = clock_frame_time(d->grabber->camera().scene(), f.capture_ns);
      // The image is the one drawn at the stamp's script time, byte for byte.
      EXPECT_EQ(cv::norm(f.image, d->grabber->camera().render(f.index, time).image, cv::NORM_INF),
                0.0)
          << f.index;
      const Pose seen = world_pose(*d, f, (d == &a ? cam0 : cam1).camera.world_from_camera);
      const Pose scripted = world.motion.at(clock_frame_time(world, f.capture_ns)).pose;
      worst_m = std::max(worst_m, (seen.t - scripted.t).norm());
      worst_rad = std::max(worst_rad, Eigen::AngleAxisd(seen.R.transpose() * scripted.R).angle());
      // Not the script from the source's own start: frame k is not scene frame k.
      moved += (seen.t - world.motion.at(static_cast<double>(f.index)).pose.t).norm() > 1e-6;
    }
  EXPECT_LT(worst_m, 1e-12);
  EXPECT_LT(worst_rad, 1e-9);
  EXPECT_GT(moved, 0);
  // At one stamp (one of b's), both cameras see the same device pose in the world.
  const Frame& fb = b.frames.front();
  Frame at_b = fb;
  at_b.index = 0;
  const Pose from_a = world_pose(a, at_b, cam0.camera.world_from_camera);
  const Pose from_b = world_pose(b, fb, cam1.camera.world_from_camera);
  EXPECT_LT((from_a.t - from_b.t).norm(), 1e-12);
  EXPECT_LT(Eigen::AngleAxisd(from_a.R.transpose() * from_b.R).angle(), 1e-9);
  std::filesystem::remove_all(dir);
}

TEST(SyntheticCameraGrabber, RigCameraOptionsAreCheckedAndNamed) {
  const auto dir = write_rig("errors");
  const std::string rig = (dir / "rig.yaml").string();
  const auto r = registry();
  const auto message = [&](const std::string& uri) {
    try {
      r.open(uri);
    } catch (const io::SourceError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string base = "synthetic:mouse6d-lissajous?rig=" + rig;
  EXPECT_NE(message(base).find("rig and camera go together"), std::string::npos) << message(base);
  EXPECT_NE(message(base + "&camera=cam7").find("no camera 'cam7' (it has cam0, cam1)"),
            std::string::npos)
      << message(base + "&camera=cam7");
  EXPECT_NE(message(base + "&camera=cam0&fps=0").find("a rig camera is paced"), std::string::npos);
  EXPECT_NE(message("synthetic:laser?rig=" + rig + "&camera=cam0").find("not a projected screen"),
            std::string::npos);
  const std::string missing = "synthetic:mouse6d-lissajous?rig=/nonexistent/rig.yaml&camera=cam0";
  EXPECT_NE(message(missing).find("/nonexistent/rig.yaml"), std::string::npos) << message(missing);
  std::filesystem::remove(dir / "cam1" / "camera.yaml");
  EXPECT_NE(message(base + "&camera=cam1").find("camera 'cam1'"), std::string::npos)
      << message(base + "&camera=cam1");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vg::synth
