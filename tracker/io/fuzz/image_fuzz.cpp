// libFuzzer target for image decoding as the image-sequence source does it: any bytes are an
// image file, read with read_grey8 (the format and size from its header, cv::imread, then
// to_grey8). OpenCV's decoders are not instrumented; the project's part is the header check,
// the conversion and what it accepts. The contract: the
// file gives a non-empty, continuous 8-bit one-channel image or it is refused with a
// SourceError. A crash, a sanitizer report, any other exception (cv::Exception included), a
// 10 s hang or 1 GB of memory is a finding. cv::imread picks the decoder from the file's first
// bytes, not its name: one file name serves every format.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <opencv2/core/mat.hpp>

#include "vg/fuzzing/scratch_file.hpp"
#include "vg/io/grey.hpp"
#include "vg/io/source_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const vg::fuzzing::ScratchFile scratch("frame.png", data, size);
  const std::string path = scratch.path().string();
  try {
    const cv::Mat grey = vg::io::read_grey8(path);
    if (grey.empty() || grey.type() != CV_8UC1 || !grey.isContinuous()) std::abort();
  } catch (const vg::io::SourceError&) {
  }
  return 0;
}
