#include "vg/io/grey.hpp"

#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vg/io/source_error.hpp"

namespace vg::io {

cv::Mat to_grey8(const cv::Mat& image) {
  if (image.empty()) throw SourceError("empty image");
  cv::Mat eight;
  switch (image.depth()) {
    case CV_8U:
      eight = image;
      break;
    case CV_16U:
      image.convertTo(eight, CV_8U, 1.0 / 256.0);
      break;
    default:
      throw SourceError("unsupported pixel depth " + std::to_string(image.depth()) +
                        " (8 or 16-bit images only)");
  }
  cv::Mat grey;
  switch (eight.channels()) {
    case 1:
      grey = eight;
      break;
    case 3:
      cv::cvtColor(eight, grey, cv::COLOR_BGR2GRAY);
      break;
    case 4:
      cv::cvtColor(eight, grey, cv::COLOR_BGRA2GRAY);
      break;
    default:
      throw SourceError("unsupported channel count " + std::to_string(eight.channels()));
  }
  return grey.isContinuous() ? grey : grey.clone();
}

cv::Mat read_grey8(const std::string& path) {
  cv::Mat raw;
  try {
    raw = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    // imread checks a header's size outside its own try (a PNM header of 8 x 21111111 pixels).
    throw SourceError("cannot decode (" + e.err + ")");
  }
  if (raw.empty()) throw SourceError("cannot decode");
  return to_grey8(raw);
}

}  // namespace vg::io
