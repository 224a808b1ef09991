// libFuzzer target for video decoding as the video-file source does it: byte 0 picks the file's
// extension (FFmpeg probes the content, the name only breaks ties), the rest is the file, read
// by VideoFileGrabber in a graph to its end, as vg-tracker --source FILE does. OpenCV and FFmpeg
// are not instrumented; the project's part is what the grabber accepts and delivers. The
// contract: every frame delivered is a non-empty, continuous 8-bit one-channel image with the
// next index, and the run ends at end of file or with a SourceError. A crash, a sanitizer
// report, any other exception, a hang or 1 GB of memory is a finding. Each input runs a graph,
// so new threads: OpenCV keeps about 0.8 KB for every thread that ever converted a frame
// (cvtColor's trace region) until the process exits, and one fuzzing process reaches the 1 GB
// limit after some 400,000 inputs that decode; long runs go in parts (docs/reliability.md).
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <memory>
#include <string>

#include "vg/fuzzing/scratch_file.hpp"
#include "vg/graph/graph.hpp"
#include "vg/io/io.hpp"

namespace {

class CheckingSink final : public vg::graph::Writer<vg::Frame> {
 public:
  using Writer::Writer;

 protected:
  void write(const vg::Frame& f) override {
    if (f.image.empty() || f.image.type() != CV_8UC1 || !f.image.isContinuous()) std::abort();
    if (f.index != next_index_++) std::abort();
  }

 private:
  std::int64_t next_index_{0};
};

void decode_to_the_end(const std::string& path) {
  vg::graph::NodeManager m;
  auto& g = m.adopt(std::make_unique<vg::io::VideoFileGrabber>(path));
  auto& q =
      m.make<vg::graph::QueueBuffer<vg::Frame>>("frames", vg::graph::QueueOptions{.capacity = 2});
  auto& sink = m.make<CheckingSink>("sink");
  vg::graph::connect(g.output, q);
  vg::graph::connect(q, sink.input);
  m.run().rethrow_if_failed();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static constexpr std::array<const char*, 4> kNames{"clip.avi", "clip.mp4", "clip.mkv",
                                                     "clip.mov"};
  const vg::fuzzing::ScratchFile scratch(kNames[data[0] % kNames.size()], data + 1, size - 1);
  try {
    decode_to_the_end(scratch.path().string());
  } catch (const vg::io::SourceError&) {
  }
  return 0;
}
