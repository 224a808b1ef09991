#include "vg/device/mouse6d_processor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "vg/detect/windowed_centroid.hpp"
#include "vg/device/device_error.hpp"
#include "vg/device/led_detect_params.hpp"
#include "vg/filter/pose_filter_factory.hpp"
#include "vg/identify/quad_homography.hpp"
#include "vg/pose6/rotation.hpp"
#include "whole_frame_search.hpp"

#include "roi_window.hpp"

namespace vg::device {

Mouse6dProcessing default_mouse6d_processing() {
  Mouse6dProcessing p;
  p.detect = default_led_detect_params();
  return p;
}

Mouse6dProcessor::Mouse6dProcessor(CameraSource camera, Mouse6dProcessing config)
    : config_(std::move(config)),
      camera_source_(std::move(camera)),
      detector_(config_.detect),
      trigger_(config_.trigger_confirm_frames),
      filter_(filter::make_pose_filter(config_.filter)) {
  // Checks the pattern and rules now rather than on the first frame.
  if (const std::string problem = detect::fragment_rules_problem(config_.fragments);
      !problem.empty())
    throw std::invalid_argument("Mouse6dProcessor: " + problem);
  identifier_ = std::make_unique<identify::Identifier>(config_.pattern, config_.identify);
}

void Mouse6dProcessor::ensure_camera(int width, int height) {
  if (width <= 0 || height <= 0) return;
  if (camera_ && camera_->width() == width && camera_->height() == height) return;
  const camera::CameraModel cam = camera_for_frame(camera_source_, width, height);
  identify::CameraHint hint;
  hint.principal_point = {cam.cx(), cam.cy()};
  const double f = 0.5 * (cam.fx() + cam.fy());
  hint.min_focal_px = config_.min_focal_factor * f;
  hint.max_focal_px = config_.max_focal_factor * f;
  identifier_ = std::make_unique<identify::Identifier>(config_.pattern, config_.identify, hint);
  solver_ = std::make_unique<pose6::CalibratedPoseSolver>(cam, config_.calibrated);
  if (config_.autocal)
    autocal_ = std::make_unique<pose6::AutocalPoseSolver>(
        config_.autocal_options ? *config_.autocal_options
                                : pose6::AutocalPoseSolver::options_for_image(width, height));
  camera_ = cam;
}

int Mouse6dProcessor::refine_centre(const cv::Mat& image, detect::Target& b, int background_hint,
                                    double& sigma_px) const {
  sigma_px = kCentroidSigmaPx;
  if (config_.centre == CentreRefinement::SpotFit) {
    if (const auto fit = detect::fit_spot(image, b.centre, b.area, config_.spot_fit)) {
      b.centre = fit->centre;
      sigma_px = std::max(kMinCentreSigmaPx, std::max(fit->sigma_u_px, fit->sigma_v_px));
      return -1;
    }
  }
  if (config_.centre != CentreRefinement::Detector)
    if (const auto c = detect::windowed_centroid_with_background(
            image, b.centre, b.area, background_hint, config_.centroid)) {
      b.centre = c->centre;
      return c->background;
    }
  return -1;
}

std::vector<detect::Target> Mouse6dProcessor::find_blobs(const cv::Mat& image, Mouse6dResult& out) {
  const detect::Detections found = detail::search_whole_frame(
      detector_, config_.detect, image, config_.adaptive_threshold, config_.adaptive_k);
  out.blobs_found = found.found;
  out.blobs_dropped = found.found - found.targets.size();
  std::vector<detect::Target> blobs(found.targets.begin(), found.targets.end());
  detect::remove_fragments(blobs, config_.fragments);
  blob_background_.clear();
  blob_sigma_px_.clear();
  int hint = -1;  // the LEDs of one frame mostly share their background
  for (detect::Target& b : blobs) {
    double sigma_px = 0;
    const int background = refine_centre(image, b, hint, sigma_px);
    if (background >= 0) hint = background;
    blob_background_.push_back(background);
    blob_sigma_px_.push_back(sigma_px);
  }
  return blobs;
}

namespace {

using detail::cut_by;
using detail::norm;
using detail::predict;

}  // namespace

bool Mouse6dProcessor::find_blobs_roi(const cv::Mat& image, double dt_s,
                                      std::vector<detect::Target>& blobs) {
  blobs.clear();
  blobs.reserve(tracks_.size());
  blob_background_.clear();
  blob_sigma_px_.clear();
  expected_.assign(config_.pattern.leds().size(), -1);
  if (image.empty() || image.type() != CV_8UC1) return false;
  const cv::Size size(image.cols, image.rows);
  const cv::Rect frame_rect(0, 0, size.width, size.height);
  const auto& leds = config_.pattern.leds();
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    const LedTrack& tr = tracks_[i];
    // A corner, or an identification LED seen last frame, must be found again; the others
    // (the trigger, or an LED that was hidden) are looked for but may be missing.
    const bool required = leds[i].role == identify::LedRole::Corner ||
                          (tr.seen && leds[i].role == identify::LedRole::Identification);
    const detail::Prediction p = predict(tr.position, tr.velocity, tr.radius_px, dt_s,
                                         config_.roi.margin_px, config_.roi.max_speed_px_s);
    const cv::Point2d predicted = p.centre;
    const cv::Rect window =
        detail::window_around(predicted, detail::half_size(p.reach_px)) & frame_rect;
    if (window.empty()) {
      if (required) return false;
      continue;
    }
    const detect::Detections d = detector_.detect(image, window);
    if (!d.ok()) return false;
    const detect::Target* best = nullptr;
    double best_dist = 0;
    for (const detect::Target& t : d.targets) {
      const double dist = norm(t.centre - predicted);
      if (!best || dist < best_dist) best = &t, best_dist = dist;
    }
    if (!best) {
      if (required) return false;
      continue;  // e.g. the trigger LED while the button is up
    }
    if (cut_by(best->bbox, window, size)) return false;  // the window was too small
    detect::Target b = *best;
    for (const auto& other : blobs)
      if (norm(other.centre - b.centre) < 1.0) return false;  // two windows, one spot
    double sigma_px = 0;
    blob_background_.push_back(refine_centre(image, b, tr.background, sigma_px));
    blob_sigma_px_.push_back(sigma_px);
    expected_[i] = static_cast<int>(blobs.size());
    blobs.push_back(b);
  }
  return true;
}

void Mouse6dProcessor::prefetch_windows(const cv::Mat& image, double dt_s) const {
  if (image.empty() || image.type() != CV_8UC1) return;
  for (const LedTrack& tr : tracks_) {
    const detail::Prediction p = predict(tr.position, tr.velocity, tr.radius_px, dt_s,
                                         config_.roi.margin_px, config_.roi.max_speed_px_s);
    const cv::Point2d predicted = p.centre;
    // The window (as find_blobs_roi makes it) and the windowed centroid's patch around a spot
    // of this radius (detect::windowed_centroid's default window: 0.35 x the diameter).
    const double window = p.reach_px;
    const double sigma = std::max(0.8, 0.7 * std::max(tr.radius_px - 1, 0.0));
    const double reach = std::max(window, 4 * sigma + 3);  // its ring: 4 sigma + 2
    if (!std::isfinite(predicted.x) || !std::isfinite(predicted.y) || !(reach < 200)) continue;
    const int x0 = std::max(0, static_cast<int>(predicted.x - reach));
    const int x1 = std::min(image.cols - 1, static_cast<int>(predicted.x + reach) + 1);
    const int y0 = std::max(0, static_cast<int>(predicted.y - reach));
    const int y1 = std::min(image.rows - 1, static_cast<int>(predicted.y + reach) + 1);
    for (int y = y0; y <= y1 && x0 <= x1; ++y) {
      const std::uint8_t* row = image.ptr<std::uint8_t>(y);
      for (int x = x0; x <= x1; x += 64) __builtin_prefetch(row + x);
      __builtin_prefetch(row + x1);
    }
  }
}

void Mouse6dProcessor::expect_from_tracks(const std::vector<detect::Target>& blobs, double dt_s) {
  expected_.assign(config_.pattern.leds().size(), -1);
  if (tracks_.size() != expected_.size()) return;
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    const LedTrack& tr = tracks_[i];
    const cv::Point2d predicted = tr.position + tr.velocity * dt_s;
    double best = norm(tr.velocity) * dt_s + tr.radius_px + config_.roi.margin_px;
    for (std::size_t b = 0; b < blobs.size(); ++b) {
      const double d = norm(blobs[b].centre - predicted);
      if (d < best) best = d, expected_[i] = static_cast<int>(b);
    }
  }
}

void Mouse6dProcessor::update_tracks(const Mouse6dResult& out, double dt_s) {
  if (!out.tracking() || !out.raw_pose) {
    tracks_.clear();
    return;
  }
  const auto& leds = config_.pattern.leds();
  const bool had = tracks_.size() == leds.size();
  std::vector<LedTrack> next(leds.size());
  // Velocities of the LEDs seen in both frames; an LED seen again moves with them.
  cv::Point2d mean_velocity(0, 0);
  double mean_radius = 0;
  int seen = 0, moving = 0;
  for (std::size_t i = 0; i < leds.size(); ++i) {
    const int b = out.identification.blob_of_led[i];
    if (b < 0 || b >= static_cast<int>(out.blobs.size())) continue;
    LedTrack& tr = next[i];
    tr.seen = true;
    tr.position = out.blobs[static_cast<std::size_t>(b)].centre;
    tr.radius_px = std::sqrt(out.blobs[static_cast<std::size_t>(b)].area / std::numbers::pi) + 1;
    if (blob_background_.size() == out.blobs.size())
      tr.background = blob_background_[static_cast<std::size_t>(b)];
    mean_radius += tr.radius_px;
    ++seen;
    if (had && tracks_[i].seen && dt_s > 0) {
      tr.velocity = (tr.position - tracks_[i].position) / dt_s;
      mean_velocity += tr.velocity;
      ++moving;
    }
  }
  if (seen == 0) {
    tracks_.clear();
    return;
  }
  if (moving > 0) mean_velocity /= moving;
  mean_radius /= seen;
  for (std::size_t i = 0; i < leds.size(); ++i)
    if (next[i].seen && !(had && tracks_[i].seen)) next[i].velocity = mean_velocity;
  // LEDs not seen: where the pose puts them, moving with the others.
  const pose6::Pose6& pose = *out.raw_pose;
  for (std::size_t i = 0; i < leds.size(); ++i) {
    LedTrack& tr = next[i];
    if (tr.seen) continue;
    const Eigen::Vector3d p =
        pose.rotation * Eigen::Vector3d(leds[i].position_m.x, leds[i].position_m.y, 0) +
        pose.position_m;
    if (!(p.z() > 0)) continue;
    Eigen::Vector2d uv;
    if (autocal_) {
      const cv::Point2d q =
          identify::apply(out.identification.image_from_pattern, leds[i].position_m)
              .value_or(cv::Point2d(-1e9, -1e9));
      uv = {q.x, q.y};
    } else {
      uv = solver_->camera().project(p);
    }
    tr.position = {uv.x(), uv.y()};
    tr.velocity = mean_velocity;
    tr.radius_px = mean_radius;
  }
  tracks_ = std::move(next);
}

identify::Identification Mouse6dProcessor::identify_blobs(
    const std::vector<detect::Target>& blobs) {
  // Each blob undistorted once: for identification, and again by the calibrated pose.
  px_scratch_.resize(blobs.size());
  ideal_scratch_.resize(blobs.size());
  if (!solver_) return identifier_->identify(blobs, expected_);
  const camera::CameraModel& camera = solver_->camera();
  for (std::size_t i = 0; i < blobs.size(); ++i)
    px_scratch_[i] = {blobs[i].centre.x, blobs[i].centre.y};
  camera.undistort_normalised(px_scratch_, ideal_scratch_);
  if (camera.distortion().empty() || blobs.empty()) return identifier_->identify(blobs, expected_);
  // Identification's rigidity test assumes a pinhole: give it undistorted pixels (as
  // cv::undistortPoints(..., P = K) would, through the solver's camera model).
  undistorted_scratch_ = blobs;
  const Eigen::Matrix3d& k = camera.k();
  for (std::size_t i = 0; i < blobs.size(); ++i) {
    const Eigen::Vector2d px = (k * ideal_scratch_[i].homogeneous()).hnormalized();
    undistorted_scratch_[i].centre = {px.x(), px.y()};
  }
  return identifier_->identify(undistorted_scratch_, expected_);
}

pose6::Correspondences Mouse6dProcessor::correspondences(const identify::Identification& id,
                                                         const std::vector<detect::Target>& blobs,
                                                         Overlay& overlay) {
  const auto points = identify::labelled_points(config_.pattern, id, blobs);
  pose6::Correspondences c;
  c.model.reserve(points.size());
  c.image.reserve(points.size());
  overlay.labels.reserve(overlay.labels.size() + points.size());
  ideal_points_.clear();
  for (const auto& p : points) overlay.labels.emplace_back(std::string(p.name), p.image_px);
  auto in_pose = [&](const identify::LabelledPoint& p) {
    return p.role != identify::LedRole::Trigger || config_.trigger_in_pose;
  };
  // An LED cut by the image's edge has its centre pulled inwards (up to a radius); the
  // calibrated pose leaves it out when at least four whole ones remain.
  auto cut = [&](const identify::LabelledPoint& p) {
    const int b = id.blob_of_led[static_cast<std::size_t>(p.led)];
    return camera_ && detail::touches_edge(blobs[static_cast<std::size_t>(b)].bbox,
                                           cv::Rect(0, 0, camera_->width(), camera_->height()));
  };
  const auto whole = std::count_if(points.begin(), points.end(),
                                   [&](const auto& p) { return in_pose(p) && !cut(p); });
  const bool drop_cut = !autocal_ && whole >= 4;
  left_out_.assign(config_.pattern.leds().size(), false);
  for (const auto& p : points)
    if (drop_cut && cut(p)) left_out_[static_cast<std::size_t>(p.led)] = true;
  // Homography corners first (pose6 expects L2..L5 first), then the interior LEDs.
  for (int pass = 0; pass < 2; ++pass)
    for (const auto& p : points) {
      if (!in_pose(p) || left_out_[static_cast<std::size_t>(p.led)]) continue;
      if ((pass == 0) != (p.role == identify::LedRole::Corner)) continue;
      c.model.emplace_back(p.pattern_m.x, p.pattern_m.y);
      c.image.emplace_back(p.image_px.x, p.image_px.y);
      const int b = id.blob_of_led[static_cast<std::size_t>(p.led)];
      if (b >= 0 && static_cast<std::size_t>(b) < ideal_scratch_.size())
        ideal_points_.push_back(ideal_scratch_[static_cast<std::size_t>(b)]);
    }
  return c;
}

std::array<cv::Point2d, 4> Mouse6dProcessor::project_axes(const pose6::Pose6& p) const {
  const double len = config_.axes_length_m;
  const camera::CameraModel& camera = solver_->camera();
  std::array<cv::Point2d, 4> out;
  const std::array<Eigen::Vector3d, 4> axes{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(len, 0, 0),
                                            Eigen::Vector3d(0, len, 0), Eigen::Vector3d(0, 0, len)};
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const Eigen::Vector2d uv = camera.project(p.rotation * axes[i] + p.position_m);
    out[i] = {uv.x(), uv.y()};
  }
  return out;
}

pose6::Expected<pose6::Pose6> Mouse6dProcessor::solve_calibrated(const Frame& frame,
                                                                 const Mouse6dResult& out,
                                                                 const pose6::Correspondences& c) {
  if (ideal_points_.size() != c.image.size()) return solver_->solve(c);
  // Only on blobs from the ROI windows: a full-frame result stays the planar initialisation's,
  // whatever the stamps say about which labelling was expected (a replay gives the same poses).
  if (!roi_blobs_ || !out.identification.tracked || !last_pose_)
    return solver_->solve(c, ideal_points_);
  // The pose predicted at this frame's time: the last one moved on by the last frame-to-frame
  // motion (constant velocity), or the last one itself.
  Eigen::Matrix3d r = last_pose_->rotation;
  Eigen::Vector3d t = last_pose_->position_m;
  // By frame index, not by stamp: a recording replayed with other stamps gives the same poses.
  if (before_last_pose_ && last_pose_->frame > before_last_pose_->frame &&
      frame.index > last_pose_->frame) {
    const double f = static_cast<double>(frame.index - last_pose_->frame) /
                     static_cast<double>(last_pose_->frame - before_last_pose_->frame);
    if (f <= 4) {
      t += f * (last_pose_->position_m - before_last_pose_->position_m);
      const Eigen::Vector3d w = pose6::rotation_vector_from_rotation(
          last_pose_->rotation * before_last_pose_->rotation.transpose());
      r = pose6::rotation_from_rotation_vector(f * w) * last_pose_->rotation;
    }
  }
  return solver_->track(c, ideal_points_, r, t);
}

void Mouse6dProcessor::solve(const Frame& frame, Mouse6dResult& out) {
  const pose6::Correspondences c = correspondences(out.identification, out.blobs, out.overlay);
  auto pose = autocal_ ? autocal_->solve(c) : solve_calibrated(frame, out, c);
  if (!pose) {
    // Auto-calibration: no pose until the focal length has an estimate.
    const bool initialising = autocal_ && !autocal_->focal().estimate();
    out.state = initialising ? TrackingState::Initialising : TrackingState::Lost;
    out.failure = pose.error();
    out.overlay.state = std::string(initialising ? "initialising: " : "lost: ") + out.failure;
    return;
  }
  out.raw_pose = pose.value();
  pose6::Pose6 p = pose.value();
  // --filter: smooth position and orientation (stamped by the frame's capture time).
  const filter::PoseSample raw{frame.capture_ns, p.position_m, Eigen::Quaterniond(p.rotation)};
  const filter::PoseSample smooth = filter_->apply(raw);
  p.position_m = smooth.position_m;
  p.rotation = smooth.orientation.normalized().toRotationMatrix();
  p.quaternion_wxyz = pose6::quaternion_wxyz_from_rotation(p.rotation);
  p.euler_deg = pose6::euler_xyz_from_rotation(p.rotation) * (180.0 / std::numbers::pi);
  out.pose = p;
  out.state = TrackingState::Tracking;
  out.overlay.state = "tracking";
  out.overlay.axes = project_axes(p);
}

void Mouse6dProcessor::observe(Mouse6dResult& out) const {
  if (!solver_ || blob_sigma_px_.size() != out.blobs.size()) return;
  const camera::CameraModel& camera = solver_->camera();
  const auto& leds = config_.pattern.leds();
  // A posteriori, from this camera's own fit: where its pose leaves larger residuals than the
  // centres' prior sigma allows (dim or blurred spots, 0.2-1 px off at 30-45 DN over a 25 DN
  // threshold), the residuals give the sigma: s^2 = their sum of squares / (2n - 6), the pose
  // taking 6 of the 2n coordinates.
  double fit_sigma_px = 0;
  if (out.raw_pose && out.raw_pose->points_used > 3) {
    const double n = out.raw_pose->points_used;
    fit_sigma_px = out.raw_pose->reprojection_rms_px * std::sqrt(n / (2 * n - 6));
  }
  out.observed.reserve(leds.size());
  for (std::size_t i = 0; i < leds.size(); ++i) {
    const int b = out.identification.blob_of_led[i];
    if (b < 0 || b >= static_cast<int>(out.blobs.size())) continue;
    if (i < left_out_.size() && left_out_[i]) continue;  // cut by the edge: a biased centre
    const cv::Point2d c = out.blobs[static_cast<std::size_t>(b)].centre;
    const Eigen::Vector2d px(c.x, c.y);
    const Eigen::Vector2d ideal = camera.undistort_normalised(px);
    // The pixel sigma through the local scale of px -> ideal (the lens and K^-1): the square
    // root of the Jacobian's determinant, by differences over one pixel.
    const Eigen::Vector2d du =
        camera.undistort_normalised(Eigen::Vector2d(px + Eigen::Vector2d(1, 0))) - ideal;
    const Eigen::Vector2d dv =
        camera.undistort_normalised(Eigen::Vector2d(px + Eigen::Vector2d(0, 1))) - ideal;
    const double scale = std::sqrt(std::fabs(du.x() * dv.y() - du.y() * dv.x()));
    const double sigma =
        std::max(blob_sigma_px_[static_cast<std::size_t>(b)], fit_sigma_px) * scale;
    if (!ideal.allFinite() || !(sigma > 0) || !std::isfinite(sigma)) continue;
    out.observed.push_back({static_cast<int>(i),
                            Eigen::Vector3d(leds[i].position_m.x, leds[i].position_m.y, 0), ideal,
                            sigma});
  }
}

void Mouse6dProcessor::analyse(const Frame& frame, Mouse6dResult& out) {
  out.overlay.targets.reserve(out.blobs.size());
  for (const auto& b : out.blobs) out.overlay.targets.push_back(b.centre);
  out.identification = identify_blobs(out.blobs);
  out.leds = out.identification.identified() ? out.identification.leds_seen
                                             : static_cast<int>(out.blobs.size());
  if (out.identification.identified()) {
    solve(frame, out);
    if (config_.observations) observe(out);
  } else {
    out.failure = std::string(identify::to_string(out.identification.status));
    out.overlay.state = "lost: " + out.failure;
  }
}

Mouse6dResult Mouse6dProcessor::process(const Frame& frame) {
  ensure_camera(frame.image.cols, frame.image.rows);
  Mouse6dResult out;
  out.frame = frame.index;
  out.capture_ns = frame.capture_ns;
  const double dt_s = frame.capture_ns > last_capture_ns_ && last_capture_ns_ > 0
                          ? static_cast<double>(frame.capture_ns - last_capture_ns_) * 1e-9
                          : config_.roi.frame_period_s;
  last_capture_ns_ = frame.capture_ns;
  bool done = false;
  if (camera_ && config_.roi.enabled && !tracks_.empty()) prefetch_windows(frame.image, dt_s);
  if (camera_ && config_.roi.enabled && !tracks_.empty() &&
      find_blobs_roi(frame.image, dt_s, out.blobs)) {
    roi_blobs_ = true;
    analyse(frame, out);
    roi_blobs_ = false;
    // A refused auto-calibrated frame has fed the focal estimator: do not feed it twice.
    done = out.tracking() || (autocal_ && out.identification.identified());
    out.from_roi = done;
    if (!done) {  // the whole frame, from scratch
      const std::int64_t index = out.frame;
      out = Mouse6dResult{};
      out.frame = index;
      out.capture_ns = frame.capture_ns;
    }
  }
  if (!done) {
    if (camera_) out.blobs = find_blobs(frame.image, out);
    expect_from_tracks(out.blobs, dt_s);
    analyse(frame, out);
  }
  update_tracks(out, dt_s);
  if (out.tracking() && out.raw_pose) {
    before_last_pose_ = last_pose_;
    last_pose_ = PastPose{out.raw_pose->rotation, out.raw_pose->position_m, frame.index};
  } else {
    last_pose_.reset(), before_last_pose_.reset();
  }
  if (!out.tracking()) filter_->reset();
  const std::optional<bool> lit = out.identification.identified()
                                      ? std::optional<bool>(out.identification.trigger_lit)
                                      : std::nullopt;
  out.trigger = trigger_.update(frame.index, lit);
  return out;
}

}  // namespace vg::device
