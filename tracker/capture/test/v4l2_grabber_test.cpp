#include "vg/capture/v4l2_grabber.hpp"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <functional>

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

// grabber -> queue -> a Collect of `limit` frames, started.
struct CaptureGraph {
  graph::NodeManager manager;
  V4l2Grabber* grabber{nullptr};
  Collect* sink{nullptr};

  CaptureGraph(std::shared_ptr<DeviceIo> io, std::size_t limit,
               const std::function<void(V4l2Grabber&)>& before_start = {},
               CaptureSettings settings = {}) {
    grabber = &manager.make<V4l2Grabber>(std::move(io), std::move(settings),
                                         BackoffPolicy{1ms, 4ms, 2.0});
    if (before_start) before_start(*grabber);
    auto& queue = manager.make<graph::QueueBuffer<Frame>>("frames");
    sink = &manager.make<Collect>(manager, limit);
    graph::connect(grabber->output, queue);
    graph::connect(queue, sink->input);
    manager.start();
  }
};

TEST(V4l2Grabber, RunsInAGraphAndSurvivesAnUnplug) {
  auto dev = std::make_shared<testing::FakeV4l2Device>(testing::FakeDeviceSpec{});
  dev->unplug_after(5);
  std::vector<LinkState> states;
  std::mutex m;
  CaptureGraph g(dev, 12, [&](V4l2Grabber& grabber) {
    grabber.on_link_event([&](const LinkEvent& e) {
      std::lock_guard l(m);
      states.push_back(e.state);
      if (e.state == LinkState::Lost) dev->replug();  // comes back on the first retry
    });
  });
  V4l2Grabber& grabber = *g.grabber;
  Collect& sink = *g.sink;
  const auto result = g.manager.wait_for(5s);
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

// What the real system calls give when a camera's descriptor goes bad (no camera here: real
// kernel descriptors that are not cameras). system_device_io() turns poll's POLLNVAL / POLLHUP
// / POLLERR into -1 with ENODEV, which the capture code treats as "disconnected".
TEST(SystemDeviceIo, ABadOrHungUpDescriptorPollsAsDisconnected) {
  auto io = system_device_io();
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ::close(fds[1]);  // writer gone: POLLHUP
  errno = 0;
  EXPECT_EQ(io->poll(fds[0], 100), -1);
  EXPECT_EQ(errno, ENODEV);
  ::close(fds[0]);  // now a closed descriptor: POLLNVAL
  errno = 0;
  EXPECT_EQ(io->poll(fds[0], 100), -1);
  EXPECT_EQ(errno, ENODEV);
  // A regular file is no camera: the V4L2 ioctls fail with ENOTTY.
  const int file = ::open("/proc/self/stat", O_RDONLY);
  ASSERT_GE(file, 0);
  v4l2_buffer buf{};
  EXPECT_EQ(io->ioctl(file, VIDIOC_DQBUF, &buf), -1);
  EXPECT_EQ(errno, ENOTTY);
  ::close(file);
}

// The FAKE camera (test only) until `good_frames` frames have been dequeued; then its
// descriptor "goes bad": `failing` (poll or VIDIOC_DQBUF) fails with `err`, and reopening the
// device fails with ENOENT (it does not come back).
class DescriptorGoesBad final : public DeviceIo {
 public:
  enum class Failing { Poll, Dequeue };
  DescriptorGoesBad(int good_frames, Failing failing, int err)
      : dev_(std::make_shared<testing::FakeV4l2Device>(testing::FakeDeviceSpec{})),
        good_frames_(good_frames),
        failing_(failing),
        err_(err) {}

  int open(const std::string& path, int flags) override {
    if (bad()) return fail(ENOENT);
    return dev_->open(path, flags);
  }
  int close(int fd) override { return dev_->close(fd); }
  int ioctl(int fd, unsigned long request, void* arg) override {
    if (request == VIDIOC_DQBUF) {
      if (bad() && failing_ == Failing::Dequeue) return fail(err_);
      const int r = dev_->ioctl(fd, request, arg);
      if (r == 0) ++dequeued_;
      return r;
    }
    return dev_->ioctl(fd, request, arg);
  }
  void* mmap(std::size_t length, int prot, int flags, int fd, off_t offset) override {
    return dev_->mmap(length, prot, flags, fd, offset);
  }
  int munmap(void* addr, std::size_t length) override { return dev_->munmap(addr, length); }
  int poll(int fd, int timeout_ms) override {
    if (bad() && failing_ == Failing::Poll) return fail(err_);
    return dev_->poll(fd, timeout_ms);
  }

 private:
  bool bad() const { return dequeued_ >= good_frames_; }

 public:
  int dequeued() const { return dequeued_; }

 private:
  static int fail(int err) {
    errno = err;
    return -1;
  }
  std::shared_ptr<testing::FakeV4l2Device> dev_;
  int good_frames_;
  Failing failing_;
  int err_;
  std::atomic<int> dequeued_{0};
};

TEST(V4l2Grabber, ADescriptorThatGoesBadStopsTheGraphNamingTheDevice) {
  // EBADF is no unplug: retrying cannot help, so the graph fails with the device's error
  // (vg-tracker: exit 1 with that line) instead of spinning.
  const auto io =
      std::make_shared<DescriptorGoesBad>(3, DescriptorGoesBad::Failing::Dequeue, EBADF);
  CaptureGraph g(io, 100);
  const auto result = g.manager.wait_for(5s);
  ASSERT_TRUE(result) << "graph did not stop";
  EXPECT_EQ(result->outcome, graph::GraphOutcome::Failed);
  EXPECT_NE(result->message.find("/dev/video0: VIDIOC_DQBUF failed: Bad file descriptor"),
            std::string::npos)
      << result->message;
  // The three good frames were read, and all three reach the sink: a failing source lets the
  // graph drain what it queued before it stops (NodeManager, docs/graph.md).
  EXPECT_EQ(io->dequeued(), 3);
  EXPECT_EQ(g.sink->indices, (std::vector<std::int64_t>{0, 1, 2}));
}

TEST(V4l2Grabber, ACameraThatVanishesIsRetriedAndStopsPromptly) {
  // Poll fails as after an unplug (POLLERR / POLLHUP -> ENODEV) and the device file is gone:
  // the grabber reports the loss, retries with back-off, and a stop request ends it at once.
  std::atomic<int> losses{0};
  std::mutex m;
  std::string last_message;
  CaptureGraph g(std::make_shared<DescriptorGoesBad>(3, DescriptorGoesBad::Failing::Poll, ENODEV),
                 100, [&](V4l2Grabber& grabber) {
                   grabber.on_link_event([&](const LinkEvent& e) {
                     if (e.state != LinkState::Lost) return;
                     std::lock_guard l(m);
                     last_message = e.message;
                     ++losses;
                   });
                 });
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (losses < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(1ms);
  EXPECT_GE(losses.load(), 3) << "the loss was not reported, or not retried";
  g.manager.request_stop();
  const auto result = g.manager.wait_for(5s);
  ASSERT_TRUE(result) << "graph did not stop";
  EXPECT_EQ(result->outcome, graph::GraphOutcome::Stopped) << result->message;
  EXPECT_EQ(g.sink->indices.size(), 3u);
  std::lock_guard l(m);
  EXPECT_NE(last_message.find("/dev/video0"), std::string::npos) << last_message;
}

// The FAKE camera (test only) in real time (its polls sleep, frames come at its period), going
// silent; a 100 ms stall timeout keeps these short.
CaptureSettings short_stall() {
  CaptureSettings s;
  s.stall_timeout_ms = 100;
  return s;
}

std::shared_ptr<testing::FakeV4l2Device> real_time_camera() {
  testing::FakeDeviceSpec spec;
  spec.real_time = true;
  spec.frame_period_ns = 5'000'000;
  return std::make_shared<testing::FakeV4l2Device>(spec);
}

// Link events as the tracker's listener sees them (on the grabber's thread).
struct EventLog {
  std::mutex m;
  std::vector<LinkEvent> events;
  void add(const LinkEvent& e) {
    std::lock_guard l(m);
    events.push_back(e);
  }
  int count(LinkState s) {
    std::lock_guard l(m);
    return static_cast<int>(std::count_if(events.begin(), events.end(),
                                          [&](const LinkEvent& e) { return e.state == s; }));
  }
};

TEST(V4l2Grabber, ACameraThatGoesSilentIsReportedRestartedAndResumes) {
  auto dev = real_time_camera();
  dev->go_silent(5, -1, 1);  // a driver hang that a stream restart cures
  EventLog log;
  CaptureGraph g(
      dev, 12,
      [&](V4l2Grabber& grabber) { grabber.on_link_event([&](const LinkEvent& e) { log.add(e); }); },
      short_stall());
  const auto result = g.manager.wait_for(5s);
  ASSERT_TRUE(result) << "graph did not stop";
  EXPECT_TRUE(result->ok()) << result->message;
  ASSERT_EQ(g.sink->indices.size(), 12u);
  for (std::size_t i = 0; i < g.sink->indices.size(); ++i)
    EXPECT_EQ(g.sink->indices[i], static_cast<std::int64_t>(i));  // counting on, none made up
  EXPECT_EQ(dev->stream_starts(), 2);
  EXPECT_EQ(log.count(LinkState::Stalled), 1);
  std::lock_guard l(log.m);
  ASSERT_FALSE(log.events.empty());
  EXPECT_EQ(log.events.back().state, LinkState::Streaming);
  EXPECT_NE(log.events.back().message.find("frames again after"), std::string::npos)
      << log.events.back().message;
}

TEST(V4l2Grabber, ACameraSilentFromTheStartIsReportedAndStopsPromptly) {
  // Opens, streams, never sends a frame. Before: the grabber's constructor waited for the
  // first frame for ever. Now it gives up after the stall timeout, and the stall reaches a
  // listener set afterwards (the tracker sets it once the source is open).
  auto dev = real_time_camera();
  dev->go_silent(0);
  EventLog log;
  const auto opened = std::chrono::steady_clock::now();
  CaptureGraph g(
      dev, 100,
      [&](V4l2Grabber& grabber) {
        EXPECT_LT(std::chrono::steady_clock::now() - opened, 2s);
        grabber.on_link_event([&](const LinkEvent& e) { log.add(e); });
      },
      short_stall());
  EXPECT_EQ(log.count(LinkState::Stalled), 1);
  const auto deadline = std::chrono::steady_clock::now() + 3s;
  while (dev->stream_starts() < 4 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(5ms);
  EXPECT_GE(dev->stream_starts(), 4) << "the stream is not restarted while silent";
  const auto stop_asked = std::chrono::steady_clock::now();
  g.manager.request_stop();
  const auto result = g.manager.wait_for(5s);
  ASSERT_TRUE(result) << "graph did not stop";
  EXPECT_EQ(result->outcome, graph::GraphOutcome::Stopped) << result->message;
  EXPECT_LT(std::chrono::steady_clock::now() - stop_asked, 1s);
  EXPECT_TRUE(g.sink->indices.empty());
  EXPECT_EQ(log.count(LinkState::Stalled), 1);  // reported once, not per restart
  EXPECT_EQ(log.count(LinkState::Streaming), 0);
}

}  // namespace
}  // namespace vg::capture
