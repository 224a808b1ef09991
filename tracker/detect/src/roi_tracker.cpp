#include "vg/detect/roi_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vg::detect {
namespace {

bool touches_inner_edge(const cv::Rect& box, const cv::Rect& window, const cv::Size& image) {
  return (box.x <= window.x && window.x > 0) || (box.y <= window.y && window.y > 0) ||
         (box.x + box.width >= window.x + window.width && window.x + window.width < image.width) ||
         (box.y + box.height >= window.y + window.height &&
          window.y + window.height < image.height);
}

// std::lround (halves away from zero) without the library call: 0.5 - 2^-54 added with the
// sign of x, then truncated, rounds exactly as lround does for |x| < 2^52.
int round_half_away(double x) {
  return static_cast<int>(std::trunc(x + std::copysign(0.49999999999999994, x)));
}

cv::Rect window_around(cv::Point2d c, double half, const cv::Size& image) {
  const int h = static_cast<int>(std::ceil(half));
  const int cx = round_half_away(c.x);
  const int cy = round_half_away(c.y);
  return cv::Rect(cx - h, cy - h, 2 * h + 1, 2 * h + 1) & cv::Rect(cv::Point(0, 0), image);
}

double norm(cv::Point2d p) { return std::sqrt(p.x * p.x + p.y * p.y); }
double norm2(cv::Point2d p) { return p.x * p.x + p.y * p.y; }

}  // namespace

RoiTracker::RoiTracker(Detector& detector, const RoiTrackerParams& params)
    : detector_(detector), params_(params) {
  params_.expected_targets = std::max<std::size_t>(params_.expected_targets, 1);
  if (!(params_.frame_period_s > 0.0)) params_.frame_period_s = 1.0 / 60.0;
}

void RoiTracker::reset() {
  phase_ = TrackPhase::acquiring;
  tracks_.clear();
  windows_.clear();
}

std::span<const Track> RoiTracker::update(const cv::Mat& image, double dt_s) {
  const double dt = dt_s > 0.0 ? dt_s : params_.frame_period_s;
  windows_.clear();
  if (phase_ == TrackPhase::tracking && follow(image, dt)) return tracks_;
  phase_ = TrackPhase::acquiring;  // lost, or never acquired: search the whole frame now
  if (acquire(image)) {
    phase_ = TrackPhase::tracking;
    return tracks_;
  }
  return {};
}

bool RoiTracker::acquire(const cv::Mat& image) {
  ++acquisitions_;
  windows_.push_back(cv::Rect(0, 0, image.cols, image.rows));
  const Detections d = detector_.detect(image);
  last_status_ = d.status;
  if (!d.ok() || d.targets.size() != params_.expected_targets) return false;
  // Keep the identities of the previous tracks by nearest position, when there were any.
  const bool relabel = tracks_.size() == d.targets.size();
  std::vector<Track> old;
  if (relabel) old = tracks_;
  tracks_.clear();
  for (const Target& t : d.targets) {
    Track tr;
    tr.position = t.centre;
    tr.target = t;
    tr.id = next_id_;
    if (relabel) {
      double best = std::numeric_limits<double>::infinity();
      for (const Track& o : old) {
        const double dist = norm(o.position - t.centre);
        if (dist < best) {
          best = dist;
          tr.id = o.id;
        }
      }
    } else {
      ++next_id_;
    }
    tracks_.push_back(tr);
  }
  return true;
}

bool RoiTracker::follow(const cv::Mat& image, double dt) {
  if (image.empty()) {
    last_status_ = DetectStatus::bad_input;
    return false;
  }
  const cv::Size size(image.cols, image.rows);
  for (Track& tr : tracks_) {
    cv::Point2d v = tr.velocity;
    const double speed = norm(v);
    if (speed > params_.max_speed_px_s) v *= params_.max_speed_px_s / speed;
    const cv::Point2d predicted = tr.position + v * dt;
    const double radius = 0.5 * std::max(tr.target.bbox.width, tr.target.bbox.height);
    double half = norm(v) * dt + radius + params_.margin_px;
    bool found = false;
    // A target cut by the window's edge is searched again in a window twice as large.
    for (int attempt = 0; attempt < 2 && !found; ++attempt, half *= 2.0) {
      const cv::Rect window = window_around(predicted, half, size);
      windows_.push_back(window);
      const Detections d = detector_.detect(image, window);
      last_status_ = d.status;
      if (!d.ok()) return false;
      const Target* best = nullptr;
      double best_dist = std::numeric_limits<double>::infinity();
      for (const Target& t : d.targets) {
        const double dist = norm2(t.centre - predicted);
        if (dist < best_dist) {
          best_dist = dist;
          best = &t;
        }
      }
      if (best == nullptr) break;
      if (attempt == 0 && touches_inner_edge(best->bbox, window, size)) continue;
      tr.velocity = (best->centre - tr.position) / dt;
      tr.position = best->centre;
      tr.target = *best;
      found = true;
    }
    if (!found) return false;
  }
  // Two tracks on one target means one target was lost.
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    for (std::size_t j = i + 1; j < tracks_.size(); ++j) {
      if (norm2(tracks_[i].position - tracks_[j].position) < 1.0) return false;
    }
  }
  return true;
}

}  // namespace vg::detect
