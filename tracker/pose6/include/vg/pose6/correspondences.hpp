#pragma once
// What the 6-DOF pose solvers take: model points on the device plane (z = 0, metres) and their
// image points (pixels), in the same order. Which blob is which LED of the pattern
// (vg::identify, whose Pattern is the pattern geometry) is decided before.
#include <vector>

#include <Eigen/Core>

namespace vg::pose6 {

struct Correspondences {
  std::vector<Eigen::Vector2d> model;
  std::vector<Eigen::Vector2d> image;
};

}  // namespace vg::pose6
