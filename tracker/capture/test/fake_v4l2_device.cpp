#include "fake_v4l2_device.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

#include <opencv2/imgcodecs.hpp>

#include "vg/core/clock.hpp"

namespace vg::capture::testing {
namespace {
constexpr std::size_t kBufferStride = 1 << 22;  // mmap offset of buffer i = i * stride
}

FakeV4l2Device::FakeV4l2Device(FakeDeviceSpec spec) : spec_(std::move(spec)) {
  fmt_.width = 640;
  fmt_.height = 480;
  fmt_.pixelformat = spec_.offered.empty() ? 0 : spec_.offered.front();
  fmt_.bytesperline = 2 * fmt_.width;
}

int FakeV4l2Device::fail(int err) {
  errno = err;
  return -1;
}

cv::Mat FakeV4l2Device::scene(std::int64_t n) const {
  if (spec_.image.rows == static_cast<int>(fmt_.height) &&
      spec_.image.cols == static_cast<int>(fmt_.width) && spec_.image.type() == CV_8UC1)
    return spec_.image;
  cv::Mat img(static_cast<int>(fmt_.height), static_cast<int>(fmt_.width), CV_8UC1);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x)
      img.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>((x / 8 + y / 8 + n * 16) % 200 + 20);
  return img;
}

std::int64_t FakeV4l2Device::now_ns() const {
  return spec_.real_time ? monotonic_now_ns() : virtual_ns_;
}

void FakeV4l2Device::go_silent(int after_frames, std::int64_t for_ms, int restarts) {
  silent_after_ = after_frames;
  silent_for_ns_ = for_ms < 0 ? -1 : for_ms * 1'000'000;
  silent_restarts_ = restarts;
  if (after_frames == 0) start_silence();
}

void FakeV4l2Device::start_silence() {
  silent_after_ = -1;
  silent_ = true;
  silent_since_ns_ = now_ns();
  streamons_at_silence_ = streamons_;
}

void FakeV4l2Device::update_silence() {
  if (!silent_) return;
  const bool timed_out = silent_for_ns_ >= 0 && now_ns() - silent_since_ns_ >= silent_for_ns_;
  const bool restarted =
      silent_restarts_ >= 0 && streamons_ - streamons_at_silence_ >= silent_restarts_;
  if (timed_out || restarted) silent_ = false;
}

int FakeV4l2Device::open(const std::string& path, int /*flags*/) {
  if (path != spec_.path || !plugged_) return fail(ENOENT);
  ++opens_;
  const int fd = next_fd_++;
  open_fds_.insert(fd);
  return fd;
}

int FakeV4l2Device::close(int fd) {
  if (!open_fds_.erase(fd)) return fail(EBADF);
  // The kernel frees the buffers when the last descriptor closes, unplugged or not.
  streaming_ = false;
  buffers_.clear();
  bytesused_.clear();
  queued_.clear();
  return 0;
}

void FakeV4l2Device::fill(std::uint32_t index) {
  const cv::Mat img = scene(sent_);
  auto& buf = buffers_[index];
  std::size_t used = 0;
  switch (fmt_.pixelformat) {
    case V4L2_PIX_FMT_GREY:
      for (int y = 0; y < img.rows; ++y)
        std::memcpy(buf.data() + static_cast<std::size_t>(y) * fmt_.bytesperline, img.ptr(y),
                    static_cast<std::size_t>(img.cols));
      used = fmt_.sizeimage;
      break;
    case V4L2_PIX_FMT_YUYV:
      for (int y = 0; y < img.rows; ++y) {
        std::uint8_t* row = buf.data() + static_cast<std::size_t>(y) * fmt_.bytesperline;
        for (int x = 0; x < img.cols; ++x) {
          row[2 * x] = img.at<std::uint8_t>(y, x);
          row[2 * x + 1] = static_cast<std::uint8_t>(x % 2 ? 90 : 170);  // V / U: no effect on Y
        }
      }
      used = fmt_.sizeimage;
      break;
    case V4L2_PIX_FMT_MJPEG: {
      std::vector<std::uint8_t> jpeg;
      cv::imencode(".jpg", img, jpeg, {cv::IMWRITE_JPEG_QUALITY, 95});
      used = std::min(jpeg.size(), buf.size());
      std::memcpy(buf.data(), jpeg.data(), used);
      break;
    }
    default:
      break;
  }
  bytesused_[index] = static_cast<std::uint32_t>(used);
}

int FakeV4l2Device::ioctl(int fd, unsigned long request, void* arg) {
  if (!open_fds_.count(fd)) return fail(EBADF);
  if (!plugged_) return fail(ENODEV);
  switch (request) {
    case VIDIOC_QUERYCAP: {
      auto* cap = static_cast<v4l2_capability*>(arg);
      *cap = {};
      std::strncpy(reinterpret_cast<char*>(cap->driver), "fakecam", sizeof(cap->driver) - 1);
      std::strncpy(reinterpret_cast<char*>(cap->card), spec_.card.c_str(), sizeof(cap->card) - 1);
      std::strncpy(reinterpret_cast<char*>(cap->bus_info), "fake:0", sizeof(cap->bus_info) - 1);
      cap->device_caps = spec_.device_caps;
      cap->capabilities = spec_.device_caps | V4L2_CAP_DEVICE_CAPS;
      return 0;
    }
    case VIDIOC_ENUM_FMT: {
      auto* desc = static_cast<v4l2_fmtdesc*>(arg);
      if (desc->index >= spec_.offered.size()) return fail(EINVAL);
      desc->pixelformat = spec_.offered[desc->index];
      return 0;
    }
    case VIDIOC_S_FMT: {
      if (streaming_ || !buffers_.empty()) return fail(EBUSY);
      auto* f = static_cast<v4l2_format*>(arg);
      auto& pix = f->fmt.pix;
      const bool offered = std::find(spec_.offered.begin(), spec_.offered.end(), pix.pixelformat) !=
                           spec_.offered.end();
      // Like real drivers: never EINVAL, answer with what it can do instead.
      if (!offered || spec_.refused.count(pix.pixelformat)) pix.pixelformat = spec_.offered.front();
      pix.width = std::min<std::uint32_t>(pix.width, static_cast<std::uint32_t>(spec_.max_width));
      pix.height =
          std::min<std::uint32_t>(pix.height, static_cast<std::uint32_t>(spec_.max_height));
      pix.bytesperline = pix.pixelformat == V4L2_PIX_FMT_GREY   ? pix.width
                         : pix.pixelformat == V4L2_PIX_FMT_YUYV ? 2 * pix.width
                                                                : 0;
      pix.sizeimage = pix.pixelformat == V4L2_PIX_FMT_MJPEG ? pix.width * pix.height * 2
                                                            : pix.bytesperline * pix.height;
      fmt_ = pix;
      return 0;
    }
    case VIDIOC_G_PARM:
    case VIDIOC_S_PARM: {
      auto* p = static_cast<v4l2_streamparm*>(arg);
      if (!spec_.timeperframe) return fail(EINVAL);
      if (request == VIDIOC_S_PARM) {
        const auto& t = p->parm.capture.timeperframe;
        // This camera does 15, 30 or 60 fps: the nearest at or below the request.
        const double fps = t.numerator ? static_cast<double>(t.denominator) / t.numerator : 30;
        timeperframe_ = {1, fps >= 60 ? 60u : fps >= 30 ? 30u : 15u};
      }
      p->parm.capture.capability = V4L2_CAP_TIMEPERFRAME;
      p->parm.capture.timeperframe = timeperframe_;
      return 0;
    }
    case VIDIOC_QUERYCTRL: {
      auto* q = static_cast<v4l2_queryctrl*>(arg);
      if (!spec_.controls.count(q->id)) return fail(EINVAL);
      q->flags = 0;
      return 0;
    }
    case VIDIOC_S_CTRL: {
      auto* c = static_cast<v4l2_control*>(arg);
      if (!spec_.controls.count(c->id)) return fail(EINVAL);
      control_values_[c->id] = c->value;
      return 0;
    }
    case VIDIOC_REQBUFS: {
      auto* r = static_cast<v4l2_requestbuffers*>(arg);
      if (r->memory != V4L2_MEMORY_MMAP) return fail(EINVAL);
      if (r->count == 0) {
        buffers_.clear();
        bytesused_.clear();
        queued_.clear();
        return 0;
      }
      r->count = std::min<std::uint32_t>(r->count, 8);
      buffers_.assign(r->count, std::vector<std::uint8_t>(fmt_.sizeimage));
      bytesused_.assign(r->count, 0);
      return 0;
    }
    case VIDIOC_QUERYBUF: {
      auto* b = static_cast<v4l2_buffer*>(arg);
      if (b->index >= buffers_.size()) return fail(EINVAL);
      b->length = static_cast<std::uint32_t>(buffers_[b->index].size());
      b->m.offset = static_cast<std::uint32_t>(b->index * kBufferStride);
      return 0;
    }
    case VIDIOC_QBUF: {
      auto* b = static_cast<v4l2_buffer*>(arg);
      if (b->index >= buffers_.size()) return fail(EINVAL);
      queued_.push_back(b->index);
      return 0;
    }
    case VIDIOC_DQBUF: {
      auto* b = static_cast<v4l2_buffer*>(arg);
      update_silence();
      if (!streaming_ || queued_.empty() || silent_) return fail(EAGAIN);
      if (unplug_after_ >= 0 && since_plug_ >= unplug_after_) {
        plugged_ = false;
        unplug_after_ = -1;
        since_plug_ = 0;
        return fail(ENODEV);
      }
      const std::uint32_t index = queued_.front();
      queued_.pop_front();
      fill(index);
      b->index = index;
      b->bytesused = bytesused_[index];
      b->flags = spec_.timestamp_flags;
      if (corrupt_next_ || corrupt_all_) {
        b->flags |= V4L2_BUF_FLAG_ERROR;
        corrupt_next_ = false;
      }
      if (!spec_.real_time) virtual_ns_ += spec_.frame_period_ns;
      last_frame_ns_ = now_ns();
      const std::int64_t ns = spec_.real_time ? last_frame_ns_ : stamp_ns(sent_);
      b->timestamp.tv_sec = static_cast<time_t>(ns / 1'000'000'000);
      b->timestamp.tv_usec = static_cast<suseconds_t>((ns % 1'000'000'000) / 1000);
      b->sequence = static_cast<std::uint32_t>(sent_);
      ++sent_;
      ++since_plug_;
      if (silent_after_ > 0 && --silent_after_ == 0) start_silence();
      return 0;
    }
    case VIDIOC_STREAMON:
      if (buffers_.empty()) return fail(EINVAL);
      streaming_ = true;
      ++streamons_;
      return 0;
    case VIDIOC_STREAMOFF:
      streaming_ = false;
      queued_.clear();
      return 0;
    default:
      return fail(ENOTTY);
  }
}

void* FakeV4l2Device::mmap(std::size_t length, int /*prot*/, int /*flags*/, int fd, off_t offset) {
  if (!open_fds_.count(fd) || !plugged_) {
    errno = ENODEV;
    return MAP_FAILED;
  }
  const auto index = static_cast<std::size_t>(offset) / kBufferStride;
  if (index >= buffers_.size() || length != buffers_[index].size()) {
    errno = EINVAL;
    return MAP_FAILED;
  }
  ++mapped_;
  return buffers_[index].data();
}

int FakeV4l2Device::munmap(void* /*addr*/, std::size_t /*length*/) {
  if (mapped_ == 0) return fail(EINVAL);
  --mapped_;
  return 0;
}

int FakeV4l2Device::poll(int fd, int timeout_ms) {
  if (!open_fds_.count(fd)) return fail(EBADF);
  if (!plugged_) return fail(ENODEV);
  update_silence();
  const bool ready = streaming_ && !queued_.empty() && !silent_;
  if (!spec_.real_time) {
    if (ready) return 1;
    // Waits out the timeout, or until a silence that ends by time ends within it.
    const std::int64_t timeout_end =
        virtual_ns_ + static_cast<std::int64_t>(timeout_ms) * 1'000'000;
    const std::int64_t silence_end =
        silent_ && silent_for_ns_ >= 0 ? silent_since_ns_ + silent_for_ns_ : timeout_end;
    virtual_ns_ = std::min(timeout_end, std::max(virtual_ns_, silence_end));
    update_silence();
    return streaming_ && !queued_.empty() && !silent_ ? 1 : 0;
  }
  if (!ready) {
    // Like poll(2) timing out, in slices so that the end of a silence is seen (a caller
    // polls again after 0).
    std::this_thread::sleep_for(std::chrono::milliseconds(std::clamp(timeout_ms, 0, 10)));
    return 0;
  }
  const std::int64_t due = last_frame_ns_ + spec_.frame_period_ns;
  const std::int64_t wait = due - monotonic_now_ns();
  if (wait > 0) std::this_thread::sleep_for(std::chrono::nanoseconds(wait));
  return 1;
}

}  // namespace vg::capture::testing
