#include "vg/pose6/point_set_checks.hpp"

#include <cmath>
#include <cstddef>

namespace vg::pose6 {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

std::optional<std::string> find_point_set_problem(std::span<const Eigen::Vector2d> points,
                                                  const std::string& what) {
  const std::size_t n = points.size();
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& p : points) {
    if (!p.allFinite()) return what + " point is not finite";
    centroid += p;
  }
  if (n == 0) return what + " point set is empty";
  centroid /= static_cast<double>(n);
  double spread2 = 0.0;
  for (const auto& p : points) spread2 += (p - centroid).squaredNorm();
  spread2 /= static_cast<double>(n);
  if (!(spread2 > 0.0) || !std::isfinite(spread2)) return what + " points all coincide";
  const double spread = std::sqrt(spread2);

  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if ((points[i] - points[j]).norm() < kCoincidentTolerance * spread) {
        return what + " points " + std::to_string(i) + " and " + std::to_string(j) + " coincide";
      }
    }
  }

  // Largest triangle with the point farthest from the centroid: all points are collinear
  // when no third point leaves the line through the two farthest-apart candidates.
  double best_area = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      for (std::size_t k = j + 1; k < n; ++k) {
        const double area = std::abs(cross(points[j] - points[i], points[k] - points[i]));
        if (n == 4 && area < kCollinearTolerance * spread2) {
          return what + " points " + std::to_string(i) + ", " + std::to_string(j) + ", " +
                 std::to_string(k) + " are collinear";
        }
        best_area = std::max(best_area, area);
        if (n > 4 && best_area >= kCollinearTolerance * spread2) return std::nullopt;
      }
    }
  }
  if (best_area < kCollinearTolerance * spread2) return what + " points are all collinear";
  return std::nullopt;
}

}  // namespace vg::pose6
