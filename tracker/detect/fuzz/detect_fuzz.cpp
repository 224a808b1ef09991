// libFuzzer target for the detectors and the input conversion: any bytes
// become a frame (size, type, settings and search area from the first bytes), which must
// give a status and targets inside the image, never a crash or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <opencv2/core.hpp>

#include "vg/detect/blob_detector.hpp"
#include "vg/detect/input.hpp"
#include "vg/detect/red_blue_detector.hpp"

namespace {

constexpr std::size_t kHeader = 10;

void check(const vg::detect::Detections& d, const cv::Mat& image) {
  if (!d.ok()) return;
  if (d.targets.size() > d.found) std::abort();
  for (const auto& t : d.targets) {
    const bool inside = t.bbox.x >= 0 && t.bbox.y >= 0 && t.bbox.x + t.bbox.width <= image.cols &&
                        t.bbox.y + t.bbox.height <= image.rows;
    if (!inside || t.area <= 0 || t.area > t.bbox.area()) std::abort();
    if (!(t.centre.x >= -0.5 && t.centre.x <= image.cols - 0.5 && t.centre.y >= -0.5 &&
          t.centre.y <= image.rows - 0.5)) {
      std::abort();  // also catches NaN
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < kHeader) return 0;
  const int width = data[0] % 97;  // 0 gives an empty image
  const int height = data[1] % 67;
  const int types[] = {CV_8UC1, CV_8UC1, CV_8UC1, CV_8UC3, CV_16UC1, CV_8UC4, CV_32FC1, CV_16UC3};
  const int type = types[data[2] % 8];
  vg::detect::DetectParams p;
  p.threshold = static_cast<int>(data[3]) - 1;  // -1 .. 254
  p.connectivity =
      (data[4] & 1) != 0 ? vg::detect::Connectivity::four : vg::detect::Connectivity::eight;
  p.refinement = static_cast<vg::detect::Refinement>((data[4] >> 1) % 3);
  p.reject_border = (data[4] & 8) != 0;
  p.refine_margin = (data[4] >> 4) % 4;
  p.background = (data[5] & 1) != 0 ? data[5] : -1;
  p.max_targets = data[6] % 9;
  p.min_area = data[7] % 4;
  const cv::Rect roi(static_cast<int>(data[8] % 120) - 10, static_cast<int>(data[9] % 90) - 10,
                     data[8] / 4 + 1, data[9] / 4 + 1);

  cv::Mat frame(height, width, type, cv::Scalar::all(0));
  const std::size_t bytes = frame.total() * frame.elemSize();
  const std::size_t payload = size - kHeader;
  for (std::size_t i = 0; i < bytes && payload > 0; ++i) {
    frame.data[i] = data[kHeader + i % payload];
  }
  if (type == CV_32FC1 && !frame.empty()) frame.setTo(0.0f, frame != frame);  // no NaN

  cv::Mat grey;
  std::string why;
  if (!vg::detect::to_grey8(frame, grey, &why, 8 + data[5] % 9)) {
    if (why.empty()) std::abort();
    grey = frame;  // the detectors must refuse it themselves
  }
  vg::detect::BlobDetector blob(p);
  vg::detect::RedBlueDetector red_blue(p);
  for (vg::detect::Detector* det :
       {static_cast<vg::detect::Detector*>(&blob), static_cast<vg::detect::Detector*>(&red_blue)}) {
    const auto full = det->detect(grey);
    if (grey.type() != CV_8UC1 && full.ok()) std::abort();
    check(full, grey);
    check(det->detect(grey, roi), grey);
  }
  return 0;
}
