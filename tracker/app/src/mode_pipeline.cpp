#include "mode_pipeline.hpp"

#include "laser_pipeline.hpp"
#include "mouse4d_pipeline.hpp"
#include "mouse6d_pipeline.hpp"
#include "vg/calib/camera_file.hpp"
#include "vg/filter/pose_filter_factory.hpp"

namespace vg::app {

calib::CameraModel camera_for_frame(const DeviceOptions& device,
                                    const std::optional<calib::CameraModel>& file, int width,
                                    int height) {
  if (file) {
    try {
      calib::check_image_size(*file, width, height, device.camera_file);
    } catch (const calib::CameraFileError& e) {
      throw InputError(e.what());
    }
    return *file;
  }
  return calib::camera_from_fov(device.fov_deg, width, height);
}

std::unique_ptr<filter::PoseFilter> make_filter(const DeviceOptions& device) {
  return filter::make_pose_filter(device.filter == FilterKind::OneEuro ? "oneeuro" : "none");
}

std::unique_ptr<ModePipeline> make_pipeline(const DeviceOptions& device) {
  std::optional<calib::CameraModel> camera;
  if (!device.camera_file.empty()) {
    try {
      camera = calib::read_camera_file(device.camera_file);
    } catch (const calib::CameraFileError& e) {
      throw InputError(e.what());
    }
  }
  switch (device.mode) {
    case Mode::Mouse4d:
      return std::make_unique<Mouse4dPipeline>(device, camera);
    case Mode::Mouse6d:
      return std::make_unique<Mouse6dPipeline>(device, camera);
    case Mode::Laser:
      return std::make_unique<LaserPipeline>(device, camera);
  }
  throw InputError("unknown mode");
}

}  // namespace vg::app
