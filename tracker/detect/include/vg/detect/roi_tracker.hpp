#pragma once
// ROI tracking (Laberge 3.3). The first frame, and any frame after a target was lost, is
// searched whole (acquisition). Then each target is searched only in a window centred on its
// predicted position p(t+1) = p(t) + dt * v, of half-size |v| dt + target radius + margin
// (the thesis's "2 x frame delay x speed" box, plus the target's own extent).
#include <cstdint>
#include <span>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "vg/detect/detections.hpp"
#include "vg/detect/detector.hpp"

namespace vg::detect {

struct RoiTrackerParams {
  std::size_t expected_targets{1};    // acquisition succeeds when it sees exactly this many (>= 1)
  double frame_period_s{1.0 / 60.0};  // used when update() gets no dt (<= 0 here: 1/60 s)
  double margin_px{4.0};              // added to every window's half-size
  double max_speed_px_s{2000.0};      // velocities are clamped to this (bounds the window)
};

struct Track {
  int id{0};
  cv::Point2d position;  // last measured centre
  cv::Point2d velocity;  // px/s
  Target target;         // last detection
};

enum class TrackPhase { acquiring, tracking };

class RoiTracker {
 public:
  // The detector is used, not owned; its threshold and filters apply to the windows too
  // (with reject_border, a target cut by a window's edge is not seen in that window, and the
  // frame is then searched whole).
  RoiTracker(Detector& detector, const RoiTrackerParams& params = {});

  // Processes one frame; dt_s is the time since the previous frame (<= 0: the frame period).
  // Returns the tracks when all expected targets were found, else an empty span (lost).
  std::span<const Track> update(const cv::Mat& image, double dt_s = 0.0);

  [[nodiscard]] TrackPhase phase() const noexcept { return phase_; }
  [[nodiscard]] std::span<const Track> tracks() const noexcept { return tracks_; }
  // Windows searched in the last frame (one per target while tracking, the image otherwise).
  [[nodiscard]] std::span<const cv::Rect> windows() const noexcept { return windows_; }
  [[nodiscard]] std::int64_t acquisitions() const noexcept { return acquisitions_; }
  [[nodiscard]] DetectStatus last_status() const noexcept { return last_status_; }
  void reset();

 private:
  bool acquire(const cv::Mat& image);
  bool follow(const cv::Mat& image, double dt);

  Detector& detector_;
  RoiTrackerParams params_;
  TrackPhase phase_{TrackPhase::acquiring};
  std::vector<Track> tracks_;
  std::vector<cv::Rect> windows_;
  std::int64_t acquisitions_{0};
  int next_id_{0};
  DetectStatus last_status_{DetectStatus::ok};
};

}  // namespace vg::detect
