#include "vg/pose6/focal_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include <nlohmann/json.hpp>

namespace vg::pose6 {

namespace {

constexpr int kFileVersion = 1;
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// Frames far off-centre still count a little, so the estimate converges wherever the user is.
constexpr double kMinCentreWeight = 0.01;

}  // namespace

FocalEstimator::FocalEstimator(FocalEstimatorOptions options) : options_(std::move(options)) {}

FocalFrameVerdict FocalEstimator::add(const Eigen::Matrix3d& h_px) {
  FocalFrameVerdict verdict;
  auto refuse = [&](std::string reason) {
    ++frames_refused_;
    verdict.reason = std::move(reason);
    return verdict;
  };
  const auto constraints = focal_constraints(h_px, options_.principal_point_px, options_.scale_px);
  if (!constraints) return refuse(constraints.error());
  verdict.tilt_deg = constraints->tilt_rad * kDegPerRad;
  if (verdict.tilt_deg < options_.min_tilt_deg) {
    return refuse("too close to fronto-parallel for the focal length (tilt " +
                  std::to_string(verdict.tilt_deg) + " deg < " +
                  std::to_string(options_.min_tilt_deg) + ")");
  }
  {
    const Eigen::Vector2d c = constraints->a * Eigen::Vector2d::Ones();
    const Eigen::Vector2d& b = constraints->b;
    const double x = c.dot(b) / c.squaredNorm();
    const double inconsistency = (c * x - b).norm() / b.norm();
    if (!(inconsistency <= options_.max_inconsistency)) {
      return refuse("the frame's focal constraints disagree (inconsistency " +
                    std::to_string(inconsistency) + "): not a rigid view of the pattern");
    }
  }
  const auto own = solve_focal(*constraints, FocalModel::Single);
  if (own) verdict.frame_estimate = *own;
  if (options_.model == FocalModel::Separate) {
    if (const auto separate = solve_focal(*constraints, FocalModel::Separate)) {
      verdict.frame_estimate = *separate;
    }
  }
  if (!own) return refuse(own.error());
  if (estimate_ && frames_used_ >= options_.outlier_test_after_frames) {
    const double ref = 0.5 * (estimate_->fu + estimate_->fv);
    if (std::abs(own->fu - ref) > options_.outlier_fraction * ref) {
      return refuse("focal length of this frame is an outlier against the running estimate");
    }
  }

  FocalNormalEquations next = equations_;
  next.decay(options_.forgetting);
  double weight = 1.0;
  if (options_.centre_weight_radius_px > 0.0 && std::abs(h_px(2, 2)) > 0.0) {
    const Eigen::Vector2d centre(h_px(0, 2) / h_px(2, 2), h_px(1, 2) / h_px(2, 2));
    const double r =
        (centre - options_.principal_point_px).norm() / options_.centre_weight_radius_px;
    weight = std::max(std::exp(-r * r), kMinCentreWeight);
  }
  next.add(*constraints, weight);
  auto solved = next.solve(options_.model);
  if (!solved && options_.model == FocalModel::Separate && !estimate_) {
    // One view rarely separates f_u and f_v; keep its constraints and wait for more.
    equations_ = next;
    ++frames_used_;
    verdict.accepted = true;
    return verdict;
  }
  if (!solved) return refuse(solved.error());
  equations_ = next;
  if (estimate_) last_change_ = std::abs(solved->fu - estimate_->fu) / estimate_->fu;
  estimate_ = *solved;
  ++frames_used_;
  verdict.accepted = true;
  return verdict;
}

FocalConvergence FocalEstimator::convergence() const {
  FocalConvergence c;
  c.frames_used = frames_used_;
  c.frames_refused = frames_refused_;
  c.last_relative_change = last_change_;
  if (estimate_) c.relative_std_error = equations_.relative_std_error(options_.model);
  c.converged = c.relative_std_error && *c.relative_std_error <= options_.converged_relative_error;
  return c;
}

void FocalEstimator::reset() {
  equations_ = {};
  estimate_.reset();
  frames_used_ = 0;
  frames_refused_ = 0;
  last_change_ = 0.0;
}

std::optional<std::string> FocalEstimator::save(const std::string& path) const {
  const auto s = equations_.state();
  nlohmann::json j;
  j["version"] = kFileVersion;
  j["model"] = options_.model == FocalModel::Single ? "single" : "separate";
  j["principal_point_px"] = {options_.principal_point_px.x(), options_.principal_point_px.y()};
  j["scale_px"] = options_.scale_px;
  j["frames_used"] = frames_used_;
  if (estimate_) {
    j["fu_px"] = estimate_->fu;
    j["fv_px"] = estimate_->fv;
  }
  j["normal_equations"] = {{"cc", s.cc},
                           {"cb", s.cb},
                           {"ata", {s.ata(0, 0), s.ata(0, 1), s.ata(1, 1)}},
                           {"atb", {s.atb(0), s.atb(1)}},
                           {"btb", s.btb},
                           {"rows", s.rows}};
  std::ofstream out(path);
  if (!out) return "cannot write " + path;
  out << j.dump(2) << '\n';
  if (!out) return "write failed: " + path;
  return std::nullopt;
}

Expected<FocalEstimator> FocalEstimator::load(const std::string& path,
                                              FocalEstimatorOptions options) {
  std::ifstream in(path);
  if (!in) return Failure{"cannot read " + path};
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.at("version").get<int>() != kFileVersion) {
      return Failure{path + ": unsupported version"};
    }
    const auto model = j.at("model").get<std::string>();
    if (model != "single" && model != "separate") return Failure{path + ": bad model " + model};
    options.model = model == "single" ? FocalModel::Single : FocalModel::Separate;
    options.principal_point_px = {j.at("principal_point_px").at(0).get<double>(),
                                  j.at("principal_point_px").at(1).get<double>()};
    options.scale_px = j.at("scale_px").get<double>();
    const auto& n = j.at("normal_equations");
    FocalNormalEquations::State s;
    s.cc = n.at("cc").get<double>();
    s.cb = n.at("cb").get<double>();
    s.ata << n.at("ata").at(0).get<double>(), n.at("ata").at(1).get<double>(),
        n.at("ata").at(1).get<double>(), n.at("ata").at(2).get<double>();
    s.atb << n.at("atb").at(0).get<double>(), n.at("atb").at(1).get<double>();
    s.btb = n.at("btb").get<double>();
    s.rows = n.at("rows").get<double>();
    s.scale_px = options.scale_px;
    if (!(options.scale_px > 0.0) || !options.principal_point_px.allFinite() || s.rows < 0.0) {
      return Failure{path + ": invalid values"};
    }
    FocalEstimator e(options);
    e.equations_ = FocalNormalEquations::from_state(s);
    e.frames_used_ = j.at("frames_used").get<int>();
    if (s.rows > 0.0) {
      auto solved = e.equations_.solve(options.model);
      if (!solved) return Failure{path + ": stored constraints do not solve: " + solved.error()};
      e.estimate_ = *solved;
    }
    return e;
  } catch (const nlohmann::json::exception& ex) {
    return Failure{path + ": " + ex.what()};
  }
}

}  // namespace vg::pose6
