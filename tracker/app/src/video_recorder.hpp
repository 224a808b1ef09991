#pragma once
// --record-video DIR: every raw frame as DIR/NNNNNN.png (lossless 8-bit grey, numbered by frame
// index) plus DIR/frames.csv (index, capture_ns: io/frame_stamps.hpp), so the session replays
// through the same graph with --source 'DIR/%06d.png', each frame with its capture stamp.
#include <cstdio>
#include <filesystem>

#include "vg/core/frame.hpp"
#include "vg/graph/writer.hpp"

namespace vg::app {

class VideoRecorder final : public graph::Writer<Frame> {
 public:
  // Creates DIR (throws std::runtime_error naming it when that fails).
  VideoRecorder(std::string name, const std::filesystem::path& dir);
  ~VideoRecorder() override;
  std::uint64_t frames_written() const noexcept { return written_; }
  // Whether a file name is one a recording writes (NNNNNN.png, frames.csv).
  static bool owns(const std::string& file_name);

 protected:
  void write(const Frame& frame) override;
  void flush() override;

 private:
  std::filesystem::path dir_;
  std::FILE* index_{nullptr};
  std::uint64_t written_{0};
};

}  // namespace vg::app
