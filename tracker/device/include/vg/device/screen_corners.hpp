#pragma once
// The projected screen's outer corners in a camera image of the bright (white) screen.
#include <array>
#include <optional>

#include <opencv2/core.hpp>

namespace vg::device {

// TL, TR, BR, BL in camera pixels, sub-pixel (a line fitted to each side, neighbours
// intersected); nullopt when no convex quadrilateral covering a fair part of the image is found.
std::optional<std::array<cv::Point2d, 4>> find_screen_corners(const cv::Mat& bright);

}  // namespace vg::device
