#include "vg/capture/reconnecting_camera.hpp"

#include <algorithm>
#include <cstdio>
#include <thread>

namespace vg::capture {
namespace {

constexpr Nanos kMs = 1'000'000;

std::string seconds_text(Nanos ns) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", static_cast<double>(ns) * 1e-9);
  return buf;
}

}  // namespace

int effective_stall_timeout_ms(const CaptureSettings& settings, double negotiated_fps) {
  if (settings.stall_timeout_ms > 0) return settings.stall_timeout_ms;
  const double fps = negotiated_fps > 0 ? negotiated_fps : settings.fps;
  const double ten_periods_ms = fps > 0 ? 10'000.0 / fps : 0.0;
  return std::max(1000, static_cast<int>(ten_periods_ms + 0.5));
}

ReconnectingCamera::ReconnectingCamera(std::shared_ptr<DeviceIo> io, CaptureSettings settings,
                                       BackoffPolicy policy, Sleeper sleeper, Clock clock)
    : camera_(std::move(io), std::move(settings)),
      policy_(policy),
      sleeper_(sleeper ? std::move(sleeper) : Sleeper([](std::chrono::milliseconds d) {
        std::this_thread::sleep_for(d);
      })),
      clock_(clock ? std::move(clock) : Clock([] { return monotonic_now_ns(); })),
      backoff_(policy.initial) {}

int ReconnectingCamera::stall_timeout_ms() const noexcept {
  return effective_stall_timeout_ms(camera_.settings(), camera_.format().fps);
}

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
    if (ever_streamed_ && !stalled_since_ns_) ++reconnects_;
    ever_streamed_ = true;
    backoff_ = policy_.initial;
    last_progress_ns_ = clock_();  // the stall watch starts with the stream
    corrupt_at_progress_ = camera_.counters().corrupt;
    // While stalled, a reopened stream is no recovery yet: that is reported with its first
    // frame.
    if (!stalled_since_ns_) {
      const auto& f = camera_.format();
      report(LinkState::Streaming,
             camera_.settings().device + ": streaming " + to_string(f.format) + " " +
                 std::to_string(f.width) + "x" + std::to_string(f.height) + " at " +
                 std::to_string(f.fps) + " fps (" + f.card + ")",
             std::chrono::milliseconds{0});
    }
  }
  try {
    return grab_open();
  } catch (const CaptureError& e) {
    if (!e.recoverable()) throw;
    camera_.close();
    report(LinkState::Lost, e.what(), backoff_);
    return std::nullopt;
  }
}

std::optional<Frame> ReconnectingCamera::grab_open() {
  const Nanos stall_ns = stall_timeout_ms() * kMs;
  // Wait no longer than the stall deadline, so a silent camera is noticed on time.
  const Nanos left_ns = last_progress_ns_ + stall_ns - clock_();
  const int wait_ms = static_cast<int>(
      std::clamp<Nanos>((left_ns + kMs - 1) / kMs, 0, camera_.settings().poll_timeout_ms));
  std::optional<Frame> frame = camera_.grab(wait_ms);
  const Nanos now = clock_();
  if (frame) {
    if (stalled_since_ns_) {
      report(LinkState::Streaming,
             camera_.settings().device + ": frames again after " +
                 seconds_text(now - *stalled_since_ns_) + " without (" +
                 std::to_string(restarts_this_stall_) + " stream restart" +
                 (restarts_this_stall_ == 1 ? "" : "s") + ")",
             std::chrono::milliseconds{0});
      stalled_since_ns_.reset();
      restarts_this_stall_ = 0;
    }
    last_progress_ns_ = now;
    corrupt_at_progress_ = camera_.counters().corrupt;
    return frame;
  }
  if (now - last_progress_ns_ < stall_ns) return std::nullopt;
  if (!stalled_since_ns_) {
    // Reported once per stall; the restarts until frames come back are counted, not reported.
    stalled_since_ns_ = last_progress_ns_;
    const std::uint64_t corrupt = camera_.counters().corrupt - corrupt_at_progress_;
    report(LinkState::Stalled,
           camera_.settings().device + ": stalled: no frame for " +
               seconds_text(now - last_progress_ns_) + " (the camera is open but sends " +
               (corrupt ? std::to_string(corrupt) + " corrupt frames only" : "nothing") +
               "), restarting the stream",
           std::chrono::milliseconds{0});
  }
  camera_.close();  // the next grab reopens it: REQBUFS, QBUF, STREAMON anew
  ++restarts_this_stall_;
  ++stall_restarts_;
  return std::nullopt;
}

}  // namespace vg::capture
