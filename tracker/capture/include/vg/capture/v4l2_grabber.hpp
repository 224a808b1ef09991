#pragma once
// The V4L2 camera as a Vision Graph grabber (a live source: feed it into a QuickBuffer). It
// survives unplugging and stalls (ReconnectingCamera) and reports the link state to a
// listener, which the tracker forwards to stderr, its status line and status topic.
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "vg/capture/reconnecting_camera.hpp"
#include "vg/core/frame.hpp"
#include "vg/graph/grabber.hpp"

namespace vg::capture {

class V4l2Grabber final : public graph::Grabber<Frame> {
 public:
  // Opens the camera now, so a bad device or a refused format fails before the graph starts
  // (CaptureError). Later losses are retried.
  V4l2Grabber(std::shared_ptr<DeviceIo> io, CaptureSettings settings, BackoffPolicy policy = {},
              std::string node_name = "v4l2");

  // A loss or stall that happened while the constructor opened the camera (a camera silent
  // from the start) is passed to the new listener at once.
  void on_link_event(std::function<void(const LinkEvent&)> listener);
  const NegotiatedFormat& format() const noexcept { return format_; }
  std::string describe() const;

 protected:
  std::optional<Frame> grab() override;

 private:
  std::unique_ptr<ReconnectingCamera> camera_;
  NegotiatedFormat format_;
  std::optional<Frame> first_;
  std::mutex listener_m_;
  std::function<void(const LinkEvent&)> listener_;
  std::optional<LinkEvent> last_event_;
};

}  // namespace vg::capture
