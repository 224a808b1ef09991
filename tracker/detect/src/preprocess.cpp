#include "vg/detect/preprocess.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace vg::detect {

Histogram histogram(const cv::Mat& grey) {
  Histogram h{};
  if (grey.empty() || grey.type() != CV_8UC1) return h;
  for (int y = 0; y < grey.rows; ++y) {
    const auto* row = grey.ptr<std::uint8_t>(y);
    for (int x = 0; x < grey.cols; ++x) ++h[row[x]];
  }
  return h;
}

int otsu_threshold(const Histogram& h) {
  double total = 0.0;
  double sum_all = 0.0;
  for (int i = 0; i < 256; ++i) {
    total += h[static_cast<std::size_t>(i)];
    sum_all += static_cast<double>(i) * h[static_cast<std::size_t>(i)];
  }
  if (total <= 0.0) return 127;
  double w0 = 0.0;
  double sum0 = 0.0;
  double best = -1.0;
  int best_level = 0;
  for (int t = 0; t < 255; ++t) {  // classes [0, t] and [t + 1, 255]
    w0 += h[static_cast<std::size_t>(t)];
    sum0 += static_cast<double>(t) * h[static_cast<std::size_t>(t)];
    const double w1 = total - w0;
    if (w0 <= 0.0 || w1 <= 0.0) continue;
    const double d = sum0 / w0 - (sum_all - sum0) / w1;
    const double between = w0 * w1 * d * d;
    if (between > best) {
      best = between;
      best_level = t;
    }
  }
  return best_level;
}

int otsu_threshold(const cv::Mat& grey) { return otsu_threshold(histogram(grey)); }

int histogram_median(const Histogram& h) {
  std::uint64_t total = 0;
  for (const auto c : h) total += c;
  std::uint64_t acc = 0;
  for (int i = 0; i < 256; ++i) {
    acc += h[static_cast<std::size_t>(i)];
    if (2 * acc >= total && total > 0) return i;
  }
  return 0;
}

int background_sigma_threshold(const Histogram& h, double k) {
  const int med = histogram_median(h);
  Histogram dev{};
  for (int i = 0; i < 256; ++i)
    dev[static_cast<std::size_t>(std::abs(i - med))] += h[static_cast<std::size_t>(i)];
  const double sigma = std::max(1.0, 1.4826 * histogram_median(dev));
  return std::clamp(static_cast<int>(std::lround(med + k * sigma)), 0, 255);
}

int background_sigma_threshold(const cv::Mat& grey, double k) {
  return background_sigma_threshold(histogram(grey), k);
}

void binarize(const cv::Mat& src, cv::Mat& dst, int level) {
  cv::threshold(src, dst, level, 255, cv::THRESH_BINARY);
}

void invert(const cv::Mat& src, cv::Mat& dst) { cv::bitwise_not(src, dst); }

void median(const cv::Mat& src, cv::Mat& dst, int ksize) { cv::medianBlur(src, dst, ksize); }

void morphology(const cv::Mat& src, cv::Mat& dst, Morph op, int ksize) {
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(ksize, ksize));
  int code = cv::MORPH_OPEN;
  switch (op) {
    case Morph::erode:
      code = cv::MORPH_ERODE;
      break;
    case Morph::dilate:
      code = cv::MORPH_DILATE;
      break;
    case Morph::open:
      code = cv::MORPH_OPEN;
      break;
    case Morph::close:
      code = cv::MORPH_CLOSE;
      break;
  }
  cv::morphologyEx(src, dst, code, kernel);
}

}  // namespace vg::detect
