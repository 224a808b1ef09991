#pragma once
// The capture stamps of replayed frames.
//
// A recording (vg-tracker --record-video DIR) keeps each frame's capture stamp in
// DIR/frames.csv: the header line "index,capture_ns", then one "index,capture_ns" line per frame
// (decimal integers; index = the frame's number, its file DIR/NNNNNN.png). Replaying the
// recording stamps each frame with its recorded stamp, so everything that depends on time (the
// pose filter, dwell and blink clicks, the trackers' motion prediction) sees the live run's
// times.
//
// A plain image sequence or a video has no stamps: frame k at `fps` frames per second is
// stamped origin + round(k * 1e9 / fps), the origin being the monotonic time its first frame
// was read.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "vg/core/clock.hpp"

namespace vg::io {

inline constexpr const char* kFrameStampsFile = "frames.csv";
inline constexpr const char* kFrameStampsHeader = "index,capture_ns";
// The rate an image sequence without stamps is stamped at, unless told.
inline constexpr double kDefaultSequenceFps = 30.0;
// Rates a sequence or video may be stamped at (frames per second).
inline constexpr double kMaxReplayFps = 10000.0;
bool valid_replay_fps(double fps);

// The stamps file beside an image sequence's files ("DIR/%06d.png" -> "DIR/frames.csv").
std::filesystem::path frame_stamps_file_for(const std::string& pattern);
// Whether the sequence is a recording: a stamps file lies beside its files.
bool is_recording(const std::string& pattern);

// Reads a stamps file: frame index -> capture stamp. Throws SourceError naming the file and
// the line for a missing or wrong header, a line that is not two integers, a negative index or
// an index given twice.
std::map<std::int64_t, Nanos> read_frame_stamps(const std::filesystem::path& file);

// One line of a stamps file, with its newline.
std::string frame_stamp_line(std::int64_t index, Nanos capture_ns);

// origin + round(index * 1e9 / fps).
Nanos rate_stamp(Nanos origin, std::int64_t index, double fps);

}  // namespace vg::io
