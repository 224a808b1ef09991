#pragma once
// A V4L2 camera that survives being unplugged or going silent: when the device disappears
// (ENODEV, or the file is gone) it reports the loss, retries opening with exponential back-off
// and resumes; when it stays open but sends no usable frame for the stall timeout it reports
// the stall once, restarts the stream (close and reopen) every stall timeout until frames come
// back, and reports the recovery with the first frame. Frame indices keep counting across
// reconnections and restarts (no frame is invented for the silence).
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "vg/capture/v4l2_camera.hpp"
#include "vg/core/clock.hpp"

namespace vg::capture {

// Stalled: open, but no usable frame for the stall timeout (until the next frame arrives).
enum class LinkState { Connecting, Streaming, Stalled, Lost };

struct LinkEvent {
  LinkState state{LinkState::Connecting};
  std::string message;
  std::chrono::milliseconds retry_in{0};
};

struct BackoffPolicy {
  std::chrono::milliseconds initial{100};
  std::chrono::milliseconds max{2000};
  double factor{2.0};
  // false: a device missing at start is an error (bad --source); true: wait for it.
  bool wait_for_first_open{false};
};

class ReconnectingCamera {
 public:
  using Sleeper = std::function<void(std::chrono::milliseconds)>;
  using Listener = std::function<void(const LinkEvent&)>;
  using Clock = std::function<Nanos()>;  // monotonic ns (tests pass a fake one)

  ReconnectingCamera(std::shared_ptr<DeviceIo> io, CaptureSettings settings,
                     BackoffPolicy policy = {}, Sleeper sleeper = {}, Clock clock = {});

  void on_event(Listener listener) { listener_ = std::move(listener); }

  // The next frame, reconnecting as needed. nullopt on timeout, on a dropped frame, on a stall
  // restart, or while waiting for the device (after one back-off sleep), so the caller can
  // check for stop. Throws CaptureError only for errors a retry cannot fix (format refused,
  // not a camera).
  std::optional<Frame> grab();

  LinkState state() const noexcept { return state_; }
  const V4l2Camera& camera() const noexcept { return camera_; }
  int reconnects() const noexcept { return reconnects_; }
  int stall_restarts() const noexcept { return stall_restarts_; }
  // The stall timeout in force for the open camera (settings, or from its frame rate).
  int stall_timeout_ms() const noexcept;

 private:
  void report(LinkState state, const std::string& message, std::chrono::milliseconds retry);
  std::optional<Frame> grab_open();

  V4l2Camera camera_;
  BackoffPolicy policy_;
  Sleeper sleeper_;
  Clock clock_;
  Listener listener_;
  LinkState state_{LinkState::Connecting};
  std::chrono::milliseconds backoff_;
  int reconnects_{0};
  bool ever_streamed_{false};
  // The stall watch: the last usable frame (or the last (re)start of the stream), the
  // corrupt-frame count then, and while stalled when the last frame came and how many
  // restarts this stall has taken.
  Nanos last_progress_ns_{0};
  std::uint64_t corrupt_at_progress_{0};
  std::optional<Nanos> stalled_since_ns_;
  int restarts_this_stall_{0};
  int stall_restarts_{0};
};

}  // namespace vg::capture
