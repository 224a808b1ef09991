#include "laser_node.hpp"

namespace vg::app {

device::LaserProcessing laser_processing(const DeviceOptions& d) {
  device::LaserProcessing p;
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
    for (std::size_t i = 0; i < 4; ++i)
      screen.corners_px[i] = {r.screen->corners_px[i].x, r.screen->corners_px[i].y};
    for (std::size_t i = 0; i < 9; ++i) screen.homography[i] = r.screen->homography.val[i];
    screen.camera_width = r.screen->camera_width;
    screen.camera_height = r.screen->camera_height;
    screen.screen_width = r.screen->screen_width;
    screen.screen_height = r.screen->screen_height;
    batch.push_back(screen);
  }
  if (r.calibration_frame()) return batch;
  record::CursorSample c;
  c.header = header;
  if (r.cursor_px) {
    c.visible = true;
    c.screen_px = std::array<double, 2>{r.cursor_px->x, r.cursor_px->y};
    c.normalised = std::array<double, 2>{r.cursor_px->x / device.screen_width,
                                         r.cursor_px->y / device.screen_height};
  }
  batch.push_back(c);
  return batch;
}

}  // namespace vg::app
