#include "vg/calib/calibrator.hpp"

#include <cmath>

#include <opencv2/calib3d.hpp>

namespace vg::calib {

bool Calibrator::add_view(const cv::Mat& grey, const std::string& name) {
  if (image_points_.empty() && image_size_.area() == 0) image_size_ = grey.size();
  if (grey.size() != image_size_)
    throw CalibrationError(name + ": image is " + std::to_string(grey.cols) + "x" +
                           std::to_string(grey.rows) + ", the first was " +
                           std::to_string(image_size_.width) + "x" +
                           std::to_string(image_size_.height));
  auto points = find_board(grey, board_);
  if (!points) return false;
  image_points_.push_back(std::move(*points));
  names_.push_back(name);
  return true;
}

CalibrationResult Calibrator::calibrate(const CalibrationOptions& options) const {
  if (image_points_.size() < 3)
    throw CalibrationError("calibration needs the board in at least 3 views, found it in " +
                           std::to_string(image_points_.size()));
  const std::vector<std::vector<cv::Point3f>> object_points(image_points_.size(),
                                                            board_points(board_));
  CalibrationResult result =
      calibrate_from_points(object_points, image_points_, image_size_, options);
  result.view_names = names_;
  return result;
}

CalibrationResult calibrate_from_points(const std::vector<std::vector<cv::Point3f>>& object_points,
                                        const std::vector<std::vector<cv::Point2f>>& image_points,
                                        cv::Size image_size, const CalibrationOptions& options) {
  if (object_points.size() != image_points.size() || object_points.size() < 3)
    throw CalibrationError("calibration needs at least 3 views with matching point lists");
  int flags = 0;
  if (options.fix_k3) flags |= cv::CALIB_FIX_K3;
  if (options.fix_k2) flags |= cv::CALIB_FIX_K2;
  if (options.zero_tangential) flags |= cv::CALIB_ZERO_TANGENT_DIST;
  if (options.fix_aspect) flags |= cv::CALIB_FIX_ASPECT_RATIO;
  cv::Mat k = cv::Mat::eye(3, 3, CV_64F);
  cv::Mat dist;
  std::vector<cv::Mat> rvecs, tvecs;
  double rms_px = 0;
  try {
    rms_px =
        cv::calibrateCamera(object_points, image_points, image_size, k, dist, rvecs, tvecs, flags);
  } catch (const cv::Exception& e) {
    throw CalibrationError(std::string("OpenCV calibration failed: ") + e.err);
  }
  CalibrationResult result = [&] {
    try {
      return CalibrationResult{
          camera::CameraModel::from_opencv(k, dist, image_size), rms_px, {}, {}};
    } catch (const camera::CameraError& e) {
      throw CalibrationError(std::string("OpenCV calibration gave no camera: ") + e.what());
    }
  }();
  for (std::size_t i = 0; i < image_points.size(); ++i) {
    std::vector<cv::Point2f> projected;
    cv::projectPoints(object_points[i], rvecs[i], tvecs[i], k, dist, projected);
    double sum = 0;
    for (std::size_t j = 0; j < projected.size(); ++j) {
      const cv::Point2f d = projected[j] - image_points[i][j];
      sum += d.dot(d);
    }
    result.per_view_rms_px.push_back(std::sqrt(sum / static_cast<double>(projected.size())));
  }
  return result;
}

}  // namespace vg::calib
