#pragma once
// 6-DOF mouse (thesis chapter 5): blobs -> which LED is which (L1..L5, Lt) -> planar pose ->
// pose sample, and a trigger sample on every press/release edge of Lt.
#include <memory>
#include <optional>

#include "mode_pipeline.hpp"
#include "vg/detect/blob_detector.hpp"
#include "vg/filter/pose_filter.hpp"
#include "vg/identify/identifier.hpp"
#include "vg/identify/trigger_debouncer.hpp"
#include "vg/pose6/autocal_pose_solver.hpp"
#include "vg/pose6/calibrated_pose_solver.hpp"

namespace vg::app {

class Mouse6dPipeline final : public ModePipeline {
 public:
  // Reads the device file (pattern) now: throws InputError naming it.
  Mouse6dPipeline(const DeviceOptions& device, std::optional<calib::CameraModel> camera);
  publish::SampleBatch process(const Frame& frame, Overlay& overlay) override;

 private:
  void init(int width, int height);

  DeviceOptions options_;
  std::optional<calib::CameraModel> camera_file_;
  identify::Pattern pattern_;
  detect::BlobDetector detector_;
  std::unique_ptr<identify::Identifier> identifier_;
  std::unique_ptr<pose6::CalibratedPoseSolver> solver_;
  std::unique_ptr<pose6::AutocalPoseSolver> autocal_;  // --autocal
  identify::TriggerDebouncer trigger_{2};
  std::unique_ptr<filter::PoseFilter> filter_;
  calib::CameraModel camera_;
  int width_{0}, height_{0};
};

}  // namespace vg::app
