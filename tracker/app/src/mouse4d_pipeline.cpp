#include "mouse4d_pipeline.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "vg/pose4/pinhole_model.hpp"
#include "vg/pose4/thesis_model.hpp"

namespace vg::app {
namespace {

detect::DetectParams params_for(const DeviceOptions& d) {
  detect::DetectParams p;
  p.threshold = d.threshold >= 0 ? d.threshold : 50;
  p.min_area = 2;
  p.max_targets = 64;
  return p;
}

}  // namespace

pose4::Device4 load_device4(const std::string& path) {
  pose4::Device4 d;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError("device file " + path + " cannot be read");
  } catch (const YAML::Exception& e) {
    throw InputError("device file " + path + ": not valid YAML (" + e.msg + ")");
  }
  if (!root.IsMap()) throw InputError("device file " + path + ": must be a YAML map");
  try {
    for (const auto& kv : root) {
      const auto key = kv.first.as<std::string>();
      if (key == "baseline_mm") {
        d.baseline_m = kv.second.as<double>() / 1000.0;
      } else if (key == "marked") {
        const auto v = kv.second.as<std::string>();
        if (v == "none")
          d.marked = pose4::MarkedLed::None;
        else if (v == "A")
          d.marked = pose4::MarkedLed::A;
        else if (v == "B")
          d.marked = pose4::MarkedLed::B;
        else
          throw InputError("device file " + path + ": marked must be none, A or B");
      } else if (key == "cue") {
        const auto v = kv.second.as<std::string>();
        if (v == "peak")
          d.cue = pose4::MarkCue::Peak;
        else if (v == "area")
          d.cue = pose4::MarkCue::Area;
        else
          throw InputError("device file " + path + ": cue must be peak or area");
      } else if (key == "led_diameter_mm") {
        d.led_diameter_m = kv.second.as<double>() / 1000.0;
      } else if (key != "name") {
        throw InputError("device file " + path + ": unknown key '" + key +
                         "' (baseline_mm, marked, cue, led_diameter_mm)");
      }
    }
  } catch (const YAML::Exception&) {
    throw InputError("device file " + path + ": a value has the wrong type");
  }
  if (!(d.baseline_m > 0) || !std::isfinite(d.baseline_m))
    throw InputError("device file " + path + ": baseline_mm must be positive");
  return d;
}

Mouse4dPipeline::Mouse4dPipeline(const DeviceOptions& device,
                                 std::optional<calib::CameraModel> camera)
    : options_(device),
      camera_file_(std::move(camera)),
      detector_(params_for(device)),
      filter_(make_filter(device)) {
  if (!device.device_file.empty()) device_ = load_device4(device.device_file);
}

void Mouse4dPipeline::init(int width, int height) {
  const calib::CameraModel cam = camera_for_frame(options_, camera_file_, width, height);
  std::shared_ptr<const pose4::Pose4Model> model;
  if (camera_file_) {
    pose4::CameraModel pc;
    pc.width = width;
    pc.height = height;
    pc.camera_matrix = cam.camera_matrix;
    pc.distortion = cam.distortion;
    model = std::make_shared<pose4::PinholeModel>(pc, device_.baseline_m);
  } else {
    // Thesis eq. 4.1.1-4.1.3: only the horizontal FOV is known.
    model = std::make_shared<pose4::ThesisModel>(
        width, height, options_.fov_deg * std::numbers::pi / 180.0, device_.baseline_m);
  }
  estimator_ = std::make_unique<pose4::Pose4Estimator>(model, device_);
  width_ = width;
  height_ = height;
}

publish::SampleBatch Mouse4dPipeline::process(const Frame& frame, Overlay& overlay) {
  if (!estimator_ || frame.image.cols != width_ || frame.image.rows != height_)
    init(frame.image.cols, frame.image.rows);
  const detect::Detections found = detector_.detect(frame.image);
  std::vector<pose4::Spot> spots;
  for (const auto& t : found.targets) {
    spots.push_back({t.centre, static_cast<double>(t.area), static_cast<double>(t.peak)});
    overlay.targets.push_back(t.centre);
  }
  const pose4::Result r = estimator_->estimate(spots);

  record::Pose4Sample s;
  s.header.device = options_.device_id;
  s.header.frame = frame.index;
  s.header.capture_ns = frame.capture_ns;
  s.leds = r.quality.plausible_leds;
  if (r.pose) {
    s.state = record::TrackingState::Tracking;
    s.position_m =
        std::array<double, 3>{r.pose->position_m[0], r.pose->position_m[1], r.pose->position_m[2]};
    s.roll_deg = r.pose->roll_rad * 180.0 / std::numbers::pi;
    overlay.state = "tracking";
    if (r.spot_index[0] >= 0) overlay.labels.emplace_back("A", spots[r.spot_index[0]].centroid);
    if (r.spot_index[1] >= 0) overlay.labels.emplace_back("B", spots[r.spot_index[1]].centroid);
  } else {
    s.state = record::TrackingState::Lost;
    filter_->reset();
    overlay.state = "lost: " + std::string(pose4::to_string(r.reason));
  }
  return {s};
}

}  // namespace vg::app
