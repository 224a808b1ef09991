#pragma once
// The pixel formats the tracker accepts from a camera and their conversion to 8-bit grey.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace vg::capture {

enum class PixelFormat { Grey, Yuyv, Mjpeg };

std::uint32_t fourcc(PixelFormat format);
std::optional<PixelFormat> pixel_format_from_fourcc(std::uint32_t code);
std::string fourcc_text(std::uint32_t code);  // "YUYV"
std::string to_string(PixelFormat format);
std::optional<PixelFormat> parse_pixel_format(const std::string& text);  // "grey", "yuyv", "mjpeg"

// Converts one driver buffer to a new CV_8UC1 image of width x height; `stride` is the
// driver's bytesperline (0 = packed). Returns an empty Mat when the buffer is too short or
// an MJPEG frame does not decode (a corrupt frame is dropped, never passed on).
cv::Mat to_grey(PixelFormat format, const std::uint8_t* data, std::size_t bytes, int width,
                int height, int stride);

}  // namespace vg::capture
