#pragma once
// Laser pointer (thesis chapter 6). The first frames show the screen plain white (the viewer's
// calibration image): they are accumulated and the screen's four outer corners found, giving
// the camera -> screen homography (published once on vg/screen). Then, per frame, the laser
// spot (the brightest small blob inside the screen) is mapped through it to a cursor.
#include <optional>

#include <opencv2/core.hpp>

#include "mode_pipeline.hpp"
#include "vg/detect/blob_detector.hpp"

namespace vg::app {

struct LaserOptions {
  int calibration_frames{10};
  int spot_threshold{200};  // the laser spot saturates the sensor; the screen image does not
  double max_spot_area_px{400};
};

// The screen's outer corners (TL, TR, BR, BL, camera px) in an image of the bright screen;
// nullopt when no convex quadrilateral covering a fair part of the image is found.
std::optional<std::array<cv::Point2d, 4>> find_screen_corners(const cv::Mat& bright);

class LaserPipeline final : public ModePipeline {
 public:
  LaserPipeline(const DeviceOptions& device, std::optional<calib::CameraModel> camera,
                LaserOptions options = {});
  publish::SampleBatch process(const Frame& frame, Overlay& overlay) override;

  bool calibrated() const noexcept { return have_homography_; }

 private:
  DeviceOptions device_;
  LaserOptions options_;
  detect::BlobDetector detector_;
  cv::Mat accumulated_;  // CV_32F sum of the calibration frames
  int accumulated_frames_{0};
  std::array<cv::Point2d, 4> corners_{};
  cv::Matx33d homography_{};  // camera px -> screen px
  bool have_homography_{false};
  std::vector<cv::Point> screen_polygon_;
};

}  // namespace vg::app
