#pragma once
// Clicks of the laser pointer (the thesis left them as future work), from the cursor alone:
// dwell (the spot held within a radius for a time) and blink (the laser switched off, then on
// again within a window, back where it went off). Each click is a press edge on the frame that
// completes it and a release edge on the next frame. Times are the frames' capture stamps, so
// a replay clicks on the frames the live run clicked on. docs/device.md, "Clicks".
#include <optional>
#include <stdexcept>

#include <opencv2/core/types.hpp>

#include "vg/core/clock.hpp"

namespace vg::device {

struct LaserClickConfig {
  // Dwell: the cursor within dwell_radius_px (screen px) of where it settled for dwell_s
  // seconds. One click per hold: the cursor must leave the radius (or the spot go) to arm it
  // again. dwell_s 0: no dwell clicks; else 0.1..60 s, radius 0.5..10000 px.
  double dwell_s{1.0};
  double dwell_radius_px{12.0};
  // Blink: the spot gone for blink_min_s..blink_max_s (from the last frame that showed it to
  // the first that shows it again) and back within blink_radius_px of where it went. Shorter
  // gaps are detection misses (the hold goes on), longer ones the pointer put away. A spot
  // whose next position, predicted from its last two, lies within edge_margin_px of the
  // screen's edge or beyond left the screen: its return is no blink. blink_max_s 0: no blink
  // clicks; else 0 < blink_min_s < blink_max_s <= 10 s, radius 0.5..10000 px, margin 0..1000.
  double blink_min_s{0.1};
  double blink_max_s{0.5};
  double blink_radius_px{40.0};
  double edge_margin_px{10.0};
};

// Throws std::invalid_argument naming the field and its value when out of the ranges above.
void check_click_config(const LaserClickConfig& config);

enum class ClickKind { Dwell, Blink };

struct ClickEdge {
  bool pressed{false};
  ClickKind kind{ClickKind::Dwell};
};

class LaserClicks {
 public:
  // Throws std::invalid_argument (check_click_config, or a non-positive screen size).
  LaserClicks(const LaserClickConfig& config, int screen_width, int screen_height);

  // One frame that could show the spot: its capture stamp and its cursor (screen px, nullopt
  // when the spot is not seen). Stamps must not go back (a frame that does is ignored).
  std::optional<ClickEdge> update(Nanos capture_ns, const std::optional<cv::Point2d>& cursor);
  // A frame that can tell nothing (a calibration frame, the screen washed out, a bad image):
  // every hold and gap is forgotten. A press still up is released.
  std::optional<ClickEdge> reset();

  const LaserClickConfig& config() const noexcept { return config_; }

 private:
  bool left_screen() const;  // the spot last seen was leaving the screen
  std::optional<ClickEdge> reappeared(Nanos t, const cv::Point2d& p);
  std::optional<ClickEdge> held(Nanos t, const cv::Point2d& p);

  LaserClickConfig config_;
  double width_, height_;
  std::optional<ClickEdge> pressed_;   // released on the next frame
  std::optional<cv::Point2d> anchor_;  // where the hold settled
  Nanos anchor_ns_{0};
  bool fired_{false};                           // this hold has clicked
  std::optional<cv::Point2d> last_, previous_;  // the last two positions seen in a row
  Nanos last_ns_{0}, previous_ns_{0};
  bool gone_{false};  // the spot is not seen since last_
  bool left_{false};  // ... and it was leaving the screen
  Nanos stamp_{0};    // the last frame's stamp
};

}  // namespace vg::device
