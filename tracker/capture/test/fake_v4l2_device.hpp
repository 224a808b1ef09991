#pragma once
// A FAKE V4L2 device for tests: these machines have no camera. It answers the ioctls the
// capture code uses the way a UVC webcam driver does (format negotiation, frame intervals,
// controls, mmap streaming with monotonic buffer stamps), can be unplugged and replugged, and
// can go silent (open and streaming, but no frame). It keeps its own clock (now_ns()): a
// virtual one by default (a frame dequeued advances it by the frame period, a poll that finds
// nothing by its timeout, so nothing waits), or the real monotonic clock with
// FakeDeviceSpec::real_time (polls then sleep and frames come at the frame period).
// Single-threaded: the test sets it up, then only the capturing thread uses it (stream_starts()
// may be read from another thread).
#include <linux/videodev2.h>

#include <atomic>
#include <cstdint>
#include <deque>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vg/capture/device_io.hpp"

namespace vg::capture::testing {

struct FakeDeviceSpec {
  std::string path{"/dev/video0"};
  std::string card{"Fake UVC Camera"};
  std::uint32_t device_caps{V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_STREAMING};
  std::vector<std::uint32_t> offered{V4L2_PIX_FMT_YUYV, V4L2_PIX_FMT_MJPEG};
  // Offered but answered with the first offered format instead (a driver "refusing" it).
  std::set<std::uint32_t> refused;
  int max_width{1280};
  int max_height{720};
  bool timeperframe{true};
  std::uint32_t timestamp_flags{V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC};
  std::set<std::uint32_t> controls{V4L2_CID_EXPOSURE_AUTO, V4L2_CID_EXPOSURE_ABSOLUTE,
                                   V4L2_CID_AUTO_WHITE_BALANCE, V4L2_CID_GAIN,
                                   V4L2_CID_WHITE_BALANCE_TEMPERATURE};
  std::int64_t first_stamp_ns{5'000'000'000};
  std::int64_t frame_period_ns{16'666'000};
  // Real time: poll sleeps (its timeout, in slices of at most 10 ms, when nothing comes; until
  // the next frame is due otherwise) and buffers carry the real dequeue time as stamp.
  bool real_time{false};
  // When set (CV_8UC1 of the negotiated size): what every frame shows, instead of the
  // moving test pattern of scene(n).
  cv::Mat image;
};

class FakeV4l2Device final : public DeviceIo {
 public:
  explicit FakeV4l2Device(FakeDeviceSpec spec);

  // The image the fake camera sees for frame n (before encoding): what a converted frame
  // must equal (YUYV exactly, MJPEG within JPEG loss).
  cv::Mat scene(std::int64_t n) const;
  std::int64_t stamp_ns(std::int64_t n) const {
    return spec_.first_stamp_ns + n * spec_.frame_period_ns;
  }

  void unplug() { plugged_ = false; }
  void replug() { plugged_ = true; }
  // Unplug on its own once this many frames have been dequeued since the last (re)plug.
  void unplug_after(int frames) { unplug_after_ = frames; }
  void mark_next_frame_corrupt() { corrupt_next_ = true; }
  // Goes silent after `after_frames` more frames are dequeued: still open and streaming, but
  // no buffer is filled (poll times out). Silent until `for_ms` of the fake's clock have passed
  // (-1: no end by time) or the stream was started `restarts` more times (-1: a restart does
  // not help); with both -1, silent for good.
  void go_silent(int after_frames, std::int64_t for_ms = -1, int restarts = -1);
  // Every buffer from now on carries the error flag (a camera sending only broken frames).
  void corrupt_every_frame(bool on) { corrupt_all_ = on; }
  bool silent() const { return silent_; }
  std::int64_t now_ns() const;
  int stream_starts() const { return streamons_; }

  const std::map<std::uint32_t, int>& control_values() const { return control_values_; }
  int open_count() const { return opens_; }
  int open_descriptors() const { return static_cast<int>(open_fds_.size()); }
  std::size_t mapped_buffers() const { return mapped_; }
  bool streaming() const { return streaming_; }
  std::uint32_t current_fourcc() const { return fmt_.pixelformat; }
  std::int64_t frames_sent() const { return sent_; }

  int open(const std::string& path, int flags) override;
  int close(int fd) override;
  int ioctl(int fd, unsigned long request, void* arg) override;
  void* mmap(std::size_t length, int prot, int flags, int fd, off_t offset) override;
  int munmap(void* addr, std::size_t length) override;
  int poll(int fd, int timeout_ms) override;

 private:
  int fail(int err);
  void fill(std::uint32_t index);
  void start_silence();
  void update_silence();

  FakeDeviceSpec spec_;
  bool plugged_{true};
  int unplug_after_{-1};
  int since_plug_{0};
  bool corrupt_next_{false};
  int next_fd_{100};
  std::set<int> open_fds_;
  int opens_{0};
  v4l2_pix_format fmt_{};
  v4l2_fract timeperframe_{1, 30};
  std::map<std::uint32_t, int> control_values_;
  std::vector<std::vector<std::uint8_t>> buffers_;
  std::vector<std::uint32_t> bytesused_;
  std::deque<std::uint32_t> queued_;
  std::size_t mapped_{0};
  bool streaming_{false};
  std::int64_t sent_{0};
  bool corrupt_all_{false};
  // Silence: counting down, then silent since silent_since_ns_ until its end.
  int silent_after_{-1};
  std::int64_t silent_for_ns_{-1};
  int silent_restarts_{-1};
  bool silent_{false};
  std::int64_t silent_since_ns_{0};
  std::atomic<int> streamons_{0};  // read by a test while a grabber thread streams
  int streamons_at_silence_{0};
  std::int64_t virtual_ns_{0};
  std::int64_t last_frame_ns_{0};  // real time: when the last buffer was dequeued
};

}  // namespace vg::capture::testing
