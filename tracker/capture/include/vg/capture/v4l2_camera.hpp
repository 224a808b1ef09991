#pragma once
// One V4L2 video capture device streaming through memory-mapped buffers. Frames come out as
// 8-bit grey with the driver's buffer timestamp as capture stamp (CLOCK_MONOTONIC ns).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vg/capture/camera_controls.hpp"
#include "vg/capture/capture_error.hpp"
#include "vg/capture/capture_settings.hpp"
#include "vg/capture/device_io.hpp"
#include "vg/core/frame.hpp"

namespace vg::capture {

// What was negotiated with the driver (it may adjust size and rate).
struct NegotiatedFormat {
  PixelFormat format{PixelFormat::Grey};
  int width{0};
  int height{0};
  int stride{0};
  double fps{0};  // 0 when the driver does not report a frame interval
  std::string card;
  std::string driver;
  std::vector<std::uint32_t> offered;  // fourccs the device lists
};

struct CaptureCounters {
  std::uint64_t frames{0};
  std::uint64_t corrupt{0};       // dropped: error flag or undecodable
  std::uint64_t host_stamped{0};  // driver stamp not monotonic: stamped on dequeue instead
};

class V4l2Camera {
 public:
  V4l2Camera(std::shared_ptr<DeviceIo> io, CaptureSettings settings);
  ~V4l2Camera();
  V4l2Camera(const V4l2Camera&) = delete;
  V4l2Camera& operator=(const V4l2Camera&) = delete;

  // Opens the device, checks its capabilities, negotiates format, size and rate, applies the
  // controls, maps the buffers and starts streaming. Throws CaptureError.
  void open();
  // Stops streaming and releases everything; safe when the device has gone away.
  void close() noexcept;
  bool is_open() const noexcept { return fd_ >= 0; }

  // Waits up to settings.poll_timeout_ms (or timeout_ms) for the next frame. nullopt on
  // timeout or a corrupt frame (counted). Throws CaptureError (Disconnected when the device
  // disappears).
  std::optional<Frame> grab() { return grab(settings_.poll_timeout_ms); }
  std::optional<Frame> grab(int timeout_ms);

  const NegotiatedFormat& format() const noexcept { return format_; }
  const std::vector<ControlResult>& controls() const noexcept { return controls_; }
  const CaptureCounters& counters() const noexcept { return counters_; }
  const CaptureSettings& settings() const noexcept { return settings_; }

 private:
  struct MappedBuffer {
    void* start{nullptr};
    std::size_t length{0};
  };
  void check_capabilities();
  void negotiate_format();
  void negotiate_rate();
  void start_streaming();
  int xioctl(unsigned long request, void* arg, const char* what);

  std::shared_ptr<DeviceIo> io_;
  CaptureSettings settings_;
  int fd_{-1};
  bool streaming_{false};
  NegotiatedFormat format_;
  std::vector<ControlResult> controls_;
  std::vector<MappedBuffer> buffers_;
  CaptureCounters counters_;
  std::int64_t next_index_{0};
};

}  // namespace vg::capture
