#include "self_calibration_node.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>

#include "mouse6d_node.hpp"
#include "vg/camera/camera_file.hpp"

namespace vg::app {

SelfCalibrationNode::SelfCalibrationNode(std::string name, DeviceOptions options,
                                         device::Mouse6dProcessing processing)
    : DeviceNodeBase(std::move(name)),
      options_(std::move(options)),
      processing_(std::move(processing)),
      processor_(std::make_unique<device::Mouse6dProcessor>(camera_source(options_), processing_)),
      collector_(processing_.pattern, options_.fov_deg) {
  rules_.max_views = kFitViews;
}

SelfCalibrationNode::~SelfCalibrationNode() {
  if (fit_.valid()) fit_.wait();
}

publish::SampleBatch SelfCalibrationNode::track(const Frame& frame, device::Overlay& overlay) {
  auto result = processor_->process(frame);
  overlay = std::move(result.overlay);
  next_frame_ = frame.index + 1;
  if (fit_.valid()) {
    if (fit_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
      try {
        adopt_fit(false);
      } catch (const calib::CalibrationError& e) {
        std::cerr << "vg-tracker: self-calibration: the fit failed (" << e.what()
                  << "); collecting 50 more views\n";
        next_fit_views_ = collector_.views().size() + 50;
      }
    }
  } else if (result_.empty()) {
    collector_.add(frame);
    if (collector_.views().size() >= next_fit_views_ &&
        collector_.coverage().cells_covered() >= kReadyCells)
      start_fit();
  }
  overlay.coverage = coverage();
  return samples_of(options_, result);
}

void SelfCalibrationNode::on_finish() {
  if (!result_.empty()) return;
  if (!fit_.valid()) start_fit();
  adopt_fit(true);
}

void SelfCalibrationNode::start_fit() {
  std::cerr << "vg-tracker: self-calibration: " << collector_.views().size() << " views in "
            << collector_.frames_seen() << " frames; image coverage ("
            << collector_.coverage().cells_covered() << " of "
            << calib::kCoverageCols * calib::kCoverageRows << " cells):\n"
            << collector_.coverage().picture();
  fit_ = std::async(std::launch::async, [views = calib::views_to_fit(collector_, rules_),
                                         size = collector_.image_size(), rules = rules_] {
    return calib::calibrate_from_views(views, size, rules.options,
                                       static_cast<std::size_t>(rules.min_views));
  });
}

void SelfCalibrationNode::adopt_fit(bool finishing) {
  const calib::PatternCalibration c = fit_.get();
  const camera::CameraModel& m = c.result.model;
  camera::write_camera_file(
      options_.self_calibrate, m,
      camera::CalibrationInfo{c.result.rms_px, static_cast<int>(c.views_used),
                              "6-DOF LED pattern (vg-tracker --self-calibrate)"});
  char line[160];
  std::snprintf(line, sizeof line, "fx %.2f fy %.2f cx %.2f cy %.2f k1 %.4f k2 %.4f, RMS %.3f px",
                m.fx(), m.fy(), m.cx(), m.cy(), m.distortion()[0], m.distortion()[1],
                c.result.rms_px);
  result_ = line;
  std::cerr << "vg-tracker: self-calibration: " << result_ << " from " << c.views_used << " views ("
            << c.views_dropped << " dropped); wrote " << options_.self_calibrate
            << (finishing ? std::string()
                          : "; tracking with it from frame " + std::to_string(next_frame_) + " on")
            << '\n';
  processor_ = std::make_unique<device::Mouse6dProcessor>(
      device::CameraSource::from_model(m, options_.self_calibrate), processing_);
}

device::Overlay::Coverage SelfCalibrationNode::coverage() const {
  device::Overlay::Coverage c;
  c.cols = calib::kCoverageCols;
  c.rows = calib::kCoverageRows;
  const auto& cells = collector_.coverage().leds_in_cell;
  c.leds_in_cell.assign(cells.begin(), cells.end());
  const auto n_views = std::to_string(collector_.views().size());
  const auto n_cells = std::to_string(collector_.coverage().cells_covered());
  if (!result_.empty())
    c.caption = "self-calibrated: " + result_;
  else if (fit_.valid())
    c.caption = "self-calibration: fitting (" + n_views + " views, " + n_cells + " cells)...";
  else
    c.caption = "self-calibration: " + n_views + "/" + std::to_string(kReadyViews) + " views, " +
                n_cells + "/" + std::to_string(kReadyCells) + " cells: move into the dark cells";
  return c;
}

}  // namespace vg::app
