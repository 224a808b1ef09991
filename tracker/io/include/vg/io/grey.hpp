#pragma once
// Every grabber hands out 8-bit single-channel images (vg::Frame contract).
#include <string>

#include <opencv2/core/mat.hpp>

namespace vg::io {

// Converts 1/3/4-channel images of 8 or 16 bits to CV_8UC1 (16-bit scaled by 1/256).
// Throws SourceError for anything else or an empty image.
cv::Mat to_grey8(const cv::Mat& image);

// An image file read as the image-sequence source reads each frame: PNG, JPEG, JPEG 2000, BMP,
// PNM (PBM, PGM, PPM, PAM), TIFF or WebP by its first bytes; its header's size checked
// (read_image_header: at most kMaxImagePixels); then cv::imread with IMREAD_UNCHANGED, then
// to_grey8. Throws SourceError "cannot decode (...)" for another format, a header without a
// size or with one over the limit, when OpenCV reads no image (missing, unreadable or corrupt
// file) or throws, or to_grey8's error.
cv::Mat read_grey8(const std::string& path);

}  // namespace vg::io
