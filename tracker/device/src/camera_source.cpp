#include "vg/device/camera_source.hpp"

#include "vg/calib/camera_file.hpp"
#include "vg/device/device_error.hpp"

namespace vg::device {

CameraSource CameraSource::from_fov(double fov_deg) {
  CameraSource s;
  s.fov_deg = fov_deg;
  return s;
}

CameraSource CameraSource::from_model(calib::CameraModel model, std::string name) {
  CameraSource s;
  s.calibrated = std::move(model);
  s.name = std::move(name);
  return s;
}

calib::CameraModel camera_for_frame(const CameraSource& source, int width, int height) {
  if (source.calibrated) {
    try {
      calib::check_image_size(*source.calibrated, width, height, source.name);
    } catch (const calib::CameraFileError& e) {
      throw DeviceError(e.what());
    }
    return *source.calibrated;
  }
  return calib::camera_from_fov(source.fov_deg, width, height);
}

}  // namespace vg::device
