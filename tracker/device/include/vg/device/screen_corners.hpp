#pragma once
// The projected screen's outer corners in a camera image of the bright (white) screen.
#include <array>
#include <optional>

#include <opencv2/core.hpp>

#include "vg/camera/camera_model.hpp"

namespace vg::device {

// TL, TR, BR, BL in camera pixels, sub-pixel (a line fitted to each side, neighbours
// intersected); nullopt when no convex quadrilateral covering a fair part of the image is found.
// With a lens, the screen's outline is undistorted first (each contour point through the lens
// model, then K again: undistorted pixels, in which a flat screen's edges are straight) and
// the corners are returned in undistorted pixels; without one the image's straight edges are
// fitted as they are.
std::optional<std::array<cv::Point2d, 4>> find_screen_corners(
    const cv::Mat& bright, const camera::CameraModel* lens = nullptr);

// Plumb-line calibration: the k1 (radial, k2 = p1 = p2 = 0) under which the screen's four sides,
// straight lines in the world, are straightest (the RMS distance of each side's boundary pixels
// from its own line, golden-section search over k1 in [-0.5, 0.5]), with `base`'s intrinsics
// (the FOV model's focal length and centre). nullopt when the screen is not found.
struct PlumbLine {
  double k1{0};
  double rms_straight_px{0};  // the sides' RMS distance from their lines as seen (k1 = 0)
  double rms_px{0};           // ... with k1 undone
};
std::optional<PlumbLine> estimate_radial_distortion(const cv::Mat& bright,
                                                    const camera::CameraModel& base);

// A pixel as seen (through the lens) -> undistorted pixels (K x the ideal normalised ray), and
// back. The identity for a lens without distortion.
cv::Point2d undistort_pixel(const camera::CameraModel& lens, const cv::Point2d& px);
cv::Point2d distort_pixel(const camera::CameraModel& lens, const cv::Point2d& undistorted_px);

}  // namespace vg::device
