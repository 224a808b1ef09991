#pragma once
// What the preview draws over a frame: the detected targets, the LED labels, the pose axes,
// the screen outline and the cursor. Filled by the device processors, drawn by the tracker's
// preview.
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core/types.hpp>

namespace vg::device {

struct Overlay {
  std::vector<cv::Point2d> targets;
  std::vector<std::pair<std::string, cv::Point2d>> labels;
  // Projected device origin and the ends of its x, y, z axes.
  std::optional<std::array<cv::Point2d, 4>> axes;
  std::optional<std::array<cv::Point2d, 4>> screen;  // TL, TR, BR, BL
  std::optional<cv::Point2d> cursor;                 // in the camera image
  std::string state;                                 // "tracking", "lost: too few LEDs", ...
  // Self-calibration's progress (vg-tracker --self-calibrate): the LEDs its views put in each
  // cell of a cols x rows grid over the image (row-major), and a caption.
  struct Coverage {
    int cols{0}, rows{0};
    std::vector<int> leds_in_cell;
    std::string caption;
  };
  std::optional<Coverage> coverage;
};

}  // namespace vg::device
