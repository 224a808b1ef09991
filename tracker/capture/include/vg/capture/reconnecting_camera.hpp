#pragma once
// A V4L2 camera that survives being unplugged: when the device disappears (ENODEV, or the
// file is gone) it reports the loss, retries opening with exponential back-off and resumes.
// Frame indices keep counting across reconnections.
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "vg/capture/v4l2_camera.hpp"

namespace vg::capture {

enum class LinkState { Connecting, Streaming, Lost };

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

  ReconnectingCamera(std::shared_ptr<DeviceIo> io, CaptureSettings settings,
                     BackoffPolicy policy = {}, Sleeper sleeper = {});

  void on_event(Listener listener) { listener_ = std::move(listener); }

  // The next frame, reconnecting as needed. nullopt on timeout, on a dropped frame, or while
  // waiting for the device (after one back-off sleep), so the caller can check for stop.
  // Throws CaptureError only for errors a retry cannot fix (format refused, not a camera).
  std::optional<Frame> grab();

  LinkState state() const noexcept { return state_; }
  const V4l2Camera& camera() const noexcept { return camera_; }
  int reconnects() const noexcept { return reconnects_; }

 private:
  void report(LinkState state, const std::string& message, std::chrono::milliseconds retry);

  V4l2Camera camera_;
  BackoffPolicy policy_;
  Sleeper sleeper_;
  Listener listener_;
  LinkState state_{LinkState::Connecting};
  std::chrono::milliseconds backoff_;
  int reconnects_{0};
  bool ever_streamed_{false};
};

}  // namespace vg::capture
