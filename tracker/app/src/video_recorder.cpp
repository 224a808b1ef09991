#include "video_recorder.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include "vg/cli/output_paths.hpp"
#include "vg/io/frame_stamps.hpp"

namespace vg::app {

VideoRecorder::VideoRecorder(std::string name, const std::filesystem::path& dir)
    : graph::Writer<Frame>(std::move(name)), dir_(dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw std::runtime_error("--record-video " + dir_.string() + ": " + ec.message());
  index_ = std::fopen((dir_ / io::kFrameStampsFile).c_str(), "w");
  if (!index_)
    throw std::runtime_error("--record-video " + dir_.string() + ": " + std::strerror(errno));
  std::fprintf(index_, "%s\n", io::kFrameStampsHeader);
}

bool VideoRecorder::owns(const std::string& file_name) {
  static const cli::OwnedName frame = cli::numbered_files(6, ".png");
  return file_name == io::kFrameStampsFile || frame(file_name);
}

VideoRecorder::~VideoRecorder() {
  if (index_) std::fclose(index_);
}

void VideoRecorder::write(const Frame& frame) {
  char name[32];
  std::snprintf(name, sizeof name, "%06lld.png", static_cast<long long>(frame.index));
  const auto path = dir_ / name;
  // Fastest PNG compression: the frames must keep up with the camera.
  if (!cv::imwrite(path.string(), frame.image, {cv::IMWRITE_PNG_COMPRESSION, 1}))
    throw std::runtime_error("--record-video: cannot write " + path.string());
  std::fputs(io::frame_stamp_line(frame.index, frame.capture_ns).c_str(), index_);
  ++written_;
}

void VideoRecorder::flush() {
  if (index_) std::fflush(index_);
}

}  // namespace vg::app
