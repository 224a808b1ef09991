#include "vg/detect/input.hpp"

#include <algorithm>
#include <cstdint>

#include <opencv2/imgproc.hpp>

namespace vg::detect {
namespace {

bool fail(std::string* why, std::string text) {
  if (why != nullptr) *why = std::move(text);
  return false;
}

}  // namespace

std::string describe(const cv::Mat& image) {
  if (image.empty()) return "an empty image";
  return cv::typeToString(image.type()) + " " + std::to_string(image.cols) + "x" +
         std::to_string(image.rows);
}

bool to_grey8(const cv::Mat& src, cv::Mat& dst, std::string* why, int significant_bits) {
  if (src.empty() || src.dims != 2) return fail(why, "to_grey8: " + describe(src));
  const int depth = src.depth();
  const int channels = src.channels();
  if ((depth != CV_8U && depth != CV_16U) || (channels != 1 && channels != 3 && channels != 4)) {
    return fail(why, "to_grey8: unsupported pixel type " + describe(src) +
                         " (takes 8- or 16-bit unsigned grey, BGR or BGRA)");
  }
  if (depth == CV_16U && (significant_bits < 8 || significant_bits > 16)) {
    return fail(why, "to_grey8: significant_bits must be in [8, 16], got " +
                         std::to_string(significant_bits));
  }
  cv::Mat grey;
  if (channels == 1) {
    grey = src;
  } else {
    cv::cvtColor(src, grey, channels == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
  }
  if (depth == CV_8U) {
    dst = grey;
    return true;
  }
  const int shift = significant_bits - 8;
  cv::Mat out(grey.size(), CV_8UC1);
  for (int y = 0; y < grey.rows; ++y) {
    const auto* in = grey.ptr<std::uint16_t>(y);
    auto* o = out.ptr<std::uint8_t>(y);
    for (int x = 0; x < grey.cols; ++x) {
      o[x] = static_cast<std::uint8_t>(std::min(in[x] >> shift, 255));
    }
  }
  dst = out;
  return true;
}

}  // namespace vg::detect
