#pragma once
// Small composable preprocessing steps (Laberge 3.1): thresholds, median filter, morphology.
// All take and give CV_8UC1 images; dst may be reused across frames without reallocating.
#include <array>
#include <cstdint>

#include <opencv2/core/mat.hpp>

namespace vg::detect {

using Histogram = std::array<std::uint32_t, 256>;

Histogram histogram(const cv::Mat& grey);

// Otsu's threshold: the level that maximises the between-class variance of the histogram.
// Pixels strictly above the returned level form the bright class.
int otsu_threshold(const Histogram& h);
int otsu_threshold(const cv::Mat& grey);

// For a mostly dark image with a few bright targets: background level (histogram median)
// plus k robust standard deviations (1.4826 x median absolute deviation, at least 1 DN).
int background_sigma_threshold(const Histogram& h, double k = 6.0);
int background_sigma_threshold(const cv::Mat& grey, double k = 6.0);

// The median of a histogram (the background level of a mostly dark image).
int histogram_median(const Histogram& h);

// dst = 255 where src > level, 0 elsewhere.
void binarize(const cv::Mat& src, cv::Mat& dst, int level);
// dst = 255 - src (dark squares on white paper become bright targets).
void invert(const cv::Mat& src, cv::Mat& dst);
// Median filter with an odd square kernel (3 or 5 for shot noise).
void median(const cv::Mat& src, cv::Mat& dst, int ksize = 3);

enum class Morph { erode, dilate, open, close };
// Morphology with an elliptic (ksize x ksize) structuring element.
void morphology(const cv::Mat& src, cv::Mat& dst, Morph op, int ksize = 3);

}  // namespace vg::detect
