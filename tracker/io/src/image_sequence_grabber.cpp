#include "vg/io/image_sequence_grabber.hpp"

#include <filesystem>
#include <iostream>
#include <utility>

#include <opencv2/core/mat.hpp>

#include "vg/io/grey.hpp"
#include "vg/io/source_error.hpp"

namespace vg::io {

namespace {

constexpr int kMaxFirstNumber = 1000;

struct Pattern {
  std::string prefix;
  std::string suffix;
  int width{0};
  bool zero_pad{false};
};

// Accepts exactly one %d, %Nd or %0Nd field; "%%" is a literal '%'.
Pattern parse_pattern(const std::string& pattern) {
  Pattern p;
  bool found = false;
  std::string* out = &p.prefix;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    const char c = pattern[i];
    if (c != '%') {
      out->push_back(c);
      continue;
    }
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      out->push_back('%');
      ++i;
      continue;
    }
    if (found)
      throw SourceError("image sequence pattern '" + pattern + "' has more than one % field");
    std::size_t j = i + 1;
    if (j < pattern.size() && pattern[j] == '0') {
      p.zero_pad = true;
      ++j;
    }
    int width = 0;
    while (j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9' && width < 100)
      width = width * 10 + (pattern[j++] - '0');
    if (j >= pattern.size() || pattern[j] != 'd')
      throw SourceError("image sequence pattern '" + pattern +
                        "': only %d, %Nd or %0Nd fields are supported");
    p.width = width;
    found = true;
    out = &p.suffix;
    i = j;
  }
  if (!found)
    throw SourceError("image sequence pattern '" + pattern +
                      "' has no %d field (e.g. dir/%05d.png)");
  return p;
}

std::string format_number(const Pattern& p, int number) {
  std::string digits = std::to_string(number);
  if (static_cast<int>(digits.size()) < p.width)
    digits.insert(0, static_cast<std::size_t>(p.width) - digits.size(), p.zero_pad ? '0' : ' ');
  return p.prefix + digits + p.suffix;
}

bool is_file(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

}  // namespace

ImageSequenceGrabber::ImageSequenceGrabber(std::string pattern, CorruptFrame on_corrupt,
                                           std::string node_name, double fps)
    : graph::Grabber<Frame>(std::move(node_name)),
      pattern_(std::move(pattern)),
      on_corrupt_(on_corrupt) {
  const Pattern p = parse_pattern(pattern_);
  int first = -1;
  for (int n = 0; n <= kMaxFirstNumber && first < 0; ++n)
    if (is_file(format_number(p, n))) first = n;
  if (first < 0)
    throw SourceError("image sequence '" + pattern_ + "': no file found (tried numbers 0.." +
                      std::to_string(kMaxFirstNumber) + ", e.g. '" + format_number(p, 0) + "')");
  first_ = first;
  while (is_file(format_number(p, first_ + static_cast<int>(length_)))) ++length_;
  // A missing number would end the sequence there and drop every later frame unsaid.
  const int end = first_ + static_cast<int>(length_);
  for (int n = end + 1; n <= end + kMaxFirstNumber; ++n)
    if (is_file(format_number(p, n)))
      throw SourceError("image sequence '" + pattern_ + "': '" + format_number(p, end) +
                        "' is missing but '" + format_number(p, n) +
                        "' exists (a gap in the numbering)");
  read_recorded_stamps(fps);
}

void ImageSequenceGrabber::read_recorded_stamps(double fps) {
  if (fps != 0.0 && !valid_replay_fps(fps))
    throw SourceError("image sequence '" + pattern_ + "': frame rate " + std::to_string(fps) +
                      " is not in (0, " + std::to_string(static_cast<int>(kMaxReplayFps)) + "]");
  if (!is_recording(pattern_)) {
    if (fps != 0.0) fps_ = fps;
    return;
  }
  const auto file = frame_stamps_file_for(pattern_);
  if (fps != 0.0)
    throw SourceError("image sequence '" + pattern_ + "' is a recording: its frames carry their " +
                      "capture stamps ('" + file.string() + "'), a frame rate applies only to " +
                      "a plain image sequence");
  auto stamps = read_frame_stamps(file);
  for (std::int64_t i = 0; i < length_; ++i) {
    const int number = first_ + static_cast<int>(i);
    if (!stamps.contains(number))
      throw SourceError("image sequence '" + pattern_ + "': '" + file.string() +
                        "' has no stamp for frame " + std::to_string(number) + " ('" +
                        file_for(number) + "')");
  }
  recorded_ = std::move(stamps);
  fps_ = 0.0;
}

Nanos ImageSequenceGrabber::stamp_of(std::int64_t index) {
  if (recorded()) return recorded_.at(first_ + index);
  if (origin_ns_ == 0) origin_ns_ = monotonic_now_ns() - rate_stamp(0, index, fps_);
  return rate_stamp(origin_ns_, index, fps_);
}

std::string ImageSequenceGrabber::file_for(int number) const {
  return format_number(parse_pattern(pattern_), number);
}

std::string ImageSequenceGrabber::size_problem(cv::Size size) const {
  return "it is " + std::to_string(size.width) + "x" + std::to_string(size.height) +
         ", the sequence's first frame " + std::to_string(size_.width) + "x" +
         std::to_string(size_.height) + " (poses from another image size would be wrong)";
}

std::optional<Frame> ImageSequenceGrabber::grab() {
  while (next_ < length_) {
    const std::int64_t index = next_++;
    const std::string path = file_for(first_ + static_cast<int>(index));
    std::string problem;
    try {
      cv::Mat image = read_grey8(path);
      if (size_.empty()) size_ = image.size();
      if (image.size() != size_) throw SourceError(size_problem(image.size()));
      Frame f;
      f.capture_ns = stamp_of(index);
      f.image = std::move(image);
      f.index = index;
      f.source = path;
      return f;
    } catch (const SourceError& e) {
      problem = is_file(path) ? e.what() : "file disappeared";
    }
    const std::string message = "image sequence '" + pattern_ + "': frame " +
                                std::to_string(index) + " ('" + path + "'): " + problem;
    if (on_corrupt_ == CorruptFrame::Stop) throw SourceError(message);
    std::cerr << "warning: " << message << "; skipped\n";
    ++skipped_;
    timer().add_dropped();
  }
  return std::nullopt;
}

}  // namespace vg::io
