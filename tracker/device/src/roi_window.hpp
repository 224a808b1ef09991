#pragma once
// The ROI window of the device processors (thesis 3.3, internal to vg_device): where a tracked
// spot is predicted one frame interval on, the square window searched for it there, and
// whether the target found is cut by that window. The 6-DOF mouse and the laser search
// windows of half-size ceil(|v| dt + radius + margin) around the pixel nearest the prediction
// (window_around); the 4-DOF mouse predicts one frame on in px per frame from a radius of
// twice the spot's equivalent side and searches the pixels from floor(prediction - reach)
// (window_from_corner), refusing a target that touches any edge of the clipped window.
#include <cmath>

#include <opencv2/core/types.hpp>

namespace vg::device::detail {

inline double norm(cv::Point2d p) { return std::sqrt(p.x * p.x + p.y * p.y); }

struct Prediction {
  cv::Point2d velocity;  // the track's, clamped to the maximum speed
  cv::Point2d centre;    // last centre + velocity x dt
  double reach_px{0};    // |velocity| dt + radius + margin: the window's half-size
};

inline Prediction predict(cv::Point2d position, cv::Point2d velocity, double radius_px, double dt,
                          double margin_px, double max_speed) {
  Prediction p;
  p.velocity = velocity;
  const double speed = norm(velocity);
  if (speed > max_speed) p.velocity *= max_speed / speed;
  p.centre = position + p.velocity * dt;
  p.reach_px = norm(p.velocity) * dt + radius_px + margin_px;
  return p;
}

// Half-size in whole pixels of a window of the given reach.
inline int half_size(double reach_px) { return static_cast<int>(std::ceil(reach_px)); }

// The (2 half + 1)-pixel square centred on the pixel nearest `centre` (not clipped).
inline cv::Rect window_around(cv::Point2d centre, int half) {
  return cv::Rect(static_cast<int>(std::lround(centre.x)) - half,
                  static_cast<int>(std::lround(centre.y)) - half, 2 * half + 1, 2 * half + 1);
}

// The square from floor(centre - reach), ceil(2 reach) + 1 pixels on a side (not clipped).
inline cv::Rect window_from_corner(cv::Point2d centre, double reach_px) {
  const int side = static_cast<int>(std::ceil(2 * reach_px)) + 1;
  return cv::Rect(static_cast<int>(std::floor(centre.x - reach_px)),
                  static_cast<int>(std::floor(centre.y - reach_px)), side, side);
}

// A blob touching a window edge that is not the image's edge may extend past the window: the
// window was too small to see the whole spot.
inline bool cut_by(const cv::Rect& box, const cv::Rect& window, const cv::Size& image) {
  return (box.x <= window.x && window.x > 0) || (box.y <= window.y && window.y > 0) ||
         (box.x + box.width >= window.x + window.width && window.x + window.width < image.width) ||
         (box.y + box.height >= window.y + window.height &&
          window.y + window.height < image.height);
}

// A blob touching any edge of the (clipped) window, the image's edges included.
inline bool touches_edge(const cv::Rect& box, const cv::Rect& window) {
  return box.x <= window.x || box.y <= window.y || box.x + box.width >= window.x + window.width ||
         box.y + box.height >= window.y + window.height;
}

}  // namespace vg::device::detail
