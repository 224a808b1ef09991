#include "vg/protocol/mouse4d_processor.hpp"

#include <algorithm>

#include "vg/detect/preprocess.hpp"
#include "vg/pose4/windowed_centroid.hpp"

namespace vg::protocol {

Mouse4dProcessing default_mouse4d_processing() {
  Mouse4dProcessing p;
  p.detect.threshold = 25;
  p.detect.min_area = 2;
  p.detect.max_area = 5000;
  p.detect.max_targets = 64;
  p.detect.refinement = detect::Refinement::weighted;
  p.device.led_diameter_m = 0.003;  // vg::synth::mouse4d_device: 3 mm LEDs
  p.rules.min_depth_m = 0.10;
  p.rules.max_depth_m = 5.0;
  return p;
}

Mouse4dProcessor::Mouse4dProcessor(std::shared_ptr<const pose4::Pose4Model> model,
                                   Mouse4dProcessing config)
    : config_(config),
      detector_(config.detect),
      estimator_(std::move(model), config.device, config.rules) {}

void Mouse4dProcessor::add_spot(const cv::Mat& image, const detect::Target& t) {
  pose4::Spot s = pose4::spot_from(t);
  if (config_.windowed_centroid)
    if (const auto c = pose4::windowed_centroid(image, s.centroid, s.area, config_.centroid))
      s.centroid = *c;
  spots_.push_back(s);
}

bool Mouse4dProcessor::detect_full(const cv::Mat& image) {
  ++full_searches_;
  if (config_.adaptive_threshold && !image.empty() && image.type() == CV_8UC1) {
    detect::DetectParams p = config_.detect;
    p.threshold =
        std::max(p.threshold, detect::background_sigma_threshold(image, config_.adaptive_k));
    detector_.set_params(p);
  }
  const detect::Detections d = detector_.detect(image);
  spots_.clear();
  capped_ = d.capped;
  for (const detect::Target& t : d.targets) add_spot(image, t);
  return d.ok();
}

bool Mouse4dProcessor::detect_windows(const cv::Mat& image) {
  spots_.clear();
  capped_ = false;
  for (int k = 0; k < 2; ++k) {
    const pose4::Spot& s = track_[k];
    const cv::Point2d predicted = s.centroid + velocity_[k];
    const double half =
        2 * std::sqrt(std::max(s.area, 1.0)) + cv::norm(velocity_[k]) + config_.roi_margin_px;
    const cv::Rect roi(static_cast<int>(std::floor(predicted.x - half)),
                       static_cast<int>(std::floor(predicted.y - half)),
                       static_cast<int>(std::ceil(2 * half)) + 1,
                       static_cast<int>(std::ceil(2 * half)) + 1);
    const detect::Detections d = detector_.detect(image, roi);
    if (!d.ok() || d.targets.size() != 1) return false;
    // A target cut by the window's edge may be a neighbour entering it: search whole.
    const cv::Rect b = d.targets[0].bbox;
    const cv::Rect clipped = roi & cv::Rect(0, 0, image.cols, image.rows);
    if (b.x <= clipped.x || b.y <= clipped.y || b.x + b.width >= clipped.x + clipped.width ||
        b.y + b.height >= clipped.y + clipped.height)
      return false;
    add_spot(image, d.targets[0]);
  }
  return true;
}

pose4::Result Mouse4dProcessor::process(const cv::Mat& image) {
  pose4::Result r;
  bool done = false;
  if (config_.roi_tracking && have_track_ && detect_windows(image)) {
    r = estimator_.estimate(spots_);
    done = r.tracking();
  }
  if (!done) {
    detect_full(image);
    r = estimator_.estimate(spots_);
    if (capped_) {  // more targets than we looked at: we cannot know the pair is unique
      r.pose.reset();
      r.reason = pose4::LostReason::TooManyLeds;
    }
  }
  if (config_.roi_tracking) {
    if (r.tracking()) {
      // Keep A and B in a fixed order so that each window follows the same LED.
      std::array<pose4::Spot, 2> now{spots_[r.spot_index[0]], spots_[r.spot_index[1]]};
      if (have_track_ && cv::norm(now[0].centroid - track_[1].centroid) +
                                 cv::norm(now[1].centroid - track_[0].centroid) <
                             cv::norm(now[0].centroid - track_[0].centroid) +
                                 cv::norm(now[1].centroid - track_[1].centroid))
        std::swap(now[0], now[1]);
      for (int k = 0; k < 2; ++k)
        velocity_[k] = have_track_ ? now[k].centroid - track_[k].centroid : cv::Point2d(0, 0);
      track_ = now;
      have_track_ = true;
    } else {
      have_track_ = false;
    }
  }
  return r;
}

}  // namespace vg::protocol
