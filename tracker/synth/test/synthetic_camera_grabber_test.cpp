#include "vg/synth/synthetic_camera_grabber.hpp"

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
  io::OpenedSource src = registry().open("synthetic:mouse6d-grid?seed=5");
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
    if (k > 0) {
      EXPECT_GE(f.capture_ns, sink.frames[k - 1].capture_ns);
    }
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
