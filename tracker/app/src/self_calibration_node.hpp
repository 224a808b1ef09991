#pragma once
// vg-tracker --self-calibrate FILE (mouse6d, no camera file): tracks as the mouse6d node does
// (the --fov pinhole) and meanwhile collects views of the LED pattern
// (calib::PatternViewCollector). Once they make a steady fit (kReadyViews views over
// kReadyCells of the 48 coverage cells) the fit (calib::calibrate_from_views) runs on its own
// thread while tracking goes on; when it is done the node writes FILE and tracks with the
// calibrated lens from the next frame on. A run that ends first (end of the source,
// --duration, a signal) is calibrated with what it gave; when that does not suffice, the node
// fails with calib::CalibrationError saying what to do (exit 4, nothing written). The preview
// shows the coverage and the progress.
#include <future>
#include <memory>
#include <string>

#include "device_node.hpp"
#include "vg/calib/pattern_views.hpp"
#include "vg/calib/self_calibration.hpp"
#include "vg/device/mouse6d_processor.hpp"

namespace vg::app {

class SelfCalibrationNode final : public DeviceNodeBase {
 public:
  static constexpr int kReadyViews = 150;
  static constexpr int kReadyCells = 30;
  // Views in the online fit: half of vg-calibrate's 80 costs a quarter of the CPU time
  // (about 1.5 s against 10 s here) for the same focal length within 0.05 %.
  static constexpr int kFitViews = 40;

  SelfCalibrationNode(std::string name, DeviceOptions options,
                      device::Mouse6dProcessing processing);
  ~SelfCalibrationNode() override;

  publish::SampleBatch track(const Frame& frame, device::Overlay& overlay) override;

 protected:
  // The source ended, --duration passed or a signal stopped the run: calibrates with the
  // views so far if not done yet (waits for a fit under way).
  void on_finish() override;

 private:
  void start_fit();                // throws CalibrationError when the views do not suffice
  void adopt_fit(bool finishing);  // throws CalibrationError when the fit failed
  device::Overlay::Coverage coverage() const;

  DeviceOptions options_;
  device::Mouse6dProcessing processing_;
  std::unique_ptr<device::Mouse6dProcessor> processor_;
  calib::PatternViewCollector collector_;
  calib::SelfCalibrationRules rules_;
  std::future<calib::PatternCalibration> fit_;
  std::size_t next_fit_views_{kReadyViews};  // views before the next fit (50 more after a failure)
  std::string result_;                       // what was written, once done
  std::int64_t next_frame_{0};               // the index after the last frame tracked
};

}  // namespace vg::app
