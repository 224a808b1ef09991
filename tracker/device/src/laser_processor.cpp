#include "vg/device/laser_processor.hpp"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "vg/device/screen_corners.hpp"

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
  if (accumulated_.empty() || accumulated_.size() != frame.image.size())
    accumulated_ = cv::Mat::zeros(frame.image.size(), CV_32F), accumulated_frames_ = 0;
  cv::accumulate(frame.image, accumulated_);
  if (++accumulated_frames_ < config_.calibration_frames) return;
  cv::Mat mean;
  accumulated_.convertTo(mean, CV_8U, 1.0 / accumulated_frames_);
  accumulated_.release();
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
  screen_ = s;
  out.screen = s;
  out.overlay.screen = s.corners_px;
  // A calibration frame shows the white screen, never the laser: no cursor from it.
}

void LaserProcessor::track(const Frame& frame, LaserResult& out) {
  out.overlay.screen = screen_->corners_px;
  out.state = TrackingState::Lost;
  const detect::Detections found = detector_.detect(frame.image);
  const detect::Target* best = nullptr;
  for (const auto& t : found.targets) {
    out.overlay.targets.push_back(t.centre);
    if (t.area > config_.max_spot_area_px) continue;
    if (cv::pointPolygonTest(screen_polygon_, cv::Point2f(t.centre), false) < 0) continue;
    if (!best || t.peak > best->peak || (t.peak == best->peak && t.area > best->area)) best = &t;
  }
  if (best) {
    const cv::Vec3d p = screen_->homography * cv::Vec3d(best->centre.x, best->centre.y, 1.0);
    if (std::abs(p[2]) > 1e-12) {
      out.cursor_px = cv::Point2d(p[0] / p[2], p[1] / p[2]);
      out.spot_px = cv::Point2d(best->centre);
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
