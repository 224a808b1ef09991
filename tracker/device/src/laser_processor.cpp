#include "vg/device/laser_processor.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <opencv2/imgproc.hpp>

#include "vg/detect/windowed_centroid.hpp"
#include "vg/device/device_error.hpp"
#include "vg/device/screen_corners.hpp"

#include "roi_window.hpp"

namespace vg::device {
namespace {

detect::DetectParams spot_params(const LaserProcessing& o) {
  detect::DetectParams p;
  p.threshold = o.spot_threshold;
  p.min_area = 1;
  p.max_targets = 32;
  return p;
}

// The standard normal deviate z with P(N(0, 1) <= z) = q (bisection on erfc).
double normal_deviate(double q) {
  double lo = -8, hi = 8;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < q ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Whether one of the n bytes at p is above t (t < 255).
bool any_above(const std::uint8_t* p, int n, int t) {
  int i = 0;
#if defined(__SSE2__)
  const __m128i above = _mm_set1_epi8(static_cast<char>(t + 1));
  __m128i m = _mm_setzero_si128();
  for (; i + 16 <= n; i += 16)
    m = _mm_max_epu8(m, _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + i)));
  if (_mm_movemask_epi8(_mm_cmpeq_epi8(_mm_max_epu8(m, above), m)) != 0) return true;
#endif
  for (; i < n; ++i)
    if (p[i] > t) return true;
  return false;
}

using detail::cut_by;
using detail::norm;

}  // namespace

LaserProcessor::LaserProcessor(LaserProcessing config)
    : config_(config), detector_(spot_params(config)) {
  if (config_.screen_width <= 0 || config_.screen_height <= 0)
    throw std::invalid_argument("laser: the screen size must be positive");
  if (config_.calibration_frames < 1)
    throw std::invalid_argument("laser: at least one calibration frame is needed");
  if (config_.min_calibration_frames < 1)
    throw std::invalid_argument("laser: min_calibration_frames must be at least 1");
  if (config_.calibration_change_dn < 1 || !(config_.calibration_change_fraction >= 0.0))
    throw std::invalid_argument(
        "laser: calibration_change_dn must be >= 1 and calibration_change_fraction >= 0");
  if (!(config_.background_quantile > 0.5 && config_.background_quantile < 1.0) ||
      config_.background_samples < 16 ||
      !(config_.background_release > 0.0 && config_.background_release <= 1.0))
    throw std::invalid_argument(
        "laser: background quantile must be in (0.5, 1), samples >= 16, release in (0, 1]");
  background_z_ = normal_deviate(config_.background_quantile);
  clicks_.emplace(config_.clicks, config_.screen_width, config_.screen_height);
}

// Each row's span [begin, end) inside a convex mask, for rows 0, step, 2 step, ...
std::vector<LaserProcessor::RowSpan> LaserProcessor::row_spans(const cv::Mat& mask, int step) {
  std::vector<RowSpan> spans;
  for (int r = 0; r < mask.rows; r += step) {
    const auto* row = mask.ptr<std::uint8_t>(r);
    int c0 = 0;
    while (c0 < mask.cols && row[c0] == 0) ++c0;
    int c1 = c0;
    while (c1 < mask.cols && row[c1] != 0) ++c1;
    if (c1 > c0) spans.push_back({r, c0, c1});
  }
  return spans;
}

void LaserProcessor::prepare_background(const cv::Mat& inside) {
  // Each row's span inside the (eroded, convex) screen. A frame samples every
  // background_row_step-th of these rows (a different set each frame) at every
  // kBackgroundColumnStep-th pixel: whole cache lines, which a sparse 2-D grid of a frame
  // fresh from the camera is not (one miss per sample doubled the laser's time per frame).
  background_rows_ = row_spans(inside, 1);
  int area = 0;
  for (const RowSpan& span : background_rows_) area += span.end - span.begin;
  background_row_step_ = std::max(
      1, static_cast<int>(std::lround(static_cast<double>(area) /
                                      (kBackgroundColumnStep * config_.background_samples))));
  background_phase_ = 0;
  background_.reset();
}

void LaserProcessor::accumulate(const Frame& frame, LaserResult& out) {
  out.state = TrackingState::Initialising;
  out.overlay.state = "initialising: screen calibration";
  if (frame.image.empty() || frame.image.type() != CV_8UC1) return;
  if (accumulated_.empty() || accumulated_.size() != frame.image.size()) {
    accumulated_ = cv::Mat::zeros(frame.image.size(), CV_32F);
    accumulated_sq_ = cv::Mat::zeros(frame.image.size(), CV_32F);
    accumulated_frames_ = 0;
  } else if (accumulated_frames_ > 0 && differs_from_first_calibration_frame(frame.image)) {
    if (accumulated_frames_ >=
        std::min(config_.min_calibration_frames, config_.calibration_frames)) {
      finish_calibration(frame, out);  // on the frames before this one, which is not used
      return;
    }
    accumulated_frames_ = 0;
    out.overlay.state = "initialising: the screen changed during calibration, restarting";
  }
  if (accumulated_frames_ == 0) {
    if (!calibration_first_.empty()) {  // a retry: the same buffers, no fresh pages
      accumulated_.setTo(0);
      accumulated_sq_.setTo(0);
    }
    frame.image.copyTo(calibration_first_);
  }
  cv::accumulate(frame.image, accumulated_);
  cv::accumulateSquare(frame.image, accumulated_sq_);
  if (++accumulated_frames_ < config_.calibration_frames) return;
  finish_calibration(frame, out);
}

bool LaserProcessor::differs_from_first_calibration_frame(const cv::Mat& image) {
  cv::absdiff(image, calibration_first_, calibration_diff_);
  cv::threshold(calibration_diff_, calibration_diff_, config_.calibration_change_dn, 255,
                cv::THRESH_BINARY);
  return cv::countNonZero(calibration_diff_) >
         config_.calibration_change_fraction * static_cast<double>(image.total());
}

void LaserProcessor::finish_calibration(const Frame& frame, LaserResult& out) {
  const double n = accumulated_frames_;
  accumulated_frames_ = 0;
  // No full-size float temporaries: each was a megabyte of fresh pages (page faults cost
  // more than the arithmetic, docs/device.md).
  cv::Mat mean;
  accumulated_.convertTo(mean, CV_8U, 1.0 / n);
  take_lens(mean);
  const auto corners = find_screen_corners(mean, lens_ ? &*lens_ : nullptr);
  if (!corners) {
    out.overlay.state = "initialising: screen not found, retrying";
    return;
  }
  ScreenCalibration s;
  s.undistorted_corners_px = *corners;
  s.lens_corrected = lens_.has_value();
  s.lens_estimated = lens_ && !config_.camera.calibrated;
  s.plumb_k1 = plumb_ ? plumb_->k1 : 0.0;
  s.plumb_rms_px = plumb_ ? plumb_->rms_px : 0.0;
  s.plumb_rms_straight_px = plumb_ ? plumb_->rms_straight_px : 0.0;
  for (std::size_t i = 0; i < 4; ++i)
    s.corners_px[i] = lens_ ? distort_pixel(*lens_, (*corners)[i]) : (*corners)[i];
  const auto w = static_cast<float>(config_.screen_width);
  const auto h = static_cast<float>(config_.screen_height);
  const std::vector<cv::Point2f> src{(*corners)[0], (*corners)[1], (*corners)[2], (*corners)[3]};
  const std::vector<cv::Point2f> dst{{0, 0}, {w, 0}, {w, h}, {0, h}};
  s.homography = cv::Matx33d(cv::getPerspectiveTransform(src, dst));
  s.camera_width = frame.image.cols;
  s.camera_height = frame.image.rows;
  s.screen_width = config_.screen_width;
  s.screen_height = config_.screen_height;
  screen_polygon_ = seen_outline(s);
  // The white level and its noise inside the screen (its border left out: the edge blur).
  cv::Mat inside = cv::Mat::zeros(mean.size(), CV_8U);
  cv::fillConvexPoly(inside, screen_polygon_, cv::Scalar(255));
  screen_rows_ = row_spans(inside, 2);
  cv::erode(inside, inside, cv::getStructuringElement(cv::MORPH_RECT, {7, 7}));
  double level_sum = 0, variance_sum = 0;
  std::int64_t count = 0;
  for (int r = 0; r < inside.rows; ++r) {
    const auto* m = inside.ptr<std::uint8_t>(r);
    const auto* sum = accumulated_.ptr<float>(r);
    const auto* sq = accumulated_sq_.ptr<float>(r);
    for (int c = 0; c < inside.cols; ++c) {
      if (m[c] == 0) continue;
      const double mu = sum[c] / n;
      level_sum += mu;
      variance_sum += sq[c] / n - mu * mu;
      ++count;
    }
  }
  accumulated_.release();
  accumulated_sq_.release();
  calibration_first_.release();
  calibration_diff_.release();
  const double pixels = static_cast<double>(std::max<std::int64_t>(count, 1));
  s.white_dn = level_sum / pixels;
  s.noise_dn = std::sqrt(std::max(0.0, variance_sum / pixels) * n / std::max(1.0, n - 1));
  prepare_background(inside);
  const cv::Rect image_rect(0, 0, frame.image.cols, frame.image.rows);
  screen_box_ = cv::boundingRect(screen_polygon_) & image_rect;
  track_.reset();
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

void LaserProcessor::take_lens(const cv::Mat& image) {
  lens_.reset();
  plumb_.reset();
  const camera::CameraModel model = camera_for_frame(config_.camera, image.cols, image.rows);
  if (config_.camera.calibrated) {
    if (model.has_distortion()) lens_ = model;
    return;
  }
  if (!config_.estimate_lens) return;
  plumb_ = estimate_radial_distortion(image, model);
  if (!plumb_ || std::abs(plumb_->k1) < config_.plumb_min_k1 ||
      !(plumb_->rms_px < plumb_->rms_straight_px))
    return;
  lens_ = camera::CameraModel(model.intrinsics(), model.image_size(), {plumb_->k1, 0.0, 0.0, 0.0});
}

std::vector<cv::Point> LaserProcessor::seen_outline(const ScreenCalibration& s) const {
  std::vector<cv::Point> outline;
  if (!lens_) {
    for (const auto& p : s.corners_px) outline.emplace_back(cv::Point(p));
    return outline;
  }
  constexpr int kPerSide = 16;
  for (std::size_t k = 0; k < 4; ++k) {
    const cv::Point2d a = s.undistorted_corners_px[k], b = s.undistorted_corners_px[(k + 1) % 4];
    for (int i = 0; i < kPerSide; ++i) {
      const cv::Point2d p =
          distort_pixel(*lens_, a + (b - a) * (static_cast<double>(i) / kPerSide));
      const cv::Point q(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
      if (outline.empty() || outline.back() != q) outline.push_back(q);
    }
  }
  return outline;
}

void LaserProcessor::follow_background(const cv::Mat& image, LaserResult& out) {
  const int floor_t = config_.spot_threshold;
  const int max_t = std::max(config_.spot_threshold, config_.max_spot_threshold);
  int t = screen_->spot_threshold;
  out.washed_out = !screen_->spot_detectable;
  saturated_only_ = false;
  out.background_dn = screen_->white_dn;
  if (config_.adaptive_threshold && config_.follow_background && !background_rows_.empty()) {
    std::array<int, 256> histogram{};
    int samples = 0;
    for (std::size_t i = static_cast<std::size_t>(background_phase_); i < background_rows_.size();
         i += static_cast<std::size_t>(background_row_step_)) {
      const RowSpan& span = background_rows_[i];
      const auto* row = image.ptr<std::uint8_t>(span.row);
      for (int c = span.begin; c < span.end; c += kBackgroundColumnStep) ++histogram[row[c]];
      samples += (span.end - span.begin + kBackgroundColumnStep - 1) / kBackgroundColumnStep;
    }
    background_phase_ = (background_phase_ + 1) % background_row_step_;
    const auto tail = static_cast<int>(
        std::ceil((1.0 - config_.background_quantile) * static_cast<double>(samples)));
    int level = 255;
    for (int count = 0; level > 0; --level)
      if ((count += histogram[static_cast<std::size_t>(level)]) >= tail) break;
    const double q = level;
    if (!background_ || q >= *background_)
      background_ = q;
    else
      *background_ += config_.background_release * (q - *background_);
    // Shot noise: the variance grows with the level (never taken below the calibrated one).
    const double white = std::max(screen_->white_dn, 1.0);
    const double sigma = screen_->noise_dn * std::sqrt(std::max(*background_, white) / white);
    const double needed = std::ceil(*background_ + (config_.spot_noise_k - background_z_) * sigma);
    out.background_dn = *background_;
    out.washed_out = needed > max_t;
    saturated_only_ = config_.saturated_at_floor && needed < floor_t;
    t = std::clamp(static_cast<int>(needed), floor_t, max_t);
  }
  out.spot_threshold = t;
  if (detector_.params().threshold != t) {
    detect::DetectParams p = detector_.params();
    p.threshold = t;
    detector_.set_params(p);
  }
}

const detect::Target* LaserProcessor::best_spot(const cv::Mat& image, const cv::Rect& area,
                                                LaserResult& out) {
  last_detections_ = detector_.detect(image, area);
  const detect::Target* best = nullptr;     // the brightest peak, then the larger area
  const detect::Target* tracked = nullptr;  // the one nearest the tracked spot's prediction
  cv::Point2d at;
  int half = 0;
  if (track_) at = predicted(dt_s_, &half);
  double tracked_d = 0;
  for (const auto& t : last_detections_.targets) {
    out.overlay.targets.push_back(t.centre);
    if (t.area > config_.max_spot_area_px || t.area < config_.min_spot_area_px) continue;
    if (cv::pointPolygonTest(screen_polygon_, cv::Point2f(t.centre), false) < 0) continue;
    if (saturated_only_ && t.peak < std::max(config_.spot_threshold, config_.max_spot_threshold))
      continue;
    if (!best || t.peak > best->peak || (t.peak == best->peak && t.area > best->area)) best = &t;
    if (!track_) continue;
    const double d = std::max(std::abs(t.centre.x - at.x), std::abs(t.centre.y - at.y));
    if (d <= half + 0.5 && (!tracked || d < tracked_d)) tracked = &t, tracked_d = d;
  }
  if (!tracked || tracked == best) return best;
  const bool clearly_better =
      best->peak >= tracked->peak + config_.handover_peak_dn ||
      (best->peak >= tracked->peak && best->area >= config_.handover_area_ratio * tracked->area);
  return clearly_better ? best : tracked;
}

void LaserProcessor::set_cursor(const cv::Mat& image, const detect::Target& best,
                                LaserResult& out) {
  spot_area_px_ = best.area;
  cv::Point2d spot(best.centre);
  if (config_.windowed_centroid)
    if (const auto c = detect::windowed_centroid(image, spot, best.area)) spot = *c;
  const cv::Point2d straight = lens_ ? undistort_pixel(*lens_, spot) : spot;
  const cv::Vec3d p = screen_->homography * cv::Vec3d(straight.x, straight.y, 1.0);
  if (std::abs(p[2]) > 1e-12) {
    out.cursor_px = cv::Point2d(p[0] / p[2], p[1] / p[2]);
    out.spot_px = spot;
    out.overlay.cursor = out.spot_px;
    out.state = TrackingState::Tracking;
  }
}

cv::Point2d LaserProcessor::predicted(double dt_s, int* half) const {
  const detail::Prediction p =
      detail::predict(track_->position, track_->velocity, track_->radius_px, dt_s,
                      config_.roi.margin_px, config_.roi.max_speed_px_s);
  *half = detail::half_size(p.reach_px);
  return p.centre;
}

bool LaserProcessor::spot_in_window(const cv::Mat& image, double dt_s, cv::Rect& window,
                                    LaserResult& out) {
  int half = 0;
  const cv::Point2d at = predicted(dt_s, &half);
  window = detail::window_around(at, half) & screen_box_;
  if (window.empty()) return false;
  const detect::Target* best = best_spot(image, window, out);
  if (!best || cut_by(best->bbox, window, image.size())) return false;
  set_cursor(image, *best, out);
  return out.cursor_px.has_value();
}

bool LaserProcessor::bright_outside(const cv::Mat& image, const cv::Rect& window, int threshold) {
  ++check_phase_;
  if (threshold >= 255) return false;
  // A valid spot (>= 3 connected pixels above the threshold) has 3 of them within 2 px of any
  // of its pixels: a lone noisy pixel or pair above the threshold is not worth a full search.
  const int need = std::max(1, std::min(3, static_cast<int>(std::ceil(config_.min_spot_area_px))));
  const auto spot_at = [&](int r, const std::uint8_t* p, int n, int c0) {
    for (int i = 0; i < n; ++i) {
      if (p[i] <= threshold) continue;
      const int c = c0 + i;
      int count = 0;
      for (int y = std::max(0, r - 2); y <= std::min(image.rows - 1, r + 2); ++y) {
        const auto* q = image.ptr<std::uint8_t>(y);
        for (int x = std::max(0, c - 2); x <= std::min(image.cols - 1, c + 2); ++x)
          count += q[x] > threshold;
      }
      if (count >= need) return true;
    }
    return false;
  };
  const auto check = [&](int r, const std::uint8_t* row, int begin, int end) {
    return end > begin && any_above(row + begin, end - begin, threshold) &&
           spot_at(r, row + begin, end - begin, begin);
  };
  // This frame's band of the rows: the screen is covered every screen_check_frames frames.
  const auto n = screen_rows_.size();
  const auto bands = static_cast<std::size_t>(std::max(1, config_.roi.screen_check_frames));
  const std::size_t band = static_cast<std::size_t>(check_phase_) % bands;
  const int wx1 = window.x + window.width, wy1 = window.y + window.height;
  for (std::size_t i = band * n / bands; i < (band + 1) * n / bands; ++i) {
    const RowSpan& span = screen_rows_[i];
    const auto* row = image.ptr<std::uint8_t>(span.row);
    if (span.row < window.y || span.row >= wy1) {
      if (check(span.row, row, span.begin, span.end)) return true;
      continue;
    }
    if (check(span.row, row, span.begin, std::min(span.end, window.x)) ||
        check(span.row, row, std::max(span.begin, wx1), span.end))
      return true;
  }
  return false;
}

void LaserProcessor::update_track(const LaserResult& out, double dt_s) {
  if (!out.spot_px || !out.cursor_px) {
    track_.reset();
    return;
  }
  SpotTrack next;
  next.position = *out.spot_px;
  next.velocity = track_ && dt_s > 0 ? (next.position - track_->position) / dt_s : cv::Point2d();
  next.radius_px = std::sqrt(std::max(1.0, spot_area_px_) / std::numbers::pi) + 1;
  track_ = next;
}

void LaserProcessor::track(const Frame& frame, LaserResult& out) {
  out.overlay.screen = screen_->corners_px;
  out.state = TrackingState::Lost;
  const cv::Mat& image = frame.image;
  if (image.empty() || image.type() != CV_8UC1 || image.cols != screen_->camera_width ||
      image.rows != screen_->camera_height) {
    out.overlay.state = "lost: not an 8-bit grey frame of the calibrated size";
    track_.reset();
    return;
  }
  const double dt_s = frame.capture_ns > last_capture_ns_ && last_capture_ns_ > 0
                          ? static_cast<double>(frame.capture_ns - last_capture_ns_) * 1e-9
                          : config_.roi.frame_period_s;
  last_capture_ns_ = frame.capture_ns;
  follow_background(image, out);
  if (out.washed_out) {
    out.overlay.state = "lost: screen washed out (background " +
                        std::to_string(static_cast<int>(std::lround(out.background_dn))) +
                        " DN), no cursor";
    track_.reset();
    return;
  }
  dt_s_ = dt_s;
  cv::Rect window;
  bool from_window = config_.roi.enabled && track_ && spot_in_window(image, dt_s, window, out);
  // Another spot elsewhere on the screen: the full search and its hand-over rule decide.
  if (from_window && config_.roi.screen_check_frames > 0)
    from_window = !bright_outside(image, window, out.spot_threshold);
  if (from_window) {
    out.from_roi = true;
  } else {
    out.overlay.targets.clear();
    out.cursor_px.reset();
    out.spot_px.reset();
    out.state = TrackingState::Lost;
    if (const detect::Target* best = best_spot(image, screen_box_, out))
      set_cursor(image, *best, out);
  }
  update_track(out, dt_s);
  out.overlay.state = out.cursor_px ? "tracking" : "lost: no laser spot";
}

LaserResult LaserProcessor::process(const Frame& frame) {
  LaserResult out;
  out.frame = frame.index;
  out.capture_ns = frame.capture_ns;
  if (!screen_) {
    accumulate(frame, out);
    out.click = clicks_->reset();
    return out;
  }
  track(frame, out);
  const cv::Mat& image = frame.image;
  const bool usable = !out.washed_out && !image.empty() && image.type() == CV_8UC1 &&
                      image.cols == screen_->camera_width && image.rows == screen_->camera_height;
  out.click = usable ? clicks_->update(frame.capture_ns, out.cursor_px) : clicks_->reset();
  if (out.click && out.click->pressed)
    out.overlay.state +=
        out.click->kind == ClickKind::Dwell ? ", click (dwell)" : ", click (blink)";
  return out;
}

}  // namespace vg::device
