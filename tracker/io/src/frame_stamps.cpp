#include "vg/io/frame_stamps.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <string_view>

#include "vg/io/source_error.hpp"

namespace vg::io {
namespace {

bool parse_integer(std::string_view text, std::int64_t& out) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return !text.empty() && ec == std::errc{} && ptr == end;
}

}  // namespace

bool valid_replay_fps(double fps) { return fps > 0.0 && fps <= kMaxReplayFps; }

std::filesystem::path frame_stamps_file_for(const std::string& pattern) {
  return std::filesystem::path(pattern).parent_path() / kFrameStampsFile;
}

bool is_recording(const std::string& pattern) {
  std::error_code ec;
  return std::filesystem::is_regular_file(frame_stamps_file_for(pattern), ec);
}

std::map<std::int64_t, Nanos> read_frame_stamps(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw SourceError("frame stamps '" + file.string() + "' cannot be read");
  const auto fail = [&](int line, const std::string& what) {
    return SourceError("frame stamps '" + file.string() + "' line " + std::to_string(line) + ": " +
                       what);
  };
  std::string text;
  if (!std::getline(in, text) || text != kFrameStampsHeader)
    throw fail(1, "expected the header '" + std::string(kFrameStampsHeader) + "'");
  std::map<std::int64_t, Nanos> stamps;
  for (int line = 2; std::getline(in, text); ++line) {
    const auto comma = text.find(',');
    std::int64_t index = 0, stamp = 0;
    if (comma == std::string::npos ||
        !parse_integer(std::string_view(text).substr(0, comma), index) ||
        !parse_integer(std::string_view(text).substr(comma + 1), stamp))
      throw fail(line, "'" + text + "' is not 'index,capture_ns' (two integers)");
    if (index < 0) throw fail(line, "frame index " + std::to_string(index) + " is negative");
    if (!stamps.emplace(index, stamp).second)
      throw fail(line, "frame " + std::to_string(index) + " is given twice");
  }
  return stamps;
}

std::string frame_stamp_line(std::int64_t index, Nanos capture_ns) {
  return std::to_string(index) + "," + std::to_string(capture_ns) + "\n";
}

Nanos rate_stamp(Nanos origin, std::int64_t index, double fps) {
  return origin + static_cast<Nanos>(std::llround(static_cast<double>(index) * 1e9 / fps));
}

}  // namespace vg::io
