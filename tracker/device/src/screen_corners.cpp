#include "vg/device/screen_corners.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace vg::device {

cv::Point2d undistort_pixel(const camera::CameraModel& lens, const cv::Point2d& px) {
  if (!lens.has_distortion()) return px;
  const Eigen::Vector2d n = lens.undistort_normalised(Eigen::Vector2d(px.x, px.y));
  return {lens.fx() * n.x() + lens.skew() * n.y() + lens.cx(), lens.fy() * n.y() + lens.cy()};
}

cv::Point2d distort_pixel(const camera::CameraModel& lens, const cv::Point2d& undistorted_px) {
  if (!lens.has_distortion()) return undistorted_px;
  const Eigen::Vector2d n = lens.distorted_normalised({undistorted_px.x, undistorted_px.y});
  const Eigen::Vector2d uv = lens.distort(n);
  return {uv.x(), uv.y()};
}

namespace {

struct Outline {
  std::vector<cv::Point> quad;   // the screen's four corners, roughly (approxPolyDP)
  std::vector<cv::Point> dense;  // every boundary pixel of the screen's blob
};

// The largest bright blob's boundary, when it is a convex quadrilateral covering a fair part
// of the image.
std::optional<Outline> screen_outline(const cv::Mat& bright) {
  if (bright.empty() || bright.type() != CV_8UC1) return std::nullopt;
  cv::Mat mask;
  cv::threshold(bright, mask, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return std::nullopt;
  Outline o;
  o.dense = *std::max_element(contours.begin(), contours.end(), [](auto& a, auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
  if (cv::contourArea(o.dense) < 0.02 * bright.total()) return std::nullopt;
  cv::approxPolyDP(o.dense, o.quad, 0.02 * cv::arcLength(o.dense, true), true);
  if (o.quad.size() != 4 || !cv::isContourConvex(o.quad)) return std::nullopt;
  return o;
}

// Sum of squared distances of each side's boundary points (the middle 70 % of the side, within
// 4 px of the chord) from their own best line, and their count; points mapped by `straight`.
template <class Map>
std::pair<double, int> straightness(const Outline& o, Map straight) {
  std::vector<cv::Point2d> outline;
  outline.reserve(o.dense.size());
  for (const auto& p : o.dense) outline.push_back(straight(cv::Point2d(p)));
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    const cv::Point2d a = straight(cv::Point2d(o.quad[k])),
                      b = straight(cv::Point2d(o.quad[(k + 1) % 4]));
    const cv::Point2d ab = b - a;
    const double len2 = ab.dot(ab);
    double mx = 0, my = 0, sxx = 0, syy = 0, sxy = 0;
    int m = 0;
    for (const auto& p : outline) {
      const cv::Point2d ap = p - a;
      const double along = ap.dot(ab) / len2;
      if (along < 0.15 || along > 0.85 || std::abs(ap.cross(ab)) / std::sqrt(len2) > 4.0) continue;
      ++m, mx += p.x, my += p.y, sxx += p.x * p.x, syy += p.y * p.y, sxy += p.x * p.y;
    }
    if (m < 5) continue;
    mx /= m, my /= m;
    const double cxx = sxx / m - mx * mx, cyy = syy / m - my * my, cxy = sxy / m - mx * my;
    const double smallest =
        0.5 * (cxx + cyy - std::sqrt((cxx - cyy) * (cxx - cyy) + 4 * cxy * cxy));
    sum += std::max(0.0, smallest) * m;
    n += m;
  }
  return {sum, n};
}

}  // namespace

std::optional<PlumbLine> estimate_radial_distortion(const cv::Mat& bright,
                                                    const camera::CameraModel& base) {
  const auto o = screen_outline(bright);
  if (!o) return std::nullopt;
  const auto cost = [&](double k1) {
    const camera::CameraModel lens(base.intrinsics(), base.image_size(), {k1, 0.0, 0.0, 0.0});
    const auto [sum, n] =
        straightness(*o, [&](const cv::Point2d& p) { return undistort_pixel(lens, p); });
    return n > 0 ? std::sqrt(sum / n) : 1e9;
  };
  // Golden-section search over the k1 of real lenses.
  double lo = -0.5, hi = 0.5;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = cost(x1), f2 = cost(x2);
  for (int i = 0; i < 40; ++i) {
    if (f1 < f2)
      hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = cost(x1);
    else
      lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = cost(x2);
  }
  PlumbLine r;
  r.k1 = 0.5 * (lo + hi);
  r.rms_straight_px = cost(0.0);
  r.rms_px = cost(r.k1);
  return r;
}

std::optional<std::array<cv::Point2d, 4>> find_screen_corners(const cv::Mat& bright,
                                                              const camera::CameraModel* lens) {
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
  // Sub-pixel corners: fit a line to each side's contour points and intersect neighbours
  // (in undistorted pixels with a lens: there the sides are straight).
  std::vector<cv::Point> dense;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  dense = *std::max_element(contours.begin(), contours.end(), [](auto& a, auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
  const auto straight = [lens](const cv::Point2d& p) {
    return lens ? undistort_pixel(*lens, p) : p;
  };
  std::vector<cv::Point2d> outline;
  outline.reserve(dense.size());
  for (const auto& p : dense) outline.push_back(straight(cv::Point2d(p)));
  std::array<cv::Vec4f, 4> lines;
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d a = straight(cv::Point2d(quad[static_cast<std::size_t>(k)])),
                      b = straight(cv::Point2d(quad[static_cast<std::size_t>((k + 1) % 4)]));
    const cv::Point2d ab = b - a;
    const double len = std::hypot(ab.x, ab.y);
    std::vector<cv::Point2f> side;
    for (const auto& p : outline) {
      const cv::Point2d ap = p - a;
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
