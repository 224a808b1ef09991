#include "vg/device/screen_corners.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace vg::device {

std::optional<std::array<cv::Point2d, 4>> find_screen_corners(const cv::Mat& bright) {
  if (bright.empty() || bright.type() != CV_8UC1) return std::nullopt;
  cv::Mat mask;
  cv::threshold(bright, mask, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  if (contours.empty()) return std::nullopt;
  const auto& largest = *std::max_element(contours.begin(), contours.end(), [](auto& a, auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
  const double area = cv::contourArea(largest);
  if (area < 0.02 * bright.total()) return std::nullopt;
  std::vector<cv::Point> quad;
  cv::approxPolyDP(largest, quad, 0.02 * cv::arcLength(largest, true), true);
  if (quad.size() != 4 || !cv::isContourConvex(quad)) return std::nullopt;
  // Sub-pixel corners: fit a line to each side's contour points and intersect neighbours.
  std::vector<cv::Point> dense;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  dense = *std::max_element(contours.begin(), contours.end(), [](auto& a, auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
  std::array<cv::Vec4f, 4> lines;
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d a = quad[static_cast<std::size_t>(k)],
                      b = quad[static_cast<std::size_t>((k + 1) % 4)];
    const cv::Point2d ab = b - a;
    const double len = std::hypot(ab.x, ab.y);
    std::vector<cv::Point2f> side;
    for (const auto& p : dense) {
      const cv::Point2d ap = cv::Point2d(p) - a;
      const double along = (ap.x * ab.x + ap.y * ab.y) / (len * len);
      const double off = std::abs(ap.x * ab.y - ap.y * ab.x) / len;
      if (along > 0.1 && along < 0.9 && off < 3.0)
        side.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
    }
    if (side.size() < 5) return std::nullopt;
    cv::fitLine(side, lines[static_cast<std::size_t>(k)], cv::DIST_HUBER, 0, 0.01, 0.01);
  }
  std::array<cv::Point2d, 4> corners;
  for (int k = 0; k < 4; ++k) {
    // Corner k is where side k-1 (ending at it) meets side k (starting at it).
    const cv::Vec4f& l1 = lines[static_cast<std::size_t>((k + 3) % 4)];
    const cv::Vec4f& l2 = lines[static_cast<std::size_t>(k)];
    const double det = l1[0] * (-l2[1]) - l1[1] * (-l2[0]);
    if (std::abs(det) < 1e-9) return std::nullopt;
    const double dx = l2[2] - l1[2], dy = l2[3] - l1[3];
    const double s = (dx * (-l2[1]) - dy * (-l2[0])) / det;
    corners[static_cast<std::size_t>(k)] = {l1[2] + s * l1[0], l1[3] + s * l1[1]};
  }
  // The mask's outer boundary runs through the outermost bright pixel centres; the screen's
  // edge lies half a pixel further out. Order: TL, TR, BR, BL by the sums and differences.
  const cv::Point2d c = (corners[0] + corners[1] + corners[2] + corners[3]) * 0.25;
  std::array<cv::Point2d, 4> ordered{};
  for (const auto& p : corners) {
    const int idx = p.x < c.x ? (p.y < c.y ? 0 : 3) : (p.y < c.y ? 1 : 2);
    cv::Point2d d = p - c;
    const double n = std::hypot(d.x, d.y);
    ordered[static_cast<std::size_t>(idx)] = p + d * (0.5 * std::sqrt(2.0) / std::max(n, 1e-9));
  }
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (cv::norm(ordered[static_cast<std::size_t>(i)] - ordered[static_cast<std::size_t>(j)]) < 1)
        return std::nullopt;  // two corners fell in the same quadrant
  return ordered;
}

}  // namespace vg::device
