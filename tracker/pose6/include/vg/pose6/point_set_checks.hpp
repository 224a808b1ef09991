#pragma once
// Checks that a set of 2-D points can define a homography: finite, no two coincident, not all
// on one line (and, for exactly four, no three on one line). Tolerances are relative to the
// spread of the set, so they hold in pixels, metres or inches alike.
#include <optional>
#include <span>
#include <string>

#include <Eigen/Core>

namespace vg::pose6 {

// Relative tolerances (documented in docs/pose6.md).
inline constexpr double kCoincidentTolerance = 1e-6;  // distance / RMS spread
inline constexpr double kCollinearTolerance = 1e-4;   // (twice the triangle area) / spread^2

// The reason the set is unusable, or nullopt when it is fine. `what` names the set in the
// message ("model", "image").
std::optional<std::string> find_point_set_problem(std::span<const Eigen::Vector2d> points,
                                                  const std::string& what);

}  // namespace vg::pose6
