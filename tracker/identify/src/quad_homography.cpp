#include "vg/identify/quad_homography.hpp"

#include <cmath>

namespace vg::identify {

std::optional<cv::Matx33d> square_to_quad(const Quad& q) {
  const double sx = q[0].x - q[1].x + q[2].x - q[3].x;
  const double sy = q[0].y - q[1].y + q[2].y - q[3].y;
  const double dx1 = q[1].x - q[2].x, dx2 = q[3].x - q[2].x;
  const double dy1 = q[1].y - q[2].y, dy2 = q[3].y - q[2].y;
  const double den = dx1 * dy2 - dx2 * dy1;
  if (!(std::abs(den) > 1e-300)) return std::nullopt;
  const double g = (sx * dy2 - dx2 * sy) / den;
  const double h = (dx1 * sy - sx * dy1) / den;
  const cv::Matx33d m(q[1].x - q[0].x + g * q[1].x, q[3].x - q[0].x + h * q[3].x, q[0].x,
                      q[1].y - q[0].y + g * q[1].y, q[3].y - q[0].y + h * q[3].y, q[0].y,  //
                      g, h, 1.0);
  if (!(std::abs(cv::determinant(m)) > 1e-300)) return std::nullopt;
  return m;
}

cv::Matx33d adjugate(const cv::Matx33d& m) {
  return cv::Matx33d(m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1), m(0, 2) * m(2, 1) - m(0, 1) * m(2, 2),
                     m(0, 1) * m(1, 2) - m(0, 2) * m(1, 1),  //
                     m(1, 2) * m(2, 0) - m(1, 0) * m(2, 2), m(0, 0) * m(2, 2) - m(0, 2) * m(2, 0),
                     m(0, 2) * m(1, 0) - m(0, 0) * m(1, 2),  //
                     m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0), m(0, 1) * m(2, 0) - m(0, 0) * m(2, 1),
                     m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0));
}

std::optional<cv::Matx33d> homography_4pt(const Quad& src, const Quad& dst) {
  const auto s = square_to_quad(src);
  const auto d = square_to_quad(dst);
  if (!s || !d) return std::nullopt;
  cv::Matx33d h = *d * adjugate(*s);
  if (!(std::abs(h(2, 2)) > 1e-300)) return h;
  return h * (1.0 / h(2, 2));
}

std::optional<cv::Point2d> apply(const cv::Matx33d& h, cv::Point2d p) {
  const double w = h(2, 0) * p.x + h(2, 1) * p.y + h(2, 2);
  if (!(std::abs(w) > 1e-300)) return std::nullopt;
  return cv::Point2d((h(0, 0) * p.x + h(0, 1) * p.y + h(0, 2)) / w,
                     (h(1, 0) * p.x + h(1, 1) * p.y + h(1, 2)) / w);
}

}  // namespace vg::identify
