#pragma once
// Frames of a video file (OpenCV VideoCapture, FFmpeg backend), converted to 8-bit grey. File
// semantics: every frame is delivered, in order, indexed from 0; end of stream at the end of the
// file. A file that ends before the frame count its container announces (truncated, or a
// corrupt frame the decoder skipped) throws SourceError there, after the frames it could decode.
// Frame k is stamped at the file's rate, or `fps` when given (> 0): origin + round(k * 1e9 /
// fps), the origin being the time the first frame is read (frame_stamps.hpp); a file that
// announces no usable rate is stamped at 30 frames per second.
#include <memory>
#include <optional>
#include <string>

#include <opencv2/videoio.hpp>

#include "vg/core/frame.hpp"
#include "vg/graph/grabber.hpp"

namespace vg::io {

class VideoFileGrabber final : public graph::Grabber<Frame> {
 public:
  // Throws SourceError if the file is missing or cannot be opened as a video.
  // Throws SourceError too for an fps outside (0, 10000] (0: the file's own rate).
  explicit VideoFileGrabber(std::string path, std::string node_name = "video-file",
                            double fps = 0.0);

  const std::string& path() const noexcept { return path_; }
  // As reported by the container (may be 0 or approximate).
  std::int64_t frame_count_hint() const noexcept { return count_hint_; }
  double fps_hint() const noexcept { return fps_hint_; }
  // The rate the frames are stamped at.
  double fps() const noexcept { return fps_; }

 protected:
  std::optional<Frame> grab() override;

 private:
  std::optional<Frame> end_of_file() const;

  std::string path_;
  cv::VideoCapture capture_;
  std::int64_t next_index_{0};
  std::int64_t count_hint_{0};
  double fps_hint_{0.0};
  double fps_{0.0};
  Nanos origin_ns_{0};
};

}  // namespace vg::io
