#pragma once
// The projected screen of the laser pointer (thesis chapter 6): a bright quadrilateral with
// some content and a laser spot. Screen coordinates are continuous screen pixels (docs/design.md
// 4): the outer corners are (0, 0), (W, 0), (W, H), (0, H).
#include <array>
#include <optional>

#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>

#include "vg/camera/camera_model.hpp"
#include "vg/synth/pose.hpp"

namespace vg::synth {

struct ProjectedScreen {
  // The screen's outer corners in camera pixels: TL (0,0), TR (W,0), BR (W,H), BL (0,H).
  std::array<cv::Point2d, 4> corners_px{};
  int screen_width{1024};
  int screen_height{768};
  double level_dn{170.0};  // brightness of a white screen pixel in the camera (DN)
  // Content: a checkerboard of content_cells x (content_cells * 3 / 4) cells whose dark cells
  // are (1 - contrast) as bright as white ones; 0 shows a plain white (calibration) screen.
  double content_contrast{0.3};
  int content_cells{8};

  // Laser spot, screen coordinates; none when the laser is off.
  std::optional<cv::Point2d> laser_screen_px;
  double laser_diameter_px{4.0};  // in the camera image
  double laser_peak_dn{600.0};    // flat-top level above the screen (saturates)

  // The lens the screen is seen through (screen_from_rectangle sets it when the camera has
  // distortion). The screen is then a flat rectangle seen through that lens: camera pixel ->
  // the lens undone (ideal normalised coordinates) -> the plane's homography -> screen, so its
  // edges curve as the lens bends them and the content and the laser spot move with them, as a
  // real lens shows a real screen. Unset: the image is the homography of corners_px (straight
  // edges, no lens).
  std::optional<camera::CameraModel> lens;

  // Without a lens: camera pixel -> screen coordinates and back (the homography of the four
  // corners). With one: ideal normalised coordinates (the ray x/z, y/z) -> screen and back.
  cv::Matx33d camera_to_screen() const;
  cv::Matx33d screen_to_camera() const;
  // Camera pixel (as seen, through the lens when there is one) <-> screen coordinates.
  cv::Point2d to_camera(const cv::Point2d& screen_px) const;
  cv::Point2d to_screen(const cv::Point2d& camera_px) const;
};

// The screen as a physical rectangle width_m x height_m whose centre and axes are given by
// `pose` (screen x along the pose's x axis, y along its y axis), seen by `camera`: the corners
// are the projections of the rectangle's corners, and a camera with distortion becomes the
// screen's lens (its edges are drawn curved, as that lens bends them). Throws std::invalid_argument
// when a corner is behind the camera.
ProjectedScreen screen_from_rectangle(const camera::CameraModel& camera, const Pose& pose,
                                      double width_m, double height_m);

}  // namespace vg::synth
