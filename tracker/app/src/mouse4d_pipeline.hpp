#pragma once
// 4-DOF mouse (thesis chapter 4): blobs -> the LED pair -> X, Y, Z and roll.
#include <memory>
#include <optional>

#include "mode_pipeline.hpp"
#include "vg/detect/blob_detector.hpp"
#include "vg/filter/pose_filter.hpp"
#include "vg/pose4/device.hpp"
#include "vg/pose4/pose4_estimator.hpp"

namespace vg::app {

// A 4-DOF device file (YAML): baseline_mm (100), marked (none | A | B), cue (peak | area),
// led_diameter_mm (0 = unknown). Throws InputError naming the file and key.
pose4::Device4 load_device4(const std::string& path);

class Mouse4dPipeline final : public ModePipeline {
 public:
  Mouse4dPipeline(const DeviceOptions& device, std::optional<calib::CameraModel> camera);
  publish::SampleBatch process(const Frame& frame, Overlay& overlay) override;

 private:
  void init(int width, int height);

  DeviceOptions options_;
  std::optional<calib::CameraModel> camera_file_;
  pose4::Device4 device_;
  detect::BlobDetector detector_;
  std::unique_ptr<pose4::Pose4Estimator> estimator_;
  std::unique_ptr<filter::PoseFilter> filter_;
  int width_{0}, height_{0};
};

}  // namespace vg::app
