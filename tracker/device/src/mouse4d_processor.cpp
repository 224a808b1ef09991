#include "vg/device/mouse4d_processor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "vg/detect/preprocess.hpp"
#include "vg/detect/windowed_centroid.hpp"
#include "vg/device/led_detect_params.hpp"
#include "vg/filter/pose_filter_factory.hpp"
#include "vg/pose4/pinhole_model.hpp"
#include "vg/pose4/thesis_model.hpp"
#include "whole_frame_search.hpp"

#include "roi_window.hpp"

namespace vg::device {

Mouse4dProcessing default_mouse4d_processing() {
  Mouse4dProcessing p;
  p.detect = default_led_detect_params();
  p.rules.min_depth_m = 0.10;
  p.rules.max_depth_m = 5.0;
  return p;
}

namespace {

void check_processing(const Mouse4dProcessing& config) {
  if (const std::string problem = detect::fragment_rules_problem(config.fragments);
      !problem.empty())
    throw std::invalid_argument("Mouse4dProcessor: " + problem);
  if (config.spread.max_doublings < 0 || config.spread.max_doublings > 6 ||
      !(config.spread.ring_excess >= 0 && config.spread.ring_excess <= 1) ||
      !(config.spread.elongation == 0 ||
        (config.spread.elongation >= 1 && config.spread.elongation <= 100)))
    throw std::invalid_argument(
        "Mouse4dProcessor: spread.max_doublings must be 0..6, spread.ring_excess 0..1 and "
        "spread.elongation 0 (off) or 1..100");
}

}  // namespace

Mouse4dProcessor::Mouse4dProcessor(std::shared_ptr<const pose4::Pose4Model> model,
                                   Mouse4dProcessing config)
    : config_(config),
      detector_(config.detect),
      estimator_(
          std::make_unique<pose4::Pose4Estimator>(std::move(model), config.device, config.rules)),
      filter_(filter::make_pose_filter(config.filter)) {
  check_processing(config_);
}

Mouse4dProcessor::Mouse4dProcessor(CameraSource camera, Mouse4dProcessing config)
    : config_(config),
      camera_(std::move(camera)),
      detector_(config.detect),
      filter_(filter::make_pose_filter(config.filter)) {
  check_processing(config_);
}

void Mouse4dProcessor::ensure_model(int width, int height) {
  if (!camera_ || width <= 0 || height <= 0 || (estimator_ && width == width_ && height == height_))
    return;
  const camera::CameraModel cam = camera_for_frame(*camera_, width, height);
  std::shared_ptr<const pose4::Pose4Model> model;
  if (camera_->calibrated) {
    model = std::make_shared<pose4::PinholeModel>(cam, config_.device.baseline_m);
  } else {
    // Thesis eq. 4.1.1-4.1.3: only the horizontal FOV is known.
    model = std::make_shared<pose4::ThesisModel>(
        width, height, camera_->fov_deg * std::numbers::pi / 180.0, config_.device.baseline_m);
  }
  estimator_ = std::make_unique<pose4::Pose4Estimator>(model, config_.device, config_.rules);
  width_ = width;
  height_ = height;
  have_track_ = false;
}

void Mouse4dProcessor::add_spot(const cv::Mat& image, const detect::Target& t) {
  detect::Target s = t;
  if (config_.windowed_centroid)
    if (const auto c = centre_of(image, s)) s.centre = *c;
  spots_.push_back(s);
}

std::optional<cv::Point2d> Mouse4dProcessor::centre_of(const cv::Mat& image,
                                                       const detect::Target& s) const {
  double area = s.area;  // the window's size: sigma grows as sqrt(area)
  // A smear (motion blur) much longer than round: the window as wide as its longest side.
  const SpreadSpots& spread = config_.spread;
  const double side = std::max(s.bbox.width, s.bbox.height);
  if (spread.elongation > 0 && side > spread.elongation * 2 * std::sqrt(area / std::numbers::pi))
    area = std::numbers::pi * side * side / 4;
  auto c = detect::windowed_centroid_with_background(image, s.centre, area, -1, config_.centroid);
  // The spot's light reaching past the window (its ring brighter than a ring twice as far):
  // the window doubled, from the centre found.
  for (int k = 0; c && k < spread.max_doublings; ++k) {
    const auto wider =
        detect::windowed_centroid_with_background(image, c->centre, 4 * area, -1, config_.centroid);
    if (!wider ||
        c->background - wider->background <= spread.ring_excess * (s.peak - wider->background))
      break;
    c = wider;
    area *= 4;
  }
  if (!c) return std::nullopt;
  return c->centre;
}

bool Mouse4dProcessor::detect_full(const cv::Mat& image) {
  ++full_searches_;
  const detect::Detections d = detail::search_whole_frame(
      detector_, config_.detect, image, config_.adaptive_threshold, config_.adaptive_k);
  spots_.clear();
  capped_ = d.capped;
  found_ = d.found;
  dropped_ = d.found - d.targets.size();
  targets_.assign(d.targets.begin(), d.targets.end());
  // The cap keeps the largest: every spot it left out is no larger than the smallest kept.
  cap_floor_area_ = 0;
  if (capped_ && !targets_.empty())
    cap_floor_area_ =
        std::min_element(targets_.begin(), targets_.end(), [](const auto& a, const auto& b) {
          return a.area < b.area;
        })->area;
  detect::remove_fragments(targets_, config_.fragments);
  for (const detect::Target& t : targets_) add_spot(image, t);
  return d.ok();
}

bool Mouse4dProcessor::detect_windows(const cv::Mat& image) {
  spots_.clear();
  capped_ = false;
  found_ = dropped_ = 0;
  for (int k = 0; k < 2; ++k) {
    const detect::Target& s = track_[k];
    // One frame on (velocity in px per frame, not clamped), reach 2 sqrt(area) + |v| + margin.
    const double radius = 2 * std::sqrt(std::max(static_cast<double>(s.area), 1.0));
    const detail::Prediction p =
        detail::predict(s.centre, velocity_[k], radius, 1.0, config_.roi_margin_px,
                        std::numeric_limits<double>::infinity());
    const cv::Rect roi = detail::window_from_corner(p.centre, p.reach_px);
    const detect::Detections d = detector_.detect(image, roi);
    if (!d.ok()) return false;
    targets_.assign(d.targets.begin(), d.targets.end());
    detect::remove_fragments(targets_, config_.fragments);
    if (targets_.size() != 1) return false;
    // A target cut by the window's edge may be a neighbour entering it: search whole.
    if (detail::touches_edge(targets_[0].bbox, roi & cv::Rect(0, 0, image.cols, image.rows)))
      return false;
    add_spot(image, targets_[0]);
  }
  return true;
}

pose4::Result Mouse4dProcessor::process(const cv::Mat& image) {
  ensure_model(image.cols, image.rows);
  return estimate(image);
}

Mouse4dResult Mouse4dProcessor::process(const Frame& frame) {
  ensure_model(frame.image.cols, frame.image.rows);
  Mouse4dResult out;
  out.frame = frame.index;
  out.capture_ns = frame.capture_ns;
  out.raw = estimate(frame.image);
  out.blobs_found = found_;
  out.blobs_dropped = dropped_;
  for (const detect::Target& s : spots_) out.overlay.targets.push_back(s.centre);
  if (!out.raw.pose) {
    filter_->reset();
    out.overlay.state = "lost: " + std::string(pose4::to_string(out.raw.reason));
    return out;
  }
  // --filter: position as is, roll as a rotation about the camera's z axis.
  pose4::Pose4 p = *out.raw.pose;
  filter::PoseSample raw{
      frame.capture_ns,
      {p.position_m[0], p.position_m[1], p.position_m[2]},
      Eigen::Quaterniond(Eigen::AngleAxisd(p.roll_rad, Eigen::Vector3d::UnitZ()))};
  const filter::PoseSample smooth = filter_->apply(raw);
  p.position_m = {smooth.position_m.x(), smooth.position_m.y(), smooth.position_m.z()};
  const Eigen::Matrix3d r = smooth.orientation.normalized().toRotationMatrix();
  p.roll_rad = std::atan2(r(1, 0), r(0, 0));
  out.pose = p;
  out.overlay.state = "tracking";
  const auto& idx = out.raw.spot_index;
  if (idx[0] >= 0)
    out.overlay.labels.emplace_back("A", spots_[static_cast<std::size_t>(idx[0])].centre);
  if (idx[1] >= 0)
    out.overlay.labels.emplace_back("B", spots_[static_cast<std::size_t>(idx[1])].centre);
  return out;
}

std::optional<pose4::ExpectedPair> Mouse4dProcessor::expected_pair() const {
  if (!have_track_ || !config_.expect_from_last_pair) return std::nullopt;
  pose4::ExpectedPair e;
  for (int k = 0; k < 2; ++k) {
    const double radius = 2 * std::sqrt(std::max(static_cast<double>(track_[k].area), 1.0));
    const detail::Prediction p =
        detail::predict(track_[k].centre, velocity_[k], radius, 1.0, config_.roi_margin_px,
                        std::numeric_limits<double>::infinity());
    e.centre[static_cast<std::size_t>(k)] = p.centre;
    e.reach_px = std::max(e.reach_px, p.reach_px);
  }
  return e;
}

bool Mouse4dProcessor::dominates_over_cap(const pose4::Result& r) const {
  const double ratio = config_.rules.dominance_ratio;
  if (!(ratio > 0)) return false;
  const auto a = static_cast<std::size_t>(r.spot_index[0]);
  const auto b = static_cast<std::size_t>(r.spot_index[1]);
  const double smaller = std::min(spots_[a].area, spots_[b].area);
  if (smaller < ratio * cap_floor_area_) return false;
  for (std::size_t i = 0; i < spots_.size(); ++i)
    if (i != a && i != b && smaller < ratio * spots_[i].area) return false;
  return true;
}

pose4::Result Mouse4dProcessor::estimate(const cv::Mat& image) {
  pose4::Result r;
  if (!estimator_) {  // an empty image before any model: nothing to estimate with
    r.reason = pose4::LostReason::TooFewLeds;
    return r;
  }
  bool done = false;
  const std::optional<pose4::ExpectedPair> expected = expected_pair();
  if (config_.roi_tracking && have_track_ && detect_windows(image)) {
    r = estimator_->estimate(spots_, expected);
    done = r.tracking();
  }
  if (!done) {
    detect_full(image);
    r = estimator_->estimate(spots_, expected);
    if (capped_ && r.tracking() && !dominates_over_cap(r)) {
      r.pose.reset();
      r.reason = pose4::LostReason::TooManyLeds;
    }
  }
  // The last pair and its motion: the ROI windows' and the expected pair's.
  if (r.tracking()) {
    // Keep A and B in a fixed order so that each window follows the same LED.
    std::array<detect::Target, 2> now{spots_[r.spot_index[0]], spots_[r.spot_index[1]]};
    if (have_track_ &&
        cv::norm(now[0].centre - track_[1].centre) + cv::norm(now[1].centre - track_[0].centre) <
            cv::norm(now[0].centre - track_[0].centre) + cv::norm(now[1].centre - track_[1].centre))
      std::swap(now[0], now[1]);
    for (int k = 0; k < 2; ++k)
      velocity_[k] = have_track_ ? now[k].centre - track_[k].centre : cv::Point2d(0, 0);
    track_ = now;
    have_track_ = true;
  } else {
    have_track_ = false;
  }
  return r;
}

}  // namespace vg::device
