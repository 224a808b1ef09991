#pragma once
// Collects views of a calibration board and runs OpenCV's calibration (Zhang's method).
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vg/calib/calibration_board.hpp"
#include "vg/camera/camera_model.hpp"

namespace vg::calib {

struct CalibrationOptions {
  bool fix_k3{true};  // k1 k2 p1 p2 only: enough for webcams, steadier with few views
  bool fix_k2{false};  // k1 only (k2 = 0)
  bool zero_tangential{false};
  bool fix_aspect{false};
};

struct CalibrationResult {
  camera::CameraModel model;
  double rms_px{0};  // RMS reprojection error over every point
  std::vector<double> per_view_rms_px;
  std::vector<std::string> view_names;
};

class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// OpenCV's calibrateCamera on given correspondences (one vector per view); also used on
// measured corner data. Throws CalibrationError.
CalibrationResult calibrate_from_points(const std::vector<std::vector<cv::Point3f>>& object_points,
                                        const std::vector<std::vector<cv::Point2f>>& image_points,
                                        cv::Size image_size,
                                        const CalibrationOptions& options = {});

class Calibrator {
 public:
  explicit Calibrator(BoardSpec board) : board_(board) {}

  // Looks for the board; false (view not used) when not found. The first image fixes the
  // image size; an image of another size throws CalibrationError.
  bool add_view(const cv::Mat& grey, const std::string& name);
  std::size_t views() const { return image_points_.size(); }

  // Needs at least 3 views; throws CalibrationError otherwise or when OpenCV fails.
  CalibrationResult calibrate(const CalibrationOptions& options = {}) const;

 private:
  BoardSpec board_;
  cv::Size image_size_;
  std::vector<std::vector<cv::Point2f>> image_points_;
  std::vector<std::string> names_;
};

}  // namespace vg::calib
