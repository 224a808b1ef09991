#include "mouse6d_pipeline.hpp"

#include <algorithm>

#include <numbers>

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>

#include "vg/pose6/rotation.hpp"

namespace vg::app {
namespace {

detect::DetectParams params_for(const DeviceOptions& d) {
  detect::DetectParams p;
  p.threshold = d.threshold >= 0 ? d.threshold : 50;
  p.min_area = 2;
  p.max_targets = 64;
  return p;
}

identify::Pattern pattern_for(const DeviceOptions& d) {
  if (d.device_file.empty()) return identify::default_pattern();
  try {
    return identify::load_pattern(d.device_file);
  } catch (const std::exception& e) {
    throw InputError(e.what());
  }
}

}  // namespace

Mouse6dPipeline::Mouse6dPipeline(const DeviceOptions& device,
                                 std::optional<calib::CameraModel> camera)
    : options_(device),
      camera_file_(std::move(camera)),
      pattern_(pattern_for(device)),
      detector_(params_for(device)),
      filter_(make_filter(device)) {}

void Mouse6dPipeline::init(int width, int height) {
  camera_ = camera_for_frame(options_, camera_file_, width, height);
  identify::CameraHint hint;
  hint.principal_point = {camera_.cx(), camera_.cy()};
  const double f = 0.5 * (camera_.fx() + camera_.fy());
  hint.min_focal_px = 0.5 * f;
  hint.max_focal_px = 2.0 * f;
  identifier_ = std::make_unique<identify::Identifier>(pattern_, identify::IdentifyRules{}, hint);
  const cv::Mat dist =
      camera_.distortion.empty() ? cv::Mat() : cv::Mat(camera_.distortion, true).reshape(1, 1);
  auto model = pose6::CameraModel::create(cv::Mat(camera_.camera_matrix), dist);
  if (!model) throw InputError("camera model: " + model.error());
  solver_ = std::make_unique<pose6::CalibratedPoseSolver>(model.value());
  if (options_.autocal)
    autocal_ = std::make_unique<pose6::AutocalPoseSolver>(
        pose6::AutocalPoseSolver::options_for_image(width, height));
  width_ = width;
  height_ = height;
}

publish::SampleBatch Mouse6dPipeline::process(const Frame& frame, Overlay& overlay) {
  if (!solver_ || frame.image.cols != width_ || frame.image.rows != height_)
    init(frame.image.cols, frame.image.rows);
  const detect::Detections found = detector_.detect(frame.image);
  std::vector<identify::Blob> blobs;
  for (const auto& t : found.targets) {
    blobs.push_back({t.centre, static_cast<double>(t.area), static_cast<double>(t.peak)});
    overlay.targets.push_back(t.centre);
  }
  const identify::Identification id = identifier_->identify(blobs);

  record::Pose6Sample s;
  s.header.device = options_.device_id;
  s.header.frame = frame.index;
  s.header.capture_ns = frame.capture_ns;
  s.state = record::TrackingState::Lost;
  s.leds = id.identified() ? id.leds_seen : static_cast<int>(blobs.size());
  overlay.state = "lost: " + std::string(identify::to_string(id.status));

  if (id.identified()) {
    const auto points = identify::labelled_points(pattern_, id, blobs);
    pose6::Correspondences c;
    // Homography corners first (pose6 expects L2..L5 first), then the identification LEDs;
    // the trigger LED is not part of the rigid pattern's pose evidence.
    for (const auto& p : points) overlay.labels.emplace_back(std::string(p.name), p.image_px);
    for (int pass = 0; pass < 2; ++pass)
      for (const auto& p : points) {
        if (p.role == identify::LedRole::Trigger) continue;
        if ((pass == 0) != (p.role == identify::LedRole::Corner)) continue;
        c.model.emplace_back(p.pattern_m.x, p.pattern_m.y);
        c.image.emplace_back(p.image_px.x, p.image_px.y);
      }
    auto pose = autocal_ ? autocal_->solve(c) : solver_->solve(c);
    // Auto-calibration: no pose until the focal length has an estimate.
    if (!pose && autocal_ && !autocal_->focal().estimate())
      s.state = record::TrackingState::Initialising;
    if (pose) {
      pose6::Pose6 p = pose.value();
      // --filter: smooth position and orientation (stamped by the frame's capture time).
      const filter::PoseSample raw{frame.capture_ns, p.position_m, Eigen::Quaterniond(p.rotation)};
      const filter::PoseSample smooth = filter_->apply(raw);
      p.position_m = smooth.position_m;
      p.rotation = smooth.orientation.normalized().toRotationMatrix();
      p.quaternion_wxyz = pose6::quaternion_wxyz_from_rotation(p.rotation);
      p.euler_deg = pose6::euler_xyz_from_rotation(p.rotation) * (180.0 / std::numbers::pi);
      s.state = record::TrackingState::Tracking;
      s.position_m = std::array<double, 3>{p.position_m.x(), p.position_m.y(), p.position_m.z()};
      s.quaternion_wxyz = p.quaternion_wxyz;
      s.euler_deg = std::array<double, 3>{p.euler_deg.x(), p.euler_deg.y(), p.euler_deg.z()};
      s.reproj_px = p.reprojection_rms_px;
      overlay.state = "tracking";
      // Pose axes, 30 mm long, for the preview.
      const double len = 0.03;
      std::vector<cv::Point3d> axes{{0, 0, 0}, {len, 0, 0}, {0, len, 0}, {0, 0, len}};
      cv::Mat r(3, 3, CV_64F);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.at<double>(i, j) = p.rotation(i, j);
      cv::Mat rvec;
      cv::Rodrigues(r, rvec);
      const cv::Vec3d tvec(p.position_m.x(), p.position_m.y(), p.position_m.z());
      std::vector<cv::Point2d> img;
      cv::projectPoints(axes, rvec, tvec, cv::Mat(camera_.camera_matrix),
                        cv::Mat(camera_.distortion, true), img);
      overlay.axes = std::array<cv::Point2d, 4>{img[0], img[1], img[2], img[3]};
    } else {
      overlay.state =
          (s.state == record::TrackingState::Initialising ? "initialising: " : "lost: ") +
          pose.error();
    }
  }
  if (s.state != record::TrackingState::Tracking) filter_->reset();
  publish::SampleBatch batch{s};
  const std::optional<bool> lit =
      id.identified() ? std::optional<bool>(id.trigger_lit) : std::nullopt;
  if (auto edge = trigger_.update(frame.index, lit)) {
    record::TriggerSample t;
    t.header = s.header;
    t.pressed = edge->pressed;
    batch.push_back(t);
  }
  return batch;
}

}  // namespace vg::app
