#include "laser_node.hpp"

namespace vg::app {

device::LaserClickConfig click_config(const DeviceOptions& d) {
  device::LaserClickConfig c;
  c.dwell_s = d.dwell_s.value_or(c.dwell_s);
  c.dwell_radius_px = d.dwell_radius_px.value_or(c.dwell_radius_px);
  c.blink_max_s = d.blink_s.value_or(c.blink_max_s);
  c.blink_min_s = d.blink_min_s.value_or(c.blink_min_s);
  c.blink_radius_px = d.blink_radius_px.value_or(c.blink_radius_px);
  return c;
}

device::LaserProcessing laser_processing(const DeviceOptions& d) {
  device::LaserProcessing p;
  p.clicks = click_config(d);
  if (d.threshold >= 0) {  // --threshold: exactly that threshold
    p.spot_threshold = d.threshold;
    p.adaptive_threshold = false;
  }
  p.roi.enabled = d.roi;  // --roi: search a window around the predicted spot
  p.screen_width = d.screen_width;
  p.screen_height = d.screen_height;
  return p;
}

publish::SampleBatch samples_of(const DeviceOptions& device, const device::LaserResult& r) {
  publish::SampleBatch batch;
  const record::SampleHeader header = header_of(device, r.frame, r.capture_ns);
  if (r.screen) {
    record::ScreenSample screen;
    screen.header = header;
    // The homography's own corners: undistorted camera pixels (camera pixels when no lens model
    // is in use), docs/design.md 5.
    const auto& corners = r.screen->undistorted_corners_px;
    for (std::size_t i = 0; i < 4; ++i) screen.corners_px[i] = {corners[i].x, corners[i].y};
    for (std::size_t i = 0; i < 9; ++i) screen.homography[i] = r.screen->homography.val[i];
    screen.camera_width = r.screen->camera_width;
    screen.camera_height = r.screen->camera_height;
    screen.screen_width = r.screen->screen_width;
    screen.screen_height = r.screen->screen_height;
    batch.push_back(screen);
  }
  if (!r.calibration_frame()) {
    record::CursorSample c;
    c.header = header;
    if (r.cursor_px) {
      c.visible = true;
      c.screen_px = std::array<double, 2>{r.cursor_px->x, r.cursor_px->y};
      c.normalised = std::array<double, 2>{r.cursor_px->x / device.screen_width,
                                           r.cursor_px->y / device.screen_height};
    }
    batch.push_back(c);
  }
  // After the cursor of the same frame, as the 6-DOF mouse's trigger follows its pose: a
  // subscriber that applies samples as they come (the plugin drains whatever has arrived)
  // then clicks where the cursor is on that frame, not where it was the frame before (after a
  // blink: nowhere).
  if (r.click) {  // dwell or blink: the laser device's trigger edges
    record::TriggerSample t;
    t.header = header;
    t.pressed = r.click->pressed;
    batch.push_back(t);
  }
  return batch;
}

}  // namespace vg::app
