#include "vg/capture/v4l2_grabber.hpp"

#include <sstream>
#include <thread>

namespace vg::capture {

V4l2Grabber::V4l2Grabber(std::shared_ptr<DeviceIo> io, CaptureSettings settings,
                         BackoffPolicy policy, std::string node_name)
    : graph::Grabber<Frame>(std::move(node_name)) {
  // The back-off sleeps in short slices so that a stop request is seen quickly.
  auto sleeper = [this](std::chrono::milliseconds d) {
    const auto end = std::chrono::steady_clock::now() + d;
    while (std::chrono::steady_clock::now() < end && !stop_requested())
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
  };
  camera_ =
      std::make_unique<ReconnectingCamera>(std::move(io), std::move(settings), policy, sleeper);
  camera_->on_event([this](const LinkEvent& e) {
    std::lock_guard l(listener_m_);
    last_event_ = e;
    if (listener_) listener_(e);
  });
  // The first grab opens the device; a missing device or a refused format throws here. A
  // camera that opens but stays silent ends this loop after the stall timeout (Stalled).
  while (!first_) {
    first_ = camera_->grab();
    if (!first_ && camera_->state() != LinkState::Streaming) break;
  }
  format_ = camera_->camera().format();
}

void V4l2Grabber::on_link_event(std::function<void(const LinkEvent&)> listener) {
  std::lock_guard l(listener_m_);
  listener_ = std::move(listener);
  if (listener_ && last_event_ && last_event_->state != LinkState::Streaming)
    listener_(*last_event_);
}

std::string V4l2Grabber::describe() const {
  std::ostringstream out;
  out << "V4L2 " << camera_->camera().settings().device << " (" << format_.card << ", "
      << to_string(format_.format) << ' ' << format_.width << 'x' << format_.height << " @ "
      << format_.fps << " fps; controls: " << vg::capture::describe(camera_->camera().controls())
      << ')';
  return out.str();
}

std::optional<Frame> V4l2Grabber::grab() {
  if (first_) {
    std::optional<Frame> f = std::move(first_);
    first_.reset();
    return f;
  }
  // A live camera never ends by itself: keep trying until a stop is requested.
  while (!stop_requested()) {
    if (auto f = camera_->grab()) return f;
  }
  return std::nullopt;
}

}  // namespace vg::capture
