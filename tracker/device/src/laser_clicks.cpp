#include "vg/device/laser_clicks.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace vg::device {
namespace {

void need(bool ok, const char* field, double value, const char* range) {
  if (ok) return;
  std::ostringstream os;
  os << "laser clicks: " << field << " " << value << " is out of range (" << range << ")";
  throw std::invalid_argument(os.str());
}

bool in(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

Nanos to_ns(double s) { return static_cast<Nanos>(std::llround(s * 1e9)); }

double distance(const cv::Point2d& a, const cv::Point2d& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

}  // namespace

void check_click_config(const LaserClickConfig& c) {
  need(c.dwell_s == 0.0 || in(c.dwell_s, 0.1, 60.0), "dwell time (s)", c.dwell_s,
       "0 = off, or 0.1..60");
  need(in(c.dwell_radius_px, 0.5, 10000.0), "dwell radius (screen px)", c.dwell_radius_px,
       "0.5..10000");
  need(c.blink_max_s == 0.0 || in(c.blink_max_s, 0.0, 10.0), "blink window (s)", c.blink_max_s,
       "0 = off, or up to 10");
  need(in(c.blink_min_s, 0.0, 10.0) && (c.blink_max_s == 0.0 || c.blink_min_s < c.blink_max_s) &&
           c.blink_min_s > 0.0,
       "blink minimum (s)", c.blink_min_s, "above 0 and below the blink window");
  need(in(c.blink_radius_px, 0.5, 10000.0), "blink radius (screen px)", c.blink_radius_px,
       "0.5..10000");
  need(in(c.edge_margin_px, 0.0, 1000.0), "edge margin (screen px)", c.edge_margin_px, "0..1000");
}

LaserClicks::LaserClicks(const LaserClickConfig& config, int screen_width, int screen_height)
    : config_(config), width_(screen_width), height_(screen_height) {
  check_click_config(config_);
  if (screen_width <= 0 || screen_height <= 0)
    throw std::invalid_argument("laser clicks: the screen size must be positive");
}

std::optional<ClickEdge> LaserClicks::reset() {
  std::optional<ClickEdge> release;
  if (pressed_) release = ClickEdge{false, pressed_->kind};
  pressed_.reset();
  anchor_.reset();
  last_.reset();
  previous_.reset();
  fired_ = gone_ = left_ = false;
  return release;
}

bool LaserClicks::left_screen() const {
  cv::Point2d next = *last_;
  if (previous_ && last_ns_ > previous_ns_) next += *last_ - *previous_;  // one frame on
  const double m = config_.edge_margin_px;
  return next.x < m || next.y < m || next.x > width_ - m || next.y > height_ - m;
}

// The spot seen again after a gap: a blink, a detection miss inside a hold, or a new hold.
std::optional<ClickEdge> LaserClicks::reappeared(Nanos t, const cv::Point2d& p) {
  const Nanos gap = t - last_ns_;
  const bool blink = config_.blink_max_s > 0.0 && !left_ && gap >= to_ns(config_.blink_min_s) &&
                     gap <= to_ns(config_.blink_max_s) &&
                     distance(p, *last_) <= config_.blink_radius_px;
  gone_ = left_ = false;
  previous_.reset();
  if (blink) {
    anchor_ = p, anchor_ns_ = t, fired_ = true;  // the hold that follows has clicked
    return ClickEdge{true, ClickKind::Blink};
  }
  if (gap < to_ns(config_.blink_min_s) && anchor_ &&
      distance(p, *anchor_) <= config_.dwell_radius_px)
    return held(t, p);  // a miss: the hold goes on
  anchor_ = p, anchor_ns_ = t, fired_ = false;
  return std::nullopt;
}

std::optional<ClickEdge> LaserClicks::held(Nanos t, const cv::Point2d& p) {
  if (!anchor_ || distance(p, *anchor_) > config_.dwell_radius_px) {
    anchor_ = p, anchor_ns_ = t, fired_ = false;
    return std::nullopt;
  }
  if (fired_ || config_.dwell_s == 0.0 || t - anchor_ns_ < to_ns(config_.dwell_s))
    return std::nullopt;
  fired_ = true;
  return ClickEdge{true, ClickKind::Dwell};
}

std::optional<ClickEdge> LaserClicks::update(Nanos t, const std::optional<cv::Point2d>& cursor) {
  if (t < stamp_) return std::nullopt;
  stamp_ = t;
  std::optional<ClickEdge> edge;
  if (cursor) {
    const bool after_gap = gone_ && last_;
    edge = after_gap ? reappeared(t, *cursor) : held(t, *cursor);
    if (last_ && !after_gap) previous_ = last_, previous_ns_ = last_ns_;
    last_ = cursor, last_ns_ = t;
  } else if (last_ && !gone_) {
    gone_ = true;
    left_ = left_screen();
  } else if (gone_ && t - last_ns_ > to_ns(config_.blink_max_s) &&
             t - last_ns_ > to_ns(config_.blink_min_s)) {
    gone_ = false;  // too long for a blink: the pointer was put away
    last_.reset();
    anchor_.reset();
  }
  if (pressed_) {  // the click's release, one frame after its press
    const ClickEdge release{false, pressed_->kind};
    pressed_.reset();
    return release;
  }
  if (edge && edge->pressed) pressed_ = edge;
  return edge;
}

}  // namespace vg::device
