#include "vg/device/camera_source.hpp"

#include <numbers>

#include "vg/camera/camera_file.hpp"
#include "vg/device/device_error.hpp"

namespace vg::device {

CameraSource CameraSource::from_fov(double fov_deg) {
  CameraSource s;
  s.fov_deg = fov_deg;
  return s;
}

CameraSource CameraSource::from_model(camera::CameraModel model, std::string name) {
  CameraSource s;
  s.calibrated = std::move(model);
  s.name = std::move(name);
  return s;
}

camera::CameraModel camera_for_frame(const CameraSource& source, int width, int height) {
  if (source.calibrated) {
    try {
      camera::check_image_size(*source.calibrated, width, height, source.name);
    } catch (const camera::CameraFileError& e) {
      throw DeviceError(e.what());
    }
    return *source.calibrated;
  }
  return camera::from_fov(width, height, source.fov_deg * std::numbers::pi / 180.0);
}

}  // namespace vg::device
