#include "vg/io/video_file_grabber.hpp"

#include <filesystem>
#include <string>

#include "vg/io/frame_stamps.hpp"
#include "vg/io/grey.hpp"
#include "vg/io/source_error.hpp"

namespace vg::io {

VideoFileGrabber::VideoFileGrabber(std::string path, std::string node_name, double fps)
    : graph::Grabber<Frame>(std::move(node_name)), path_(std::move(path)) {
  std::error_code ec;
  if (!std::filesystem::exists(path_, ec))
    throw SourceError("video file not found: '" + path_ + "'");
  if (!std::filesystem::is_regular_file(path_, ec))
    throw SourceError("not a regular file: '" + path_ + "'");
  if (!capture_.open(path_, cv::CAP_FFMPEG) || !capture_.isOpened())
    throw SourceError("cannot open video file '" + path_ +
                      "': not a video OpenCV can decode, or unreadable");
  count_hint_ = static_cast<std::int64_t>(capture_.get(cv::CAP_PROP_FRAME_COUNT));
  fps_hint_ = capture_.get(cv::CAP_PROP_FPS);
  if (fps != 0.0 && !valid_replay_fps(fps))
    throw SourceError("video file '" + path_ + "': frame rate " + std::to_string(fps) +
                      " is not in (0, " + std::to_string(static_cast<int>(kMaxReplayFps)) + "]");
  fps_ = fps != 0.0 ? fps : valid_replay_fps(fps_hint_) ? fps_hint_ : kDefaultSequenceFps;
  // Decode the first frame now, so that a file that opens but holds no decodable frame is an
  // error at open time rather than an empty run.
  if (!capture_.grab()) throw SourceError("video file '" + path_ + "' has no decodable frame");
}

std::optional<Frame> VideoFileGrabber::end_of_file() const {
  // The decoder skips a corrupt packet and stops at a truncated end without an error: the
  // container's frame count is the only sign (frame indices after a skipped frame are off).
  if (count_hint_ > 0 && next_index_ < count_hint_)
    throw SourceError("video file '" + path_ + "': only " + std::to_string(next_index_) +
                      " of the " + std::to_string(count_hint_) +
                      " frames its header announces could be decoded (truncated or corrupt)");
  return std::nullopt;
}

std::optional<Frame> VideoFileGrabber::grab() {
  if (next_index_ > 0 && !capture_.grab()) return end_of_file();
  cv::Mat raw;
  if (!capture_.retrieve(raw) || raw.empty()) {
    if (next_index_ == 0)
      throw SourceError("video file '" + path_ + "': frame 0 could not be decoded");
    return end_of_file();
  }
  Frame f;
  if (next_index_ == 0) origin_ns_ = monotonic_now_ns();
  f.capture_ns = rate_stamp(origin_ns_, next_index_, fps_);
  f.image = to_grey8(raw);
  f.index = next_index_++;
  f.source = path_;
  return f;
}

}  // namespace vg::io
