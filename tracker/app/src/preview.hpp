#pragma once
// --preview: the camera image with the detected targets, LED labels, pose axes, screen outline
// and cursor drawn over it, in an OpenCV highgui window (needs an X display; Xvfb works).
// --preview-dump FILE.png: the last annotated frame saved to a file (with or without a window).
#include <string>

#include <opencv2/core.hpp>

#include "tracked_frame.hpp"
#include "vg/graph/writer.hpp"

namespace vg::app {

// The annotated image (BGR) of a tracked frame.
cv::Mat draw_preview(const TrackedFrame& tracked, const std::string& title);

class PreviewNode final : public graph::Writer<TrackedFrame> {
 public:
  // window: show a highgui window (throws std::runtime_error when there is no X display).
  PreviewNode(std::string name, bool window, std::string dump_path);
  std::uint64_t shown() const noexcept { return shown_; }

 protected:
  void write(const TrackedFrame& tracked) override;
  void flush() override;

 private:
  bool window_;
  std::string dump_path_;
  std::string title_;
  cv::Mat last_;
  std::uint64_t shown_{0};
};

}  // namespace vg::app
