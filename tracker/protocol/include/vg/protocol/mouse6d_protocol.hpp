#pragma once
// The measurement protocol for the 6-DOF mouse (thesis Table 5.1), calibrated mode: the
// synthetic camera renders the default pattern, the tracker's processing (vg::detect blobs ->
// windowed centroid -> vg::identify labelling -> vg::pose6 calibrated pose) runs on the images.
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vg/detect/blob_detector.hpp"
#include "vg/identify/identifier.hpp"
#include "vg/identify/trigger_debouncer.hpp"
#include "vg/pose6/calibrated_pose_solver.hpp"
#include "vg/protocol/mouse4d_protocol.hpp"
#include "vg/protocol/stats.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace vg::protocol {

struct Mouse6dSetup {
  Lens lens{Lens::Distorted};
  int width{640};
  int height{480};
  double hfov_deg{37.0};
  double k1{-0.2};
  double read_noise_dn{2.0};
  std::uint64_t seed{1};

  std::string label() const;
};

synth::Scene mouse6d_scene(const Mouse6dSetup& setup, synth::Motion motion);

struct Mouse6dOutput {
  identify::Identification identification;
  std::optional<pose6::Pose6> pose;  // present only when tracking
  std::string failure;               // why not, when no pose
};

class Mouse6dProcessor {
 public:
  explicit Mouse6dProcessor(const Mouse6dSetup& setup);
  Mouse6dOutput process(const cv::Mat& image);

 private:
  detect::BlobDetector detector_;
  identify::Identifier identifier_;
  pose6::PatternGeometry geometry_;
  cv::Mat k_, dist_;  // the camera (before solver_, which is built from them)
  pose6::CalibratedPoseSolver solver_;
};

struct Accuracy6 {
  ErrorStats x, y, z;     // metres
  ErrorStats rx, ry, rz;  // degrees
  int frames{0};
  int lost{0};
};

// 5 x 5 positions at each depth with the orientation fixed (thesis 1.4.2; Table 5.1 at 30 cm).
synth::GridSpec mouse6d_grid(std::vector<double> depths_m = {0.25, 0.30, 0.35},
                             double angle_deg = 20.0, int frames_per_point = 1);

Accuracy6 measure_accuracy6(const Mouse6dSetup& setup, const synth::GridSpec& grid);

struct TriggerTiming {
  int presses{0}, releases{0};  // edges emitted
  int true_presses{0}, true_releases{0};
  int worst_delay_frames{0};  // emitted frame - first frame showing the change
  int spurious{0};
};
// A moving device whose button is pressed for 30 of every 120 frames.
TriggerTiming measure_trigger(const Mouse6dSetup& setup, int frames, int confirm_frames);

void write_mouse6d_markdown(const std::vector<std::pair<Mouse6dSetup, Accuracy6>>& results,
                            const synth::GridSpec& grid, std::ostream& out,
                            const std::string& command);

}  // namespace vg::protocol
