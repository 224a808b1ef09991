#pragma once
// The projective map of the unit square onto a quadrilateral, in closed form (Heckbert 1989),
// and the 4-point homography built from two of them: cheap enough to try every corner
// hypothesis. (The general DLT for more points lives in the 6-DOF pose module.)
#include <array>
#include <optional>

#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>

namespace vg::identify {

using Quad = std::array<cv::Point2d, 4>;

// H with H (0,0,1) ~ q0, (1,0,1) ~ q1, (1,1,1) ~ q2, (0,1,1) ~ q3; nullopt if degenerate.
std::optional<cv::Matx33d> square_to_quad(const Quad& q);

// H with H src_k ~ dst_k for k = 0..3; nullopt if either quadrilateral is degenerate.
std::optional<cv::Matx33d> homography_4pt(const Quad& src, const Quad& dst);

// The adjugate: the inverse up to scale (no division, defined for every matrix).
cv::Matx33d adjugate(const cv::Matx33d& m);

// H applied to p; nullopt when p maps to infinity.
std::optional<cv::Point2d> apply(const cv::Matx33d& h, cv::Point2d p);

}  // namespace vg::identify
