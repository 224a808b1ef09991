#pragma once
// Where a device processor's camera model comes from: a calibrated model (a camera file, or
// the synthetic camera's true intrinsics) fixed for one image size, or the thesis's model
// from the horizontal FOV alone, built for the size of the first frame.
#include <optional>
#include <string>

#include "vg/camera/camera_model.hpp"

namespace vg::device {

struct CameraSource {
  std::optional<camera::CameraModel> calibrated;
  std::string name;      // for messages: the camera file's path
  double fov_deg{37.0};  // when not calibrated: camera::from_fov

  static CameraSource from_fov(double fov_deg);
  static CameraSource from_model(camera::CameraModel model, std::string name = "camera model");
};

// The camera for frames of width x height. Throws DeviceError when a calibrated model was
// made for another size.
camera::CameraModel camera_for_frame(const CameraSource& source, int width, int height);

}  // namespace vg::device
