#pragma once
// Turning whatever a source delivers into the CV_8UC1 frame the detectors take.
// Rule (documented in docs/detect.md):
//   CV_8UC1            used as is (no copy);
//   CV_8UC3 / CV_8UC4  BGR(A) to grey with OpenCV's luma weights (0.299 R + 0.587 G + 0.114 B);
//   CV_16UC1 / C3 / C4 grey as above, then value >> (significant_bits - 8), saturated to 255
//                      (significant_bits = 16 for full-range 16-bit, 10 or 12 for a raw sensor);
//   anything else (float, signed, 2 channels, empty) is refused with a message.
#include <string>

#include <opencv2/core/mat.hpp>

namespace vg::detect {

// Returns true and sets dst on success; false (dst untouched) with `why` filled otherwise.
[[nodiscard]] bool to_grey8(const cv::Mat& src, cv::Mat& dst, std::string* why = nullptr,
                            int significant_bits = 16);

// "CV_16UC1 640x480", for messages.
std::string describe(const cv::Mat& image);

}  // namespace vg::detect
