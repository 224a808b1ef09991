#include "vg/capture/v4l2_grabber.hpp"

#include <gtest/gtest.h>

#include "fake_v4l2_device.hpp"
#include "vg/graph/graph.hpp"

namespace vg::capture {
namespace {

using namespace std::chrono_literals;

// A writer that collects frame indices and stops the graph after `limit`.
class Collect final : public graph::Writer<Frame> {
 public:
  Collect(graph::NodeManager& manager, std::size_t limit)
      : graph::Writer<Frame>("collect"), manager_(manager), limit_(limit) {}
  std::vector<std::int64_t> indices;
  std::vector<Nanos> stamps;

 protected:
  void write(const Frame& f) override {
    if (indices.size() == limit_) return;  // items still queued when the stop was asked
    indices.push_back(f.index);
    stamps.push_back(f.capture_ns);
    if (indices.size() == limit_) manager_.request_stop();
  }

 private:
  graph::NodeManager& manager_;
  std::size_t limit_;
};

TEST(V4l2Grabber, RunsInAGraphAndSurvivesAnUnplug) {
  auto dev = std::make_shared<testing::FakeV4l2Device>(testing::FakeDeviceSpec{});
  dev->unplug_after(5);
  graph::NodeManager manager;
  auto& grabber = manager.make<V4l2Grabber>(dev, CaptureSettings{}, BackoffPolicy{1ms, 4ms, 2.0});
  std::vector<LinkState> states;
  std::mutex m;
  grabber.on_link_event([&](const LinkEvent& e) {
    std::lock_guard l(m);
    states.push_back(e.state);
    if (e.state == LinkState::Lost) dev->replug();  // comes back on the first retry
  });
  auto& queue = manager.make<graph::QueueBuffer<Frame>>("frames");
  auto& sink = manager.make<Collect>(manager, 12);
  graph::connect(grabber.output, queue);
  graph::connect(queue, sink.input);
  manager.start();
  const auto result = manager.wait_for(5s);
  ASSERT_TRUE(result) << "graph did not stop";
  EXPECT_TRUE(result->ok()) << result->message;
  ASSERT_EQ(sink.indices.size(), 12u);
  for (std::size_t i = 0; i < sink.indices.size(); ++i)
    EXPECT_EQ(sink.indices[i], static_cast<std::int64_t>(i));
  EXPECT_EQ(sink.stamps[0], dev->stamp_ns(0) / 1000 * 1000);
  std::lock_guard l(m);
  EXPECT_NE(std::find(states.begin(), states.end(), LinkState::Lost), states.end());
  EXPECT_NE(grabber.describe().find("Fake UVC Camera"), std::string::npos);
}

TEST(V4l2Grabber, MissingDeviceFailsAtConstruction) {
  auto dev = std::make_shared<testing::FakeV4l2Device>(testing::FakeDeviceSpec{});
  CaptureSettings s;
  s.device = "/dev/video9";
  EXPECT_THROW(V4l2Grabber(dev, s), CaptureError);
}

}  // namespace
}  // namespace vg::capture
