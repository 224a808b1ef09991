#include "vg/identify/identifier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "vg/identify/quad_homography.hpp"

namespace vg::identify {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double cross(cv::Point2d o, cv::Point2d a, cv::Point2d b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Orders four points by angle about their centroid (the pattern's turning sense) and checks
// that they form a strictly convex quadrilateral of at least min_area.
bool convex_order(std::array<int, 4>& idx, std::span<const Blob> blobs, double min_area) {
  cv::Point2d c(0, 0);
  for (int i : idx) c += blobs[i].centroid * 0.25;
  std::array<double, 4> ang{};
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d d = blobs[idx[k]].centroid - c;
    ang[k] = std::atan2(d.y, d.x);
  }
  std::array<int, 4> order{0, 1, 2, 3};
  std::sort(order.begin(), order.end(), [&](int a, int b) { return ang[a] < ang[b]; });
  std::array<int, 4> sorted{};
  for (int k = 0; k < 4; ++k) sorted[k] = idx[order[k]];
  double area2 = 0;
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d p0 = blobs[sorted[k]].centroid;
    const cv::Point2d p1 = blobs[sorted[(k + 1) % 4]].centroid;
    const cv::Point2d p2 = blobs[sorted[(k + 2) % 4]].centroid;
    if (!(cross(p0, p1, p2) > 0)) return false;
    area2 += p0.x * p1.y - p1.x * p0.y;
  }
  if (area2 / 2 < min_area) return false;
  idx = sorted;
  return true;
}

// How much centroid noise inflates the rigidity violation of a pattern `size_px` across
// (see IdentifyRules::rigidity_reference_px).
double rigidity_noise_scale(double size_px, double reference_px) {
  if (!(size_px > 0) || size_px >= reference_px) return 1.0;
  const double r = reference_px / size_px;
  return (r * r) * (r * r);
}

// The blobs to search: finite ones, at most max_blobs, preferring the most typical size.
std::vector<int> working_set(std::span<const Blob> blobs, const IdentifyRules& rules) {
  const int max_blobs = rules.max_blobs;
  std::vector<int> idx;
  for (int i = 0; i < static_cast<int>(blobs.size()); ++i)
    if (std::isfinite(blobs[i].centroid.x) && std::isfinite(blobs[i].centroid.y) &&
        blobs[i].area >= rules.min_area_px && blobs[i].area <= rules.max_area_px)
      idx.push_back(i);
  if (static_cast<int>(idx.size()) <= max_blobs) return idx;
  std::vector<double> logs;
  for (int i : idx) logs.push_back(std::log(std::max(blobs[i].area, 1e-3)));
  std::vector<double> sorted = logs;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  std::vector<int> order(idx.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return std::abs(logs[a] - median) < std::abs(logs[b] - median);
  });
  std::vector<int> kept;
  for (int k = 0; k < max_blobs; ++k) kept.push_back(idx[order[k]]);
  std::sort(kept.begin(), kept.end());
  return kept;
}

// Relative violation of r1 . r2 = 0 and |r1| = |r2| for the best f in range (see CameraHint).
double rigidity_violation(const cv::Matx33d& image_from_pattern, const CameraHint& cam) {
  const cv::Matx33d shift(1, 0, -cam.principal_point.x, 0, 1, -cam.principal_point.y, 0, 0, 1);
  const cv::Matx33d h = shift * image_from_pattern;
  // With w = 1/f^2: a1 w + b1 = 0 (orthogonal columns), a2 w + b2 = 0 (equal norms).
  const double a1 = h(0, 0) * h(0, 1) + h(1, 0) * h(1, 1), b1 = h(2, 0) * h(2, 1);
  const double a2 = h(0, 0) * h(0, 0) + h(1, 0) * h(1, 0) - h(0, 1) * h(0, 1) - h(1, 1) * h(1, 1);
  const double b2 = h(2, 0) * h(2, 0) - h(2, 1) * h(2, 1);
  const double w_lo = 1 / (cam.max_focal_px * cam.max_focal_px);
  const double w_hi = 1 / (cam.min_focal_px * cam.min_focal_px);
  const double den = a1 * a1 + a2 * a2;
  double w = den > 0 ? -(a1 * b1 + a2 * b2) / den : w_lo;
  w = std::clamp(w, w_lo, w_hi);
  const double e1 = a1 * w + b1, e2 = a2 * w + b2;
  const double norm =
      w * (h(0, 0) * h(0, 0) + h(1, 0) * h(1, 0) + h(0, 1) * h(0, 1) + h(1, 1) * h(1, 1)) / 2 +
      (h(2, 0) * h(2, 0) + h(2, 1) * h(2, 1)) / 2;
  if (!(norm > 0)) return kInf;
  return std::sqrt(e1 * e1 + e2 * e2) / norm;
}

}  // namespace

std::string_view to_string(IdentifyStatus status) {
  switch (status) {
    case IdentifyStatus::Identified:
      return "identified";
    case IdentifyStatus::TooFewBlobs:
      return "fewer than four blobs";
    case IdentifyStatus::NoPattern:
      return "no labelling explains the blobs";
    case IdentifyStatus::Ambiguous:
      return "ambiguous labelling";
  }
  return "unknown";
}

Identifier::Identifier(Pattern pattern, IdentifyRules rules, std::optional<CameraHint> camera)
    : pattern_(std::move(pattern)), rules_(rules), camera_(camera), tolerance_m_(0) {
  if (camera_ && !(camera_->min_focal_px > 0 && camera_->max_focal_px >= camera_->min_focal_px))
    throw std::invalid_argument("Identifier: focal range must satisfy 0 < min <= max");
  if (pattern_.interior().empty())
    throw std::invalid_argument("Identifier: pattern '" + pattern_.name() +
                                "' has no identification or trigger LED to tell corners apart");
  if (rules_.max_blobs < 4 || rules_.max_blobs > 32)
    throw std::invalid_argument("Identifier: max_blobs must be in [4, 32]");
  if (!(rules_.match_tolerance > 0 && rules_.match_tolerance < 1))
    throw std::invalid_argument("Identifier: match_tolerance must be in (0, 1)");
  if (!(rules_.rigidity_reference_px >= 0))
    throw std::invalid_argument("Identifier: rigidity_reference_px must be >= 0 (0: off)");
  tolerance_m_ = rules_.match_tolerance * pattern_.size_m();
  const auto& c = pattern_.corners();
  for (int mirror = 0; mirror < (rules_.allow_mirrored ? 2 : 1); ++mirror)
    for (int r = 0; r < 4; ++r) {
      std::array<int, 4> a{};
      Quad q;
      for (int k = 0; k < 4; ++k) {
        a[k] = mirror ? c[(r + 4 - k) % 4] : c[(r + k) % 4];
        q[k] = pattern_.leds()[a[k]].position_m;
      }
      const auto m = square_to_quad(q);
      if (!m) throw std::invalid_argument("Identifier: degenerate corner quadrilateral");
      square_to_pattern_.push_back(*m);
      pattern_to_square_.push_back(adjugate(*m));
      assignment_.push_back(a);
    }
}

std::optional<std::pair<std::array<int, 4>, int>> Identifier::tracked_hypothesis(
    std::span<const Blob> blobs, const std::vector<int>& work,
    std::span<const int> expected_blob_of_led) const {
  if (expected_blob_of_led.size() != pattern_.leds().size()) return std::nullopt;
  std::array<int, 4> quad{};
  const auto& corners = pattern_.corners();
  for (int k = 0; k < 4; ++k) {
    quad[k] = expected_blob_of_led[static_cast<std::size_t>(corners[k])];
    if (std::find(work.begin(), work.end(), quad[k]) == work.end()) return std::nullopt;
  }
  if (!convex_order(quad, blobs, rules_.min_quad_area_px)) return std::nullopt;
  for (std::size_t h = 0; h < assignment_.size(); ++h) {
    bool same = true;
    for (int k = 0; k < 4 && same; ++k)
      same = expected_blob_of_led[static_cast<std::size_t>(assignment_[h][k])] == quad[k];
    if (same) return std::make_pair(quad, static_cast<int>(h));
  }
  return std::nullopt;  // e.g. seen mirrored: let the full search decide
}

Identification Identifier::identify(std::span<const Blob> blobs,
                                    std::span<const int> expected_blob_of_led) const {
  Identification best;
  best.blob_of_led.assign(pattern_.leds().size(), -1);
  best.score = kInf;
  best.runner_up_score = kInf;
  const std::vector<int> work = working_set(blobs, rules_);
  const int n = static_cast<int>(work.size());
  if (n < 4) {
    best.status = IdentifyStatus::TooFewBlobs;
    return best;
  }
  const auto& leds = pattern_.leds();
  const auto& interior = pattern_.interior();
  int best_h = -1;
  std::array<int, 4> best_quad{};
  std::vector<int> best_match(interior.size(), -1);
  std::vector<double> best_dist(interior.size(), 0);
  double runner_up = kInf;
  int hypotheses = 0;

  std::vector<cv::Point2d> square_pt;  // other blobs in the quad's unit-square coordinates
  std::vector<int> other;
  std::vector<int> match(interior.size());
  std::vector<double> dist(interior.size());
  // Scores the four cyclic corner assignments of one quadrilateral of blobs (only `only_h`
  // when >= 0), keeping the best and the runner-up.
  auto consider = [&](std::array<int, 4> quad, int only_h) {
    if (!convex_order(quad, blobs, rules_.min_quad_area_px)) return;
    const Quad img{blobs[quad[0]].centroid, blobs[quad[1]].centroid, blobs[quad[2]].centroid,
                   blobs[quad[3]].centroid};
    const auto q = square_to_quad(img);
    if (!q) return;
    const cv::Matx33d to_square = adjugate(*q);
    const double noise_scale =
        rigidity_noise_scale(std::sqrt(std::abs(cross(img[0], img[1], img[2])) / 2 +
                                       std::abs(cross(img[0], img[2], img[3])) / 2),
                             rules_.rigidity_reference_px);
    other.clear();
    square_pt.clear();
    int inside = 0;
    for (int w : work) {
      if (w == quad[0] || w == quad[1] || w == quad[2] || w == quad[3]) continue;
      const auto s = apply(to_square, blobs[w].centroid);
      if (!s) continue;
      other.push_back(w);
      square_pt.push_back(*s);
      if (s->x > 0 && s->x < 1 && s->y > 0 && s->y < 1) ++inside;
    }
    for (std::size_t h = 0; h < square_to_pattern_.size(); ++h) {
      if (only_h >= 0 && h != static_cast<std::size_t>(only_h)) continue;
      ++hypotheses;
      double score = 0;
      double rigidity = 0;
      if (camera_) {
        rigidity = rigidity_violation(*q * pattern_to_square_[h], *camera_) / noise_scale;
        if (!(rigidity <= rules_.max_rigidity)) continue;
        const double e = rigidity / rules_.rigidity_tolerance;
        score += e * e;
      }
      int matched = 0, inside_matched = 0;
      std::uint32_t used = 0;
      for (std::size_t j = 0; j < interior.size(); ++j) {
        const cv::Point2d target = leds[interior[j]].position_m;
        double dmin = tolerance_m_;
        int arg = -1;
        for (std::size_t k = 0; k < other.size(); ++k) {
          if (used & (1u << k)) continue;
          const auto p = apply(square_to_pattern_[h], square_pt[k]);
          if (!p) continue;
          const double d = cv::norm(*p - target);
          if (d < dmin) dmin = d, arg = static_cast<int>(k);
        }
        match[j] = arg;
        dist[j] = arg >= 0 ? dmin : 0;
        if (arg >= 0) {
          used |= 1u << arg;
          ++matched;
          const cv::Point2d s = square_pt[arg];
          inside_matched += s.x > 0 && s.x < 1 && s.y > 0 && s.y < 1;
          const double e = dmin / tolerance_m_;
          score += e * e;
        } else {
          score += leds[interior[j]].role == LedRole::Trigger ? rules_.miss_trigger
                                                              : rules_.miss_identification;
        }
      }
      if (matched == 0) continue;  // nothing tells this labelling from its rotations
      // Blobs inside the corner quadrilateral that no LED explains count against it.
      score += rules_.unexplained_inside * (inside - inside_matched);
      if (score < best.score) {
        runner_up = best.score;
        best.score = score;
        best_h = static_cast<int>(h);
        best.rigidity = rigidity;
        best_quad = quad;
        for (std::size_t j = 0; j < interior.size(); ++j)
          best_match[j] = match[j] >= 0 ? other[match[j]] : -1, best_dist[j] = dist[j];
      } else if (score < runner_up) {
        runner_up = score;
      }
    }
  };

  // A tracked labelling (the LEDs where they were last frame) is scored first, alone: kept
  // when it explains the blobs well, which spares the search over every quadrilateral.
  if (const auto tracked = tracked_hypothesis(blobs, work, expected_blob_of_led)) {
    consider(tracked->first, tracked->second);
    if (best_h >= 0 && best.score <= rules_.tracked_max_score) {
      best.tracked = true;
      runner_up = kInf;
    } else {
      best_h = -1, best.score = kInf, runner_up = kInf, best.rigidity = 0;
    }
  }
  if (!best.tracked)
    for (int i0 = 0; i0 < n; ++i0)
      for (int i1 = i0 + 1; i1 < n; ++i1)
        for (int i2 = i1 + 1; i2 < n; ++i2)
          for (int i3 = i2 + 1; i3 < n; ++i3)
            consider({work[i0], work[i1], work[i2], work[i3]}, -1);
  best.hypotheses = hypotheses;
  best.runner_up_score = runner_up;
  if (best_h < 0) {
    best.status = IdentifyStatus::NoPattern;
    best.score = 0;
    return best;
  }
  if (!best.tracked && runner_up - best.score < rules_.ambiguity_margin) {
    best.status = IdentifyStatus::Ambiguous;
    return best;
  }
  const auto& a = assignment_[best_h];
  Quad pat, img;
  for (int k = 0; k < 4; ++k) {
    best.blob_of_led[a[k]] = best_quad[k];
    pat[k] = leds[a[k]].position_m;
    img[k] = blobs[best_quad[k]].centroid;
  }
  for (std::size_t j = 0; j < interior.size(); ++j) {
    best.blob_of_led[interior[j]] = best_match[j];
    if (best_match[j] >= 0) best.worst_residual_m = std::max(best.worst_residual_m, best_dist[j]);
  }
  const auto hpi = homography_4pt(pat, img);
  if (!hpi) {
    best.status = IdentifyStatus::NoPattern;
    return best;
  }
  best.image_from_pattern = *hpi;
  best.leds_seen = static_cast<int>(std::count_if(best.blob_of_led.begin(), best.blob_of_led.end(),
                                                  [](int b) { return b >= 0; }));
  if (const auto t = pattern_.trigger()) best.trigger_lit = best.blob_of_led[*t] >= 0;
  best.status = IdentifyStatus::Identified;
  return best;
}

std::vector<LabelledPoint> labelled_points(const Pattern& pattern, const Identification& id,
                                           std::span<const Blob> blobs) {
  std::vector<LabelledPoint> out;
  if (!id.identified()) return out;
  for (int i = 0; i < static_cast<int>(pattern.leds().size()); ++i) {
    const int b = id.blob_of_led[i];
    if (b < 0 || b >= static_cast<int>(blobs.size())) continue;
    const PatternLed& l = pattern.leds()[i];
    out.push_back({i, l.name, l.role, l.position_m, blobs[b].centroid});
  }
  return out;
}

}  // namespace vg::identify
