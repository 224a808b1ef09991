#include "vg/io/spots_grabber.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "vg/graph/graph.hpp"

namespace vg::io {
namespace {

// Intensity-weighted centroid of the pixels above a threshold, around a point.
cv::Point2d centroid_near(const cv::Mat& img, cv::Point2d around, int half = 10) {
  double sx = 0, sy = 0, sw = 0;
  for (int y = std::max(0, int(around.y) - half); y < std::min(img.rows, int(around.y) + half); ++y)
    for (int x = std::max(0, int(around.x) - half); x < std::min(img.cols, int(around.x) + half);
         ++x) {
      const double w = img.at<std::uint8_t>(y, x) - 12.0;
      if (w <= 20) continue;
      sx += w * x;
      sy += w * y;
      sw += w;
    }
  return sw > 0 ? cv::Point2d(sx / sw, sy / sw) : cv::Point2d(-1, -1);
}

TEST(SpotsGrabber, RendersSpotsWhereTheGroundTruthSays) {
  SpotsOptions o;
  o.spots = 3;
  o.seed = 5;
  const SpotsGrabber g(o);
  for (std::int64_t i : {0, 17, 250}) {
    const Frame f = g.render(i);
    EXPECT_EQ(f.image.type(), CV_8UC1);
    EXPECT_EQ(f.image.size(), cv::Size(640, 480));
    const auto centres = g.spot_centres(i);
    ASSERT_EQ(centres.size(), 3u);
    for (const cv::Point2d& c : centres) {
      EXPECT_GE(c.x, o.radius_px);
      EXPECT_LE(c.x, 640 - o.radius_px);
      EXPECT_GE(c.y, o.radius_px);
      EXPECT_LE(c.y, 480 - o.radius_px);
      const cv::Point2d m = centroid_near(f.image, c);
      EXPECT_NEAR(m.x, c.x, 0.25);
      EXPECT_NEAR(m.y, c.y, 0.25);
    }
  }
}

TEST(SpotsGrabber, IsDeterministicPerSeedAndMoves) {
  SpotsOptions o;
  o.noise_sigma = 2.0;
  const SpotsGrabber a(o), b(o);
  o.seed = 2;
  const SpotsGrabber c(o);
  EXPECT_EQ(cv::norm(a.render(3).image, b.render(3).image, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a.render(3).image, c.render(3).image, cv::NORM_INF), 0.0);
  const auto p0 = a.spot_centres(0), p1 = a.spot_centres(1);
  const double step = cv::norm(p1[0] - p0[0]);
  EXPECT_GT(step, 0.0);
  EXPECT_LE(step, 3.0);  // smooth motion: a detector/tracker can follow it
}

TEST(SpotsGrabber, AFiniteUnpacedSourceDeliversEveryFrameThenEnds) {
  SpotsOptions o;
  o.frames = 30;
  o.fps = 0;
  o.width = 160;
  o.height = 120;
  struct Count final : graph::Writer<Frame> {
    using Writer::Writer;
    std::vector<std::int64_t> indices;
    void write(const Frame& f) override { indices.push_back(f.index); }
  };
  graph::NodeManager m;
  auto& g = m.make<SpotsGrabber>(o);
  auto& q = m.make<graph::QueueBuffer<Frame>>("q", graph::QueueOptions{.capacity = 2});
  auto& w = m.make<Count>("count");
  graph::connect(g.output, q);
  graph::connect(q, w.input);
  EXPECT_EQ(m.run().outcome, graph::GraphOutcome::Finished);
  ASSERT_EQ(w.indices.size(), 30u);
  for (std::size_t i = 0; i < 30; ++i) EXPECT_EQ(w.indices[i], static_cast<std::int64_t>(i));
}

TEST(SpotsGrabber, APacedSourceStopsPromptly) {
  SpotsOptions o;
  o.fps = 5;  // 200 ms per frame: a stop must not wait for the next one
  struct Drop final : graph::Writer<Frame> {
    using Writer::Writer;
    void write(const Frame&) override {}
  };
  graph::NodeManager m;
  auto& g = m.make<SpotsGrabber>(o);
  auto& q = m.make<graph::QuickBuffer<Frame>>("q");
  auto& w = m.make<Drop>("drop");
  graph::connect(g.output, q);
  graph::connect(q, w.input);
  m.start();
  m.request_stop();
  EXPECT_EQ(m.wait().outcome, graph::GraphOutcome::Stopped);
  EXPECT_LE(g.stats().iterations, 2u);
}

TEST(SpotsGrabber, RejectsBadOptions) {
  SpotsOptions o;
  o.width = 8;
  EXPECT_THROW(SpotsGrabber{o}, std::invalid_argument);
  o = {};
  o.spots = -1;
  EXPECT_THROW(SpotsGrabber{o}, std::invalid_argument);
  o = {};
  o.radius_px = 0;
  EXPECT_THROW(SpotsGrabber{o}, std::invalid_argument);
  o = {};
  o.background = 250;
  o.brightness = 100;
  EXPECT_THROW(SpotsGrabber{o}, std::invalid_argument);
}

}  // namespace
}  // namespace vg::io
