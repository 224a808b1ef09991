#include "preview.hpp"

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <stdexcept>

#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace vg::app {
namespace {

// highgui is not thread-safe: the previews of several devices take turns.
std::mutex& highgui_mutex() {
  static std::mutex m;
  return m;
}

const char* state_text(const record::Sample& s) {
  return std::visit(
      [](const auto& x) -> const char* {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, record::Pose6Sample> ||
                      std::is_same_v<T, record::Pose4Sample>)
          return x.state == record::TrackingState::Tracking ? "tracking" : "lost";
        else
          return "";
      },
      s);
}

// Self-calibration's coverage: each grid cell tinted by the LEDs its views put there (green,
// full at 20), its outline, and the caption at the bottom.
void draw_coverage(cv::Mat& bgr, const device::Overlay::Coverage& c) {
  if (c.cols <= 0 || c.rows <= 0 || c.leds_in_cell.size() != std::size_t(c.cols) * c.rows) return;
  cv::Mat tint = bgr.clone();
  for (int r = 0; r < c.rows; ++r) {
    for (int k = 0; k < c.cols; ++k) {
      const cv::Rect cell(k * bgr.cols / c.cols, r * bgr.rows / c.rows, bgr.cols / c.cols,
                          bgr.rows / c.rows);
      const int n = c.leds_in_cell[std::size_t(r) * c.cols + k];
      if (n > 0) cv::rectangle(tint, cell, {0, 40 + 10.0 * std::min(n, 20), 0}, cv::FILLED);
      cv::rectangle(bgr, cell, {90, 90, 90}, 1);
    }
  }
  cv::addWeighted(tint, 0.35, bgr, 0.65, 0, bgr);
  cv::putText(bgr, c.caption, {8, bgr.rows - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.42, {255, 255, 255},
              1, cv::LINE_AA);
}

}  // namespace

cv::Mat draw_preview(const TrackedFrame& t, const std::string& title) {
  cv::Mat bgr;
  cv::cvtColor(t.frame.image, bgr, cv::COLOR_GRAY2BGR);
  const device::Overlay& o = t.overlay;
  const auto pt = [](const cv::Point2d& p) { return cv::Point(cvRound(p.x), cvRound(p.y)); };
  for (const auto& p : o.targets) cv::circle(bgr, pt(p), 6, {0, 200, 255}, 1, cv::LINE_AA);
  for (const auto& [name, p] : o.labels)
    cv::putText(bgr, name, pt(p) + cv::Point(8, -8), cv::FONT_HERSHEY_SIMPLEX, 0.45, {80, 255, 80},
                1, cv::LINE_AA);
  if (o.axes) {
    const auto& a = *o.axes;
    cv::line(bgr, pt(a[0]), pt(a[1]), {0, 0, 255}, 2, cv::LINE_AA);  // x red
    cv::line(bgr, pt(a[0]), pt(a[2]), {0, 255, 0}, 2, cv::LINE_AA);  // y green
    cv::line(bgr, pt(a[0]), pt(a[3]), {255, 0, 0}, 2, cv::LINE_AA);  // z blue
  }
  if (o.screen) {
    const auto& s = *o.screen;
    for (int i = 0; i < 4; ++i)
      cv::line(bgr, pt(s[static_cast<std::size_t>(i)]),
               pt(s[static_cast<std::size_t>((i + 1) % 4)]), {255, 200, 0}, 1, cv::LINE_AA);
  }
  if (o.cursor) {
    cv::drawMarker(bgr, pt(*o.cursor), {0, 0, 255}, cv::MARKER_CROSS, 16, 2);
  }
  if (o.coverage) draw_coverage(bgr, *o.coverage);
  std::string line = title + "  frame " + std::to_string(t.frame.index) + "  " + o.state;
  if (o.state.empty() && !t.samples.empty()) line += state_text(t.samples.front());
  cv::putText(bgr, line, {8, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {255, 255, 255}, 1, cv::LINE_AA);
  return bgr;
}

PreviewNode::PreviewNode(std::string name, bool window, std::string dump_path)
    : graph::Writer<TrackedFrame>(name),
      window_(window),
      dump_path_(std::move(dump_path)),
      title_("vg-tracker " + name) {
  if (window_) {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
      throw std::runtime_error("--preview needs an X display (DISPLAY is not set; try xvfb-run)");
  }
}

void PreviewNode::write(const TrackedFrame& tracked) {
  last_ = draw_preview(tracked, name());
  ++shown_;
  if (window_) {
    std::lock_guard l(highgui_mutex());
    cv::imshow(title_, last_);
    cv::waitKey(1);
  }
}

void PreviewNode::flush() {
  if (!dump_path_.empty() && !last_.empty())
    if (!cv::imwrite(dump_path_, last_))
      throw std::runtime_error("--preview-dump: cannot write " + dump_path_);
  if (window_) {
    std::lock_guard l(highgui_mutex());
    cv::destroyWindow(title_);
  }
}

}  // namespace vg::app
