#include "vg/capture/reconnecting_camera.hpp"

#include <gtest/gtest.h>

#include <algorithm>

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

// Stalls: the FAKE camera (test only) stays open and streaming but fills no buffer. Its
// virtual clock (a dequeued frame advances it by the frame period, a poll that finds nothing
// by the poll's timeout) drives the camera's stall watch, so these take no real time.
std::unique_ptr<ReconnectingCamera> stalling_camera(const std::shared_ptr<FakeV4l2Device>& dev,
                                                    CaptureSettings settings,
                                                    std::vector<LinkEvent>& events) {
  auto cam = std::make_unique<ReconnectingCamera>(
      dev, std::move(settings), BackoffPolicy{100ms, 2000ms, 2.0, false}, [](auto) {},
      [dev] { return dev->now_ns(); });
  cam->on_event([&events](const LinkEvent& e) { events.push_back(e); });
  return cam;
}

int count_state(const std::vector<LinkEvent>& events, LinkState state) {
  return static_cast<int>(std::count_if(events.begin(), events.end(),
                                        [&](const LinkEvent& e) { return e.state == state; }));
}

TEST(ReconnectingCamera, AStallIsReportedOnceRestartedAndItsRecoveryReported) {
  auto dev = std::make_shared<FakeV4l2Device>(FakeDeviceSpec{});
  dev->go_silent(3, -1, 2);  // silent after 3 frames, until the stream was restarted twice
  std::vector<LinkEvent> events;
  auto cam = stalling_camera(dev, CaptureSettings{}, events);
  std::vector<std::int64_t> indices;
  bool stalled_seen = false;
  for (int i = 0; i < 50 && indices.size() < 6; ++i) {
    if (auto f = cam->grab())
      indices.push_back(f->index);
    else
      stalled_seen = stalled_seen || cam->state() == LinkState::Stalled;
  }
  // Frame indices keep counting over the silence; nothing is made up for it.
  ASSERT_EQ(indices, (std::vector<std::int64_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_TRUE(stalled_seen);
  EXPECT_EQ(cam->stall_timeout_ms(), 1000);  // 60 fps: max(1 s, 10 periods)
  EXPECT_EQ(cam->stall_restarts(), 2);
  EXPECT_EQ(cam->reconnects(), 0);  // a restart is no reconnection after a loss
  EXPECT_EQ(dev->stream_starts(), 3);
  EXPECT_EQ(cam->state(), LinkState::Streaming);
  // Streaming (open), Stalled once (not once per restart), Streaming with the first frame
  // back: the reopened streams before it are not reported as a recovery.
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].state, LinkState::Streaming);
  EXPECT_EQ(events[1].state, LinkState::Stalled);
  EXPECT_EQ(events[1].message,
            "/dev/video0: stalled: no frame for 1.0 s (the camera is open but sends nothing), "
            "restarting the stream");
  EXPECT_EQ(events[2].state, LinkState::Streaming);
  EXPECT_EQ(events[2].message, "/dev/video0: frames again after 2.0 s without (2 stream restarts)");
}

TEST(ReconnectingCamera, ASilenceThatEndsByItselfIsRecoveredWithoutMoreRestarts) {
  auto dev = std::make_shared<FakeV4l2Device>(FakeDeviceSpec{});
  dev->go_silent(2, 1500, -1);  // 1.5 s without frames, whatever the tracker does
  std::vector<LinkEvent> events;
  auto cam = stalling_camera(dev, CaptureSettings{}, events);
  std::vector<std::int64_t> indices;
  for (int i = 0; i < 50 && indices.size() < 4; ++i)
    if (auto f = cam->grab()) indices.push_back(f->index);
  ASSERT_EQ(indices, (std::vector<std::int64_t>{0, 1, 2, 3}));
  EXPECT_EQ(cam->stall_restarts(), 1);
  ASSERT_EQ(count_state(events, LinkState::Stalled), 1);
  EXPECT_EQ(events.back().message,
            "/dev/video0: frames again after 1.5 s without (1 stream restart)");
}

TEST(ReconnectingCamera, ACameraSilentForGoodIsRestartedEveryStallTimeoutAndReportedOnce) {
  auto dev = std::make_shared<FakeV4l2Device>(FakeDeviceSpec{});
  dev->go_silent(3);
  std::vector<LinkEvent> events;
  auto cam = stalling_camera(dev, CaptureSettings{}, events);
  int frames = 0;
  const std::int64_t start = dev->now_ns();
  int grabs = 0;
  // 10 s of the fake's clock (bounded in grabs too); a grab's poll may end past it.
  while (dev->now_ns() - start < 10'000'000'000 && ++grabs < 1000)
    if (cam->grab()) ++frames;
  EXPECT_EQ(frames, 3);
  EXPECT_EQ(cam->state(), LinkState::Stalled);
  // The last frame came at 0.05 s: restarts at 1.05, 2.05, ... 10.05 s.
  EXPECT_EQ(cam->stall_restarts(), 10);
  EXPECT_EQ(count_state(events, LinkState::Stalled), 1);
  EXPECT_EQ(events.back().state, LinkState::Stalled);
  EXPECT_EQ(dev->open_descriptors(), cam->camera().is_open() ? 1 : 0);
}

TEST(ReconnectingCamera, TheStallTimeoutFollowsTheFrameRateOrTheSetting) {
  CaptureSettings s;
  EXPECT_EQ(effective_stall_timeout_ms(s, 60), 1000);  // 10 periods = 167 ms: the 1 s floor
  EXPECT_EQ(effective_stall_timeout_ms(s, 5), 2000);   // 10 periods
  s.fps = 4;
  EXPECT_EQ(effective_stall_timeout_ms(s, 0), 2500);  // no rate from the driver: the asked one
  s.stall_timeout_ms = 250;
  EXPECT_EQ(effective_stall_timeout_ms(s, 60), 250);

  // Through the camera: a driver that reports no frame interval, 4 fps asked.
  FakeDeviceSpec spec;
  spec.timeperframe = false;
  auto dev = std::make_shared<FakeV4l2Device>(spec);
  dev->go_silent(1);
  CaptureSettings slow;
  slow.fps = 4;
  std::vector<LinkEvent> events;
  auto cam = stalling_camera(dev, slow, events);
  for (int i = 0; i < 20 && count_state(events, LinkState::Stalled) == 0; ++i) cam->grab();
  EXPECT_EQ(cam->stall_timeout_ms(), 2500);
  ASSERT_EQ(count_state(events, LinkState::Stalled), 1);
  EXPECT_NE(events.back().message.find("no frame for 2.5 s"), std::string::npos)
      << events.back().message;
}

TEST(ReconnectingCamera, ACameraSendingOnlyCorruptFramesIsStalledToo) {
  auto dev = std::make_shared<FakeV4l2Device>(FakeDeviceSpec{});
  std::vector<LinkEvent> events;
  auto cam = stalling_camera(dev, CaptureSettings{}, events);
  ASSERT_TRUE(cam->grab());
  dev->corrupt_every_frame(true);
  for (int i = 0; i < 200 && count_state(events, LinkState::Stalled) == 0; ++i)
    EXPECT_FALSE(cam->grab());
  ASSERT_EQ(count_state(events, LinkState::Stalled), 1);
  // 1 s of error-flagged buffers dropped, then the stall (the fake's period is 16.666 ms: the
  // 61st crosses 1 s).
  EXPECT_NE(events.back().message.find("sends 61 corrupt frames only"), std::string::npos)
      << events.back().message;
  dev->corrupt_every_frame(false);
  std::optional<Frame> f;
  for (int i = 0; i < 5 && !f; ++i) f = cam->grab();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->index, 1);
  EXPECT_EQ(events.back().state, LinkState::Streaming);
}

}  // namespace
}  // namespace vg::capture
