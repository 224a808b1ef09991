#pragma once
// The camera file (docs/design.md 6): OpenCV FileStorage YAML as OpenCV's calibration sample writes
// it (camera_matrix, distortion_coefficients, image_width, image_height), or ROS camera_info
// YAML. Every problem is a CameraFileError whose message names the file and the key.
// The one reader and the one writer of the format: vg-tracker reads camera files here,
// vg-calibrate and vg-synth write them here.
#include <optional>
#include <stdexcept>
#include <string>

#include "vg/camera/camera_model.hpp"

namespace vg::camera {

class CameraFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The model, its distortion checked by distortion_problem (distortion_check.hpp).
CameraModel read_camera_file(const std::string& path);

// Throws CameraFileError when the file was made for another image size than the source gives.
void check_image_size(const CameraModel& model, int width, int height, const std::string& path);

struct CalibrationInfo {
  double rms_px{0};
  int views{0};
  std::string board;  // "chessboard 9x6 25 mm"
};

// Writes OpenCV FileStorage YAML through a temporary file renamed into place, so a failure
// never leaves a half-written camera file.
void write_camera_file(const std::string& path, const CameraModel& model,
                       const std::optional<CalibrationInfo>& info = std::nullopt);

}  // namespace vg::camera
