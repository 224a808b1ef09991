#pragma once
// Frames of an image sequence given as a printf pattern, e.g. "dir/%05d.png", read with
// cv::imread and converted to 8-bit grey. The sequence starts at the first existing number in
// 0..1000 and ends before the first missing number after it; a later file within 1000 numbers
// of that end (a gap) makes the constructor throw SourceError naming the missing one. Frame
// index = position in the sequence (0-based); Frame::source = the file's path.
//
// A file that exists but does not decode (corrupt) is, by default, an error: grab() throws
// SourceError naming the file and the frame index, and the graph stops with that message,
// because a silently missing frame would shift every later measurement. With
// CorruptFrame::Skip it is logged to stderr and skipped instead (its index is not reused).
// A frame whose size differs from the sequence's first frame is treated the same way: the
// camera model and the pose are for one image size, and a frame of another would give a wrong
// pose (a jump of 0.3 m) with nothing said.
//
// Stamps (frame_stamps.hpp): a recording (a frames.csv beside the files) stamps each frame with
// its recorded capture stamp, and every file of the sequence must have one (else the
// constructor throws SourceError naming the file); a plain sequence is stamped at `fps` (0: 30
// frames per second) from the time its first frame is read. Given a rate, a recording is
// refused (SourceError): its frames have their own times.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "vg/core/frame.hpp"
#include "vg/graph/grabber.hpp"
#include "vg/io/frame_stamps.hpp"

namespace vg::io {

enum class CorruptFrame { Stop, Skip };

class ImageSequenceGrabber final : public graph::Grabber<Frame> {
 public:
  // Throws SourceError if the pattern has no integer field (%d, %05d, ...) or no file exists.
  explicit ImageSequenceGrabber(std::string pattern, CorruptFrame on_corrupt = CorruptFrame::Stop,
                                std::string node_name = "image-sequence", double fps = 0.0);

  const std::string& pattern() const noexcept { return pattern_; }
  int first_number() const noexcept { return first_; }
  // Number of consecutive files found when opened.
  std::int64_t length() const noexcept { return length_; }
  std::uint64_t skipped_frames() const noexcept { return skipped_; }
  // The file name for a sequence number.
  std::string file_for(int number) const;
  // Whether the frames carry recorded stamps (a recording), else the rate they are stamped at.
  bool recorded() const noexcept { return !recorded_.empty(); }
  double fps() const noexcept { return fps_; }

 protected:
  std::optional<Frame> grab() override;

 private:
  std::string pattern_;
  CorruptFrame on_corrupt_;
  int first_{0};
  std::int64_t length_{0};
  std::int64_t next_{0};  // position in the sequence
  std::uint64_t skipped_{0};
  cv::Size size_;  // of the first frame read
  double fps_{kDefaultSequenceFps};
  std::map<std::int64_t, Nanos> recorded_;  // file number -> stamp (a recording)
  Nanos origin_ns_{0};                      // a plain sequence: its first frame's read time

  void read_recorded_stamps(double fps);
  Nanos stamp_of(std::int64_t index);

  std::string size_problem(cv::Size size) const;
};

}  // namespace vg::io
