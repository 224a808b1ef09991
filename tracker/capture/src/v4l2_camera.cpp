#include "vg/capture/v4l2_camera.hpp"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sstream>

#include "vg/core/clock.hpp"

namespace vg::capture {
namespace {

std::string offered_text(const std::vector<std::uint32_t>& offered) {
  std::string s;
  for (auto code : offered) s += (s.empty() ? "" : " ") + fourcc_text(code);
  return s.empty() ? "none" : s;
}

std::string requested_text(const std::vector<PixelFormat>& formats) {
  std::string s;
  for (auto f : formats) s += (s.empty() ? "" : "/") + fourcc_text(fourcc(f));
  return s;
}

}  // namespace

V4l2Camera::V4l2Camera(std::shared_ptr<DeviceIo> io, CaptureSettings settings)
    : io_(std::move(io)), settings_(std::move(settings)) {}

V4l2Camera::~V4l2Camera() { close(); }

int V4l2Camera::xioctl(unsigned long request, void* arg, const char* what) {
  const int r = io_->ioctl(fd_, request, arg);
  if (r == -1) throw errno_error(settings_.device, what, errno);
  return r;
}

void V4l2Camera::open() {
  if (is_open()) return;
  if (settings_.formats.empty())
    throw CaptureError(CaptureErrorKind::FormatRefused,
                       settings_.device + ": no pixel format requested");
  fd_ = io_->open(settings_.device, O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw errno_error(settings_.device, "open", errno);
  try {
    check_capabilities();
    negotiate_format();
    negotiate_rate();
    controls_ = apply_manual_controls(*io_, fd_, settings_);
    start_streaming();
  } catch (...) {
    close();
    throw;
  }
}

void V4l2Camera::check_capabilities() {
  v4l2_capability cap{};
  xioctl(VIDIOC_QUERYCAP, &cap, "VIDIOC_QUERYCAP");
  const std::uint32_t caps =
      (cap.capabilities & V4L2_CAP_DEVICE_CAPS) ? cap.device_caps : cap.capabilities;
  format_.card = reinterpret_cast<const char*>(cap.card);
  format_.driver = reinterpret_cast<const char*>(cap.driver);
  if (!(caps & V4L2_CAP_VIDEO_CAPTURE))
    throw CaptureError(CaptureErrorKind::NotSupported,
                       settings_.device + " (" + format_.card + ") is not a video capture device");
  if (!(caps & V4L2_CAP_STREAMING))
    throw CaptureError(CaptureErrorKind::NotSupported,
                       settings_.device + " (" + format_.card + ") does not support streaming I/O");
}

void V4l2Camera::negotiate_format() {
  format_.offered.clear();
  for (std::uint32_t i = 0;; ++i) {
    v4l2_fmtdesc desc{};
    desc.index = i;
    desc.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if (io_->ioctl(fd_, VIDIOC_ENUM_FMT, &desc) == -1) {
      if (errno == EINVAL) break;
      throw errno_error(settings_.device, "VIDIOC_ENUM_FMT", errno);
    }
    format_.offered.push_back(desc.pixelformat);
  }
  std::string refusals;
  for (PixelFormat wanted : settings_.formats) {
    const std::uint32_t code = fourcc(wanted);
    if (std::find(format_.offered.begin(), format_.offered.end(), code) == format_.offered.end())
      continue;
    v4l2_format fmt{};
    fmt.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    fmt.fmt.pix.width = static_cast<std::uint32_t>(settings_.width);
    fmt.fmt.pix.height = static_cast<std::uint32_t>(settings_.height);
    fmt.fmt.pix.pixelformat = code;
    fmt.fmt.pix.field = V4L2_FIELD_NONE;
    if (io_->ioctl(fd_, VIDIOC_S_FMT, &fmt) == -1) {
      if (errno == EINVAL || errno == EBUSY) {
        refusals += " " + fourcc_text(code) + ": " + std::strerror(errno) + ";";
        continue;
      }
      throw errno_error(settings_.device, "VIDIOC_S_FMT", errno);
    }
    // A driver answers S_FMT with the nearest format it can do, which may not be ours.
    if (fmt.fmt.pix.pixelformat != code) {
      refusals +=
          " " + fourcc_text(code) + ": driver chose " + fourcc_text(fmt.fmt.pix.pixelformat) + ";";
      continue;
    }
    format_.format = wanted;
    format_.width = static_cast<int>(fmt.fmt.pix.width);
    format_.height = static_cast<int>(fmt.fmt.pix.height);
    format_.stride = static_cast<int>(fmt.fmt.pix.bytesperline);
    if (format_.width <= 0 || format_.height <= 0)
      throw CaptureError(CaptureErrorKind::FormatRefused,
                         settings_.device + ": driver returned an empty frame size");
    return;
  }
  std::ostringstream msg;
  msg << settings_.device << ": refuses the pixel format (asked "
      << requested_text(settings_.formats) << ' ' << settings_.width << 'x' << settings_.height
      << ", device offers " << offered_text(format_.offered) << ")";
  if (!refusals.empty()) msg << ":" << refusals.substr(0, refusals.size() - 1);
  throw CaptureError(CaptureErrorKind::FormatRefused, msg.str());
}

void V4l2Camera::negotiate_rate() {
  format_.fps = 0;
  v4l2_streamparm parm{};
  parm.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (io_->ioctl(fd_, VIDIOC_G_PARM, &parm) == -1) return;  // rate not settable: driver's own
  if ((parm.parm.capture.capability & V4L2_CAP_TIMEPERFRAME) && settings_.fps > 0) {
    parm.parm.capture.timeperframe.numerator = 1000;
    parm.parm.capture.timeperframe.denominator =
        static_cast<std::uint32_t>(settings_.fps * 1000.0 + 0.5);
    if (io_->ioctl(fd_, VIDIOC_S_PARM, &parm) == -1) {
      if (errno == ENODEV) throw errno_error(settings_.device, "VIDIOC_S_PARM", errno);
      return;
    }
  }
  const auto& tpf = parm.parm.capture.timeperframe;
  if (tpf.numerator > 0) format_.fps = static_cast<double>(tpf.denominator) / tpf.numerator;
}

void V4l2Camera::start_streaming() {
  v4l2_requestbuffers req{};
  req.count = static_cast<std::uint32_t>(std::max(2, settings_.buffers));
  req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  req.memory = V4L2_MEMORY_MMAP;
  xioctl(VIDIOC_REQBUFS, &req, "VIDIOC_REQBUFS");
  if (req.count < 2)
    throw CaptureError(CaptureErrorKind::Io,
                       settings_.device + ": driver granted fewer than 2 streaming buffers");
  buffers_.clear();
  for (std::uint32_t i = 0; i < req.count; ++i) {
    v4l2_buffer buf{};
    buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buf.memory = V4L2_MEMORY_MMAP;
    buf.index = i;
    xioctl(VIDIOC_QUERYBUF, &buf, "VIDIOC_QUERYBUF");
    void* start = io_->mmap(buf.length, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, buf.m.offset);
    if (start == MAP_FAILED) throw errno_error(settings_.device, "mmap", errno);
    buffers_.push_back({start, buf.length});
  }
  for (std::uint32_t i = 0; i < req.count; ++i) {
    v4l2_buffer buf{};
    buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buf.memory = V4L2_MEMORY_MMAP;
    buf.index = i;
    xioctl(VIDIOC_QBUF, &buf, "VIDIOC_QBUF");
  }
  int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  xioctl(VIDIOC_STREAMON, &type, "VIDIOC_STREAMON");
  streaming_ = true;
}

void V4l2Camera::close() noexcept {
  if (fd_ < 0) return;
  // Errors are ignored here: after an unplug every call fails with ENODEV, and the kernel
  // releases what is left when the descriptor closes.
  if (streaming_) {
    int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    io_->ioctl(fd_, VIDIOC_STREAMOFF, &type);
    streaming_ = false;
  }
  for (auto& b : buffers_) io_->munmap(b.start, b.length);
  if (!buffers_.empty()) {
    v4l2_requestbuffers req{};
    req.count = 0;
    req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    req.memory = V4L2_MEMORY_MMAP;
    io_->ioctl(fd_, VIDIOC_REQBUFS, &req);
  }
  buffers_.clear();
  io_->close(fd_);
  fd_ = -1;
}

std::optional<Frame> V4l2Camera::grab(int timeout_ms) {
  if (!is_open())
    throw CaptureError(CaptureErrorKind::Io, settings_.device + ": grab on a closed camera");
  const int ready = io_->poll(fd_, timeout_ms);
  if (ready == -1) throw errno_error(settings_.device, "poll", errno);
  if (ready == 0) return std::nullopt;

  v4l2_buffer buf{};
  buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  buf.memory = V4L2_MEMORY_MMAP;
  if (io_->ioctl(fd_, VIDIOC_DQBUF, &buf) == -1) {
    if (errno == EAGAIN) return std::nullopt;
    throw errno_error(settings_.device, "VIDIOC_DQBUF", errno);
  }
  const Nanos dequeued_ns = monotonic_now_ns();
  std::optional<Frame> frame;
  if (buf.index < buffers_.size() && !(buf.flags & V4L2_BUF_FLAG_ERROR)) {
    const auto& mapped = buffers_[buf.index];
    const std::size_t bytes = std::min<std::size_t>(buf.bytesused, mapped.length);
    cv::Mat grey = to_grey(format_.format, static_cast<const std::uint8_t*>(mapped.start), bytes,
                           format_.width, format_.height, format_.stride);
    if (!grey.empty()) {
      Frame f;
      f.image = std::move(grey);
      f.index = next_index_++;
      f.source = "v4l2:" + settings_.device;
      // The driver stamps the buffer when its first byte arrives; only a monotonic stamp is on
      // our clock (docs/design.md 4). Others (unknown, copied) get the dequeue time.
      if ((buf.flags & V4L2_BUF_FLAG_TIMESTAMP_MASK) == V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC) {
        f.capture_ns = static_cast<Nanos>(buf.timestamp.tv_sec) * 1'000'000'000 +
                       static_cast<Nanos>(buf.timestamp.tv_usec) * 1000;
      } else {
        f.capture_ns = dequeued_ns;
        ++counters_.host_stamped;
      }
      ++counters_.frames;
      frame = std::move(f);
    } else {
      ++counters_.corrupt;
    }
  } else {
    ++counters_.corrupt;
  }
  xioctl(VIDIOC_QBUF, &buf, "VIDIOC_QBUF");
  return frame;
}

}  // namespace vg::capture
