#include "vg/capture/reconnecting_camera.hpp"

#include <algorithm>
#include <thread>

namespace vg::capture {

ReconnectingCamera::ReconnectingCamera(std::shared_ptr<DeviceIo> io, CaptureSettings settings,
                                       BackoffPolicy policy, Sleeper sleeper)
    : camera_(std::move(io), std::move(settings)),
      policy_(policy),
      sleeper_(sleeper ? std::move(sleeper) : Sleeper([](std::chrono::milliseconds d) {
        std::this_thread::sleep_for(d);
      })),
      backoff_(policy.initial) {}

void ReconnectingCamera::report(LinkState state, const std::string& message,
                                std::chrono::milliseconds retry) {
  state_ = state;
  if (listener_) listener_({state, message, retry});
}

std::optional<Frame> ReconnectingCamera::grab() {
  if (!camera_.is_open()) {
    try {
      camera_.open();
    } catch (const CaptureError& e) {
      // A camera that was never there is a bad --source, not an unplug.
      if (!e.recoverable() || (!ever_streamed_ && !policy_.wait_for_first_open)) throw;
      const auto wait = backoff_;
      report(LinkState::Lost, e.what(), wait);
      sleeper_(wait);
      const auto next =
          std::chrono::duration_cast<std::chrono::milliseconds>(backoff_ * policy_.factor);
      backoff_ = std::min(next, policy_.max);
      return std::nullopt;
    }
    if (ever_streamed_) ++reconnects_;
    ever_streamed_ = true;
    backoff_ = policy_.initial;
    const auto& f = camera_.format();
    report(LinkState::Streaming,
           camera_.settings().device + ": streaming " + to_string(f.format) + " " +
               std::to_string(f.width) + "x" + std::to_string(f.height) + " at " +
               std::to_string(f.fps) + " fps (" + f.card + ")",
           std::chrono::milliseconds{0});
  }
  try {
    return camera_.grab();
  } catch (const CaptureError& e) {
    if (!e.recoverable()) throw;
    camera_.close();
    report(LinkState::Lost, e.what(), backoff_);
    return std::nullopt;
  }
}

}  // namespace vg::capture
