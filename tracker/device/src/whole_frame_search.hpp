#pragma once
// Internal: the LED mice's whole-frame search. With the fixed threshold, a frame over the
// detector's cap whose background noise crosses the threshold (a camera's high gain or long
// exposure lifts the dark background: at gain 4 its 6 DN become 24 +- 9 DN, thousands of noise
// blobs, and the cap's largest are then noise as large as an LED, from which a wrong pattern
// can be picked) is searched again with the threshold raised to the background's median + k
// robust sigmas. Frames under the cap, or whose background is below the fixed threshold
// anyway, are searched once, as before.
#include <algorithm>

#include <opencv2/core/mat.hpp>

#include "vg/detect/blob_detector.hpp"
#include "vg/detect/preprocess.hpp"

namespace vg::device::detail {

// `adaptive`: the raised threshold on every frame (Mouse4dProcessing / Mouse6dProcessing::
// adaptive_threshold). The detections are valid until the detector's next search.
inline detect::Detections search_whole_frame(detect::BlobDetector& detector,
                                             const detect::DetectParams& fixed,
                                             const cv::Mat& image, bool adaptive, double k) {
  const bool grey = !image.empty() && image.type() == CV_8UC1;
  detector.set_params(fixed);
  if (!grey) return detector.detect(image);
  if (adaptive) {
    detect::DetectParams p = fixed;
    p.threshold = std::max(p.threshold, detect::background_sigma_threshold(image, k));
    detector.set_params(p);
    return detector.detect(image);
  }
  const detect::Detections d = detector.detect(image);
  if (!d.capped) return d;
  const int raised = detect::background_sigma_threshold(image, k);
  if (raised <= fixed.threshold) return d;
  detect::DetectParams p = fixed;
  p.threshold = raised;
  detector.set_params(p);
  const detect::Detections again = detector.detect(image);
  detector.set_params(fixed);  // only the parameters: the detections stay valid
  return again;
}

}  // namespace vg::device::detail
