#include "vg/synth/synthetic_camera_grabber.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "vg/graph/graph.hpp"
#include "vg/io/source_error.hpp"
#include "vg/io/source_node.hpp"
#include "vg/io/source_registry.hpp"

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
  EXPECT_EQ(src.description, "built-in synthetic camera, scene laser (640x480, 310 frames at 60 fps)");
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
  EXPECT_EQ(dynamic_cast<SyntheticCameraGrabber*>(
                registry().open("synthetic:laser?loop=1").grabber.get())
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

}  // namespace
}  // namespace vg::synth
