#include "vg/device/laser_processor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "vg/device/screen_corners.hpp"
#include "vg/pose4/windowed_centroid.hpp"

namespace vg::device {
namespace {

detect::DetectParams spot_params(const LaserProcessing& o) {
  detect::DetectParams p;
  p.threshold = o.spot_threshold;
  p.min_area = 1;
  p.max_targets = 32;
  return p;
}

}  // namespace

LaserProcessor::LaserProcessor(LaserProcessing config)
    : config_(config), detector_(spot_params(config)) {
  if (config_.screen_width <= 0 || config_.screen_height <= 0)
    throw std::invalid_argument("laser: the screen size must be positive");
  if (config_.calibration_frames < 1)
    throw std::invalid_argument("laser: at least one calibration frame is needed");
}

void LaserProcessor::accumulate(const Frame& frame, LaserResult& out) {
  out.state = TrackingState::Initialising;
  out.overlay.state = "initialising: screen calibration";
  if (frame.image.empty() || frame.image.type() != CV_8UC1) return;
  if (accumulated_.empty() || accumulated_.size() != frame.image.size()) {
    accumulated_ = cv::Mat::zeros(frame.image.size(), CV_32F);
    accumulated_sq_ = cv::Mat::zeros(frame.image.size(), CV_32F);
    accumulated_frames_ = 0;
  }
  cv::accumulate(frame.image, accumulated_);
  cv::accumulateSquare(frame.image, accumulated_sq_);
  if (++accumulated_frames_ < config_.calibration_frames) return;
  const double n = accumulated_frames_;
  cv::Mat mean_f = accumulated_ / n;
  cv::Mat var_f = accumulated_sq_ / n - mean_f.mul(mean_f);
  cv::Mat mean;
  mean_f.convertTo(mean, CV_8U);
  accumulated_.release();
  accumulated_sq_.release();
  const auto corners = find_screen_corners(mean);
  if (!corners) {
    out.overlay.state = "initialising: screen not found, retrying";
    return;
  }
  ScreenCalibration s;
  s.corners_px = *corners;
  const auto w = static_cast<float>(config_.screen_width);
  const auto h = static_cast<float>(config_.screen_height);
  const std::vector<cv::Point2f> src{s.corners_px[0], s.corners_px[1], s.corners_px[2],
                                     s.corners_px[3]};
  const std::vector<cv::Point2f> dst{{0, 0}, {w, 0}, {w, h}, {0, h}};
  s.homography = cv::Matx33d(cv::getPerspectiveTransform(src, dst));
  s.camera_width = frame.image.cols;
  s.camera_height = frame.image.rows;
  s.screen_width = config_.screen_width;
  s.screen_height = config_.screen_height;
  screen_polygon_.clear();
  for (const auto& p : s.corners_px) screen_polygon_.emplace_back(cv::Point(p));
  // The white level and its noise inside the screen (its border left out: the edge blur).
  cv::Mat inside = cv::Mat::zeros(mean.size(), CV_8U);
  cv::fillConvexPoly(inside, screen_polygon_, cv::Scalar(255));
  cv::erode(inside, inside, cv::getStructuringElement(cv::MORPH_RECT, {7, 7}));
  s.white_dn = cv::mean(mean_f, inside)[0];
  s.noise_dn = std::sqrt(std::max(0.0, cv::mean(var_f, inside)[0]) * n / std::max(1.0, n - 1));
  s.spot_threshold = config_.spot_threshold;
  if (config_.adaptive_threshold) {
    const double t = std::ceil(s.white_dn + config_.spot_noise_k * s.noise_dn);
    s.spot_detectable = t <= std::max(config_.spot_threshold, config_.max_spot_threshold);
    s.spot_threshold = std::clamp(static_cast<int>(t), config_.spot_threshold,
                                  std::max(config_.spot_threshold, config_.max_spot_threshold));
    detect::DetectParams p = spot_params(config_);
    p.threshold = s.spot_threshold;
    detector_.set_params(p);
  }
  screen_ = s;
  out.screen = s;
  out.overlay.screen = s.corners_px;
  // A calibration frame shows the white screen, never the laser: no cursor from it.
}

void LaserProcessor::track(const Frame& frame, LaserResult& out) {
  out.overlay.screen = screen_->corners_px;
  out.state = TrackingState::Lost;
  if (!screen_->spot_detectable) {
    out.overlay.state = "lost: the screen is too bright to tell the laser spot from it";
    return;
  }
  const detect::Detections found = detector_.detect(frame.image);
  const detect::Target* best = nullptr;
  for (const auto& t : found.targets) {
    out.overlay.targets.push_back(t.centre);
    if (t.area > config_.max_spot_area_px || t.area < config_.min_spot_area_px) continue;
    if (cv::pointPolygonTest(screen_polygon_, cv::Point2f(t.centre), false) < 0) continue;
    if (!best || t.peak > best->peak || (t.peak == best->peak && t.area > best->area)) best = &t;
  }
  if (best) {
    cv::Point2d spot(best->centre);
    if (config_.windowed_centroid)
      if (const auto c = pose4::windowed_centroid(frame.image, spot, best->area)) spot = *c;
    const cv::Vec3d p = screen_->homography * cv::Vec3d(spot.x, spot.y, 1.0);
    if (std::abs(p[2]) > 1e-12) {
      out.cursor_px = cv::Point2d(p[0] / p[2], p[1] / p[2]);
      out.spot_px = spot;
      out.overlay.cursor = out.spot_px;
      out.state = TrackingState::Tracking;
    }
  }
  out.overlay.state = out.cursor_px ? "tracking" : "lost: no laser spot";
}

LaserResult LaserProcessor::process(const Frame& frame) {
  LaserResult out;
  out.frame = frame.index;
  out.capture_ns = frame.capture_ns;
  if (!screen_)
    accumulate(frame, out);
  else
    track(frame, out);
  return out;
}

}  // namespace vg::device
