#pragma once
// Focal lengths from a plane's homography (thesis eq. 5.1.1, 5.1.2 with the docs/design.md 9
// correction). With the principal point moved to the origin, H ~ K [r1 r2 t], K = diag(f_u,
// f_v, 1). The two constraints r1.r2 = 0 and |r1| = |r2| are linear in x = s^2/f_u^2 and
// y = s^2/f_v^2 (s: a fixed normalising length in pixels):
//   2 h11 h12 x + 2 h21 h22 y = -2 h31 h32
//   (h11^2 - h12^2) x + (h21^2 - h22^2) y = -(h31^2 - h32^2)
// on H' = diag(1/s, 1/s, 1) T(-pp) H scaled so that its upper-left 2x2 block has Frobenius
// norm sqrt(2). Cramer's rule on this system gives eq. 5.1.1 for f_u; eq. 5.1.2 as printed has
// its denominator's sign flipped. The first row is doubled so that, with f_u = f_v, the
// coefficient vector c = A (1, 1) has norm 2 sin^2(tilt) / (2 - sin^2(tilt)) whatever f: the
// tilt of the device plane against the image plane is measured without knowing f, and it is
// the conditioning of the frame (fronto-parallel: c = 0, f undefined).
#include <optional>
#include <span>

#include <Eigen/Core>

#include "vg/pose6/expected.hpp"

namespace vg::pose6 {

enum class FocalModel { Single, Separate };  // f_u = f_v, or f_u and f_v apart

struct FocalLengths {
  double fu{0.0};
  double fv{0.0};
};

struct FocalConstraints {
  Eigen::Matrix2d a{Eigen::Matrix2d::Zero()};  // rows: orthogonality (x2), equal norms
  Eigen::Vector2d b{Eigen::Vector2d::Zero()};
  double scale_px{1.0};  // s
  double tilt_rad{0.0};  // device plane vs image plane, from H alone
};

Expected<FocalConstraints> focal_constraints(const Eigen::Matrix3d& h_px,
                                             const Eigen::Vector2d& principal_point_px,
                                             double scale_px);

// Least-squares accumulation of the constraints of one or many views (optionally weighted and
// exponentially forgotten), solved for the chosen model.
class FocalNormalEquations {
 public:
  void add(const FocalConstraints& c, double weight = 1.0);
  void decay(double factor);  // multiplies everything accumulated so far by factor
  [[nodiscard]] Expected<FocalLengths> solve(FocalModel model) const;
  // Relative standard error of the focal length(s) from the least-squares residuals (the
  // larger of f_u, f_v for the separate model); nullopt without redundancy.
  [[nodiscard]] std::optional<double> relative_std_error(FocalModel model) const;
  [[nodiscard]] double equations() const { return rows_; }
  [[nodiscard]] double scale_px() const { return scale_px_; }

  // Raw access for persistence: [single: c.c, c.b] [separate: A'A (3 unique), A'b (2)], b'b.
  struct State {
    double cc{0}, cb{0};
    Eigen::Matrix2d ata{Eigen::Matrix2d::Zero()};
    Eigen::Vector2d atb{Eigen::Vector2d::Zero()};
    double btb{0}, rows{0}, scale_px{0};
  };
  [[nodiscard]] State state() const;
  static FocalNormalEquations from_state(const State& s);

 private:
  double cc_{0}, cb_{0};
  Eigen::Matrix2d ata_{Eigen::Matrix2d::Zero()};
  Eigen::Vector2d atb_{Eigen::Vector2d::Zero()};
  double btb_{0};
  double rows_{0};
  double scale_px_{0};
};

// One view: shorthand for a FocalNormalEquations with only c.
Expected<FocalLengths> solve_focal(const FocalConstraints& c, FocalModel model);

}  // namespace vg::pose6
