#include "vg/capture/reconnecting_camera.hpp"

#include <gtest/gtest.h>

#include "fake_v4l2_device.hpp"

namespace vg::capture {
namespace {

using namespace std::chrono_literals;
using testing::FakeDeviceSpec;
using testing::FakeV4l2Device;

TEST(ReconnectingCamera, RecoversFromUnplugWithBackoffAndKeepsCounting) {
  auto dev = std::make_shared<FakeV4l2Device>(FakeDeviceSpec{});
  std::vector<std::chrono::milliseconds> sleeps;
  std::vector<LinkEvent> events;
  int replug_after_sleeps = 4;
  ReconnectingCamera cam(dev, CaptureSettings{}, BackoffPolicy{100ms, 500ms, 2.0, false},
                         [&](std::chrono::milliseconds d) {
                           sleeps.push_back(d);
                           if (static_cast<int>(sleeps.size()) == replug_after_sleeps)
                             dev->replug();
                         });
  cam.on_event([&](const LinkEvent& e) { events.push_back(e); });
  dev->unplug_after(3);

  std::vector<std::int64_t> indices;
  for (int i = 0; i < 40 && indices.size() < 6; ++i)
    if (auto f = cam.grab()) indices.push_back(f->index);

  ASSERT_EQ(indices.size(), 6u);
  for (std::size_t i = 0; i < indices.size(); ++i)
    EXPECT_EQ(indices[i], static_cast<std::int64_t>(i));
  EXPECT_EQ(cam.reconnects(), 1);
  EXPECT_EQ(cam.state(), LinkState::Streaming);
  // Exponential back-off, capped.
  ASSERT_EQ(sleeps.size(), 4u);
  EXPECT_EQ(sleeps[0], 100ms);
  EXPECT_EQ(sleeps[1], 200ms);
  EXPECT_EQ(sleeps[2], 400ms);
  EXPECT_EQ(sleeps[3], 500ms);
  // Reported: streaming, lost (ENODEV), lost while retrying, streaming again.
  ASSERT_GE(events.size(), 3u);
  EXPECT_EQ(events.front().state, LinkState::Streaming);
  EXPECT_EQ(events[1].state, LinkState::Lost);
  EXPECT_NE(events[1].message.find("No such device"), std::string::npos) << events[1].message;
  EXPECT_EQ(events.back().state, LinkState::Streaming);
  EXPECT_EQ(dev->open_count(), 2);
  EXPECT_EQ(dev->open_descriptors(), 1);
}

TEST(ReconnectingCamera, BackoffResetsAfterAReconnect) {
  auto dev = std::make_shared<FakeV4l2Device>(FakeDeviceSpec{});
  std::vector<std::chrono::milliseconds> sleeps;
  ReconnectingCamera cam(dev, CaptureSettings{}, BackoffPolicy{50ms, 1000ms, 2.0, false},
                         [&](std::chrono::milliseconds d) {
                           sleeps.push_back(d);
                           if (sleeps.size() % 2 == 0) dev->replug();
                         });
  int frames = 0;
  dev->unplug_after(2);
  for (int i = 0; i < 30 && frames < 4; ++i)
    if (cam.grab()) ++frames;
  dev->unplug_after(0);
  for (int i = 0; i < 30 && frames < 6; ++i)
    if (cam.grab()) ++frames;
  EXPECT_EQ(frames, 6);
  EXPECT_EQ(cam.reconnects(), 2);
  ASSERT_EQ(sleeps.size(), 4u);
  EXPECT_EQ(sleeps[2], 50ms);  // second outage starts from the initial back-off
}

TEST(ReconnectingCamera, MissingAtStartIsAnErrorUnlessAskedToWait) {
  auto dev = std::make_shared<FakeV4l2Device>(FakeDeviceSpec{});
  dev->unplug();
  ReconnectingCamera strict(dev, CaptureSettings{}, BackoffPolicy{}, [](auto) {});
  EXPECT_THROW(strict.grab(), CaptureError);

  int sleeps = 0;
  ReconnectingCamera patient(dev, CaptureSettings{}, BackoffPolicy{10ms, 10ms, 2.0, true},
                             [&](auto) {
                               if (++sleeps == 2) dev->replug();
                             });
  std::optional<Frame> f;
  for (int i = 0; i < 10 && !f; ++i) f = patient.grab();
  EXPECT_TRUE(f);
  EXPECT_EQ(sleeps, 2);
}

TEST(ReconnectingCamera, FormatRefusalIsNotRetried) {
  FakeDeviceSpec spec;
  spec.offered = {V4L2_PIX_FMT_YUYV};
  auto dev = std::make_shared<FakeV4l2Device>(spec);
  CaptureSettings s;
  s.formats = {PixelFormat::Grey};
  int sleeps = 0;
  ReconnectingCamera cam(dev, s, BackoffPolicy{10ms, 10ms, 2.0, true}, [&](auto) { ++sleeps; });
  EXPECT_THROW(cam.grab(), CaptureError);
  EXPECT_EQ(sleeps, 0);
}

}  // namespace
}  // namespace vg::capture
