#include "vg/identify/identifier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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
bool convex_order(std::array<int, 4>& idx, std::span<const detect::Target> blobs, double min_area) {
  cv::Point2d c(0, 0);
  for (int i : idx) c += blobs[i].centre * 0.25;
  std::array<double, 4> ang{};
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d d = blobs[idx[k]].centre - c;
    ang[k] = std::atan2(d.y, d.x);
  }
  std::array<int, 4> order{0, 1, 2, 3};
  std::sort(order.begin(), order.end(), [&](int a, int b) { return ang[a] < ang[b]; });
  std::array<int, 4> sorted{};
  for (int k = 0; k < 4; ++k) sorted[k] = idx[order[k]];
  double area2 = 0;
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d p0 = blobs[sorted[k]].centre;
    const cv::Point2d p1 = blobs[sorted[(k + 1) % 4]].centre;
    const cv::Point2d p2 = blobs[sorted[(k + 2) % 4]].centre;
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

// The blobs to search: finite ones within the area bounds, at most max_blobs. Beyond that the
// expected ones (the tracked labelling's) are kept first, then the largest: what a frame adds
// beside the LEDs is mostly smaller than them (halo fragments, hot pixels, noise).
std::vector<int> working_set(std::span<const detect::Target> blobs, const IdentifyRules& rules,
                             std::span<const int> expected) {
  const int max_blobs = rules.max_blobs;
  std::vector<int> idx;
  for (int i = 0; i < static_cast<int>(blobs.size()); ++i)
    if (std::isfinite(blobs[i].centre.x) && std::isfinite(blobs[i].centre.y) &&
        blobs[i].area >= rules.min_area_px && blobs[i].area <= rules.max_area_px)
      idx.push_back(i);
  if (static_cast<int>(idx.size()) <= max_blobs) return idx;
  auto is_expected = [&](int i) {
    return std::find(expected.begin(), expected.end(), i) != expected.end();
  };
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) {
    const bool ea = is_expected(a), eb = is_expected(b);
    if (ea != eb) return ea;
    if (blobs[a].area != blobs[b].area) return blobs[a].area > blobs[b].area;
    return blobs[a].peak > blobs[b].peak;
  });
  idx.resize(static_cast<std::size_t>(max_blobs));
  std::sort(idx.begin(), idx.end());
  return idx;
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
  if (!(rules_.size_floor_px >= 0 && std::isfinite(rules_.size_floor_px)))
    throw std::invalid_argument("Identifier: size_floor_px must be finite and >= 0");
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
    std::span<const detect::Target> blobs, const std::vector<int>& work,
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

// The best labelling a search has found so far, and the runner-up's score.
struct Identifier::Best {
  double score{kInf};
  double runner_up{kInf};
  double rigidity{0};
  int h{-1};                  // corner assignment (index into assignment_), -1: none
  std::array<int, 4> quad{};  // the blob at each image corner
  std::vector<int> match;     // per interior LED: its blob, -1 if not matched
  std::vector<double> dist;   // per interior LED: its match distance (pattern metres)
};

// Scores corner hypotheses on one frame's blobs (the `work` set among them), keeping the best
// labelling and the runner-up's score.
class Identifier::Search {
 public:
  Search(const Identifier& id, std::span<const detect::Target> blobs, const std::vector<int>& work)
      : id_(id), blobs_(blobs), work_(work) {
    const std::size_t interior = id.pattern_.interior().size();
    match_.resize(interior);
    dist_.resize(interior);
    best_.match.assign(interior, -1);
    best_.dist.assign(interior, 0);
  }

  // The tracked labelling alone: kept (true) when it scores at most max_score, else forgotten.
  bool keep_tracked(const std::array<int, 4>& quad, int h, double max_score) {
    consider(quad, h);
    if (best_.h >= 0 && best_.score <= max_score) {
      best_.runner_up = kInf;
      return true;
    }
    best_.h = -1, best_.score = kInf, best_.runner_up = kInf, best_.rigidity = 0;
    return false;
  }

  void all_quadrilaterals() {
    const int n = static_cast<int>(work_.size());
    for (int i0 = 0; i0 < n; ++i0)
      for (int i1 = i0 + 1; i1 < n; ++i1)
        for (int i2 = i1 + 1; i2 < n; ++i2)
          for (int i3 = i2 + 1; i3 < n; ++i3)
            consider({work_[i0], work_[i1], work_[i2], work_[i3]}, -1);
  }

  const Best& best() const { return best_; }
  int hypotheses() const { return hypotheses_; }

 private:
  // The four cyclic corner assignments of one quadrilateral of blobs (only `only_h` when >= 0).
  void consider(std::array<int, 4> quad, int only_h) {
    if (!convex_order(quad, blobs_, id_.rules_.min_quad_area_px)) return;
    if (!size_band(quad)) return;
    const Quad img{blobs_[quad[0]].centre, blobs_[quad[1]].centre, blobs_[quad[2]].centre,
                   blobs_[quad[3]].centre};
    const auto q = square_to_quad(img);
    if (!q) return;
    const double noise_scale =
        rigidity_noise_scale(std::sqrt(std::abs(cross(img[0], img[1], img[2])) / 2 +
                                       std::abs(cross(img[0], img[2], img[3])) / 2),
                             id_.rules_.rigidity_reference_px);
    const int inside = map_others(quad, adjugate(*q));
    for (std::size_t h = 0; h < id_.square_to_pattern_.size(); ++h) {
      if (only_h >= 0 && h != static_cast<std::size_t>(only_h)) continue;
      ++hypotheses_;
      double rigidity = 0;
      if (const auto score = score_of(h, *q, noise_scale, inside, rigidity))
        keep(*score, rigidity, h, quad);
    }
  }

  // A blob's area as the size rule reads it (IdentifyRules::size_floor_px).
  double size_of(int area) const {
    return std::max(static_cast<double>(area), id_.rules_.size_floor_px);
  }

  // The LEDs of one pattern are of one size (IdentifyRules::max_size_ratio): false when the
  // corners are not; else the area band [band_lo_, band_hi_] the other LEDs must lie in.
  bool size_band(const std::array<int, 4>& quad) {
    band_lo_ = 0, band_hi_ = kInf;
    const double ratio = id_.rules_.max_size_ratio;
    if (!(ratio > 0)) return true;
    double lo = kInf, hi = 0;
    for (int b : quad) {
      if (blobs_[b].area <= 0) return true;  // sizes unknown
      lo = std::min(lo, size_of(blobs_[b].area));
      hi = std::max(hi, size_of(blobs_[b].area));
    }
    if (hi > ratio * lo) return false;
    band_lo_ = hi / ratio, band_hi_ = lo * ratio;
    return true;
  }

  // The other blobs of the work set in the quadrilateral's unit-square coordinates (into
  // other_ and square_pt_); returns how many lie inside the square.
  int map_others(const std::array<int, 4>& quad, const cv::Matx33d& to_square) {
    other_.clear();
    square_pt_.clear();
    int inside = 0;
    for (int w : work_) {
      if (w == quad[0] || w == quad[1] || w == quad[2] || w == quad[3]) continue;
      const int area = blobs_[w].area;
      if (area > 0 && (size_of(area) < band_lo_ || size_of(area) > band_hi_))
        continue;  // not this pattern's size
      const auto s = apply(to_square, blobs_[w].centre);
      if (!s) continue;
      other_.push_back(w);
      square_pt_.push_back(*s);
      if (s->x > 0 && s->x < 1 && s->y > 0 && s->y < 1) ++inside;
    }
    return inside;
  }

  // The score of corner assignment h (lower is better; rigidity set when there is a camera),
  // nullopt when it is rejected: too far from rigid, or no interior LED matched.
  std::optional<double> score_of(std::size_t h, const cv::Matx33d& image_from_square,
                                 double noise_scale, int inside, double& rigidity) {
    const IdentifyRules& rules = id_.rules_;
    double score = 0;
    if (id_.camera_) {
      rigidity = rigidity_violation(image_from_square * id_.pattern_to_square_[h], *id_.camera_) /
                 noise_scale;
      if (!(rigidity <= rules.max_rigidity)) return std::nullopt;
      const double e = rigidity / rules.rigidity_tolerance;
      score += e * e;
    }
    const std::optional<int> inside_matched = match_interior(h, score);
    if (!inside_matched) return std::nullopt;  // nothing tells this labelling from its rotations
    // Blobs inside the corner quadrilateral that no LED explains count against it.
    score += rules.unexplained_inside * (inside - *inside_matched);
    return score;
  }

  // Matches each interior LED to the nearest unused other blob in pattern space (into match_
  // and dist_), adding each match's (or miss's) term to `score`. Returns how many matched
  // blobs lie inside the corner quadrilateral, nullopt when none matched.
  std::optional<int> match_interior(std::size_t h, double& score) {
    const auto& leds = id_.pattern_.leds();
    const auto& interior = id_.pattern_.interior();
    int matched = 0, inside_matched = 0;
    std::uint32_t used = 0;
    for (std::size_t j = 0; j < interior.size(); ++j) {
      const cv::Point2d target = leds[interior[j]].position_m;
      double dmin = id_.tolerance_m_;
      int arg = -1;
      for (std::size_t k = 0; k < other_.size(); ++k) {
        if (used & (1u << k)) continue;
        const auto p = apply(id_.square_to_pattern_[h], square_pt_[k]);
        if (!p) continue;
        const double d = cv::norm(*p - target);
        if (d < dmin) dmin = d, arg = static_cast<int>(k);
      }
      match_[j] = arg;
      dist_[j] = arg >= 0 ? dmin : 0;
      if (arg >= 0) {
        used |= 1u << arg;
        ++matched;
        const cv::Point2d s = square_pt_[arg];
        inside_matched += s.x > 0 && s.x < 1 && s.y > 0 && s.y < 1;
        const double e = dmin / id_.tolerance_m_;
        score += e * e;
      } else {
        score += leds[interior[j]].role == LedRole::Trigger ? id_.rules_.miss_trigger
                                                            : id_.rules_.miss_identification;
      }
    }
    if (matched == 0) return std::nullopt;
    return inside_matched;
  }

  void keep(double score, double rigidity, std::size_t h, const std::array<int, 4>& quad) {
    if (score < best_.score) {
      best_.runner_up = best_.score;
      best_.score = score;
      best_.h = static_cast<int>(h);
      best_.rigidity = rigidity;
      best_.quad = quad;
      for (std::size_t j = 0; j < match_.size(); ++j)
        best_.match[j] = match_[j] >= 0 ? other_[match_[j]] : -1, best_.dist[j] = dist_[j];
    } else if (score < best_.runner_up) {
      best_.runner_up = score;
    }
  }

  const Identifier& id_;
  std::span<const detect::Target> blobs_;
  const std::vector<int>& work_;
  std::vector<cv::Point2d> square_pt_;  // other_ in the quad's unit-square coordinates
  std::vector<int> other_;              // the work set's blobs that are not corners
  std::vector<int> match_;              // per interior LED: index into other_, -1 if none
  std::vector<double> dist_;            // per interior LED: match distance (pattern metres)
  Best best_;
  int hypotheses_{0};
  double band_lo_{0}, band_hi_{kInf};  // the current quadrilateral's size band (blob area)
};

Identification Identifier::identify(std::span<const detect::Target> blobs,
                                    std::span<const int> expected_blob_of_led) const {
  Identification out;
  out.blob_of_led.assign(pattern_.leds().size(), -1);
  out.score = kInf;
  out.runner_up_score = kInf;
  const std::vector<int> work = working_set(blobs, rules_, expected_blob_of_led);
  if (work.size() < 4) {
    out.status = IdentifyStatus::TooFewBlobs;
    return out;
  }
  Search search(*this, blobs, work);
  // A tracked labelling (the LEDs where they were last frame) is scored first, alone: kept
  // when it explains the blobs well, which spares the search over every quadrilateral.
  if (const auto tracked = tracked_hypothesis(blobs, work, expected_blob_of_led))
    out.tracked = search.keep_tracked(tracked->first, tracked->second, rules_.tracked_max_score);
  if (!out.tracked) search.all_quadrilaterals();
  out.hypotheses = search.hypotheses();
  return labelling(search.best(), blobs, std::move(out));
}

Identification Identifier::labelling(const Best& best, std::span<const detect::Target> blobs,
                                     Identification out) const {
  out.runner_up_score = best.runner_up;
  out.rigidity = best.rigidity;
  out.score = best.score;
  if (best.h < 0) {
    out.status = IdentifyStatus::NoPattern;
    out.score = 0;
    return out;
  }
  if (!out.tracked && best.runner_up - best.score < rules_.ambiguity_margin) {
    out.status = IdentifyStatus::Ambiguous;
    return out;
  }
  const auto& leds = pattern_.leds();
  const auto& interior = pattern_.interior();
  const auto& a = assignment_[best.h];
  Quad pat, img;
  for (int k = 0; k < 4; ++k) {
    out.blob_of_led[a[k]] = best.quad[k];
    pat[k] = leds[a[k]].position_m;
    img[k] = blobs[best.quad[k]].centre;
  }
  for (std::size_t j = 0; j < interior.size(); ++j) {
    out.blob_of_led[interior[j]] = best.match[j];
    if (best.match[j] >= 0) out.worst_residual_m = std::max(out.worst_residual_m, best.dist[j]);
  }
  const auto hpi = homography_4pt(pat, img);
  if (!hpi) {
    out.status = IdentifyStatus::NoPattern;
    return out;
  }
  out.image_from_pattern = *hpi;
  out.leds_seen = static_cast<int>(
      std::count_if(out.blob_of_led.begin(), out.blob_of_led.end(), [](int b) { return b >= 0; }));
  if (const auto t = pattern_.trigger()) out.trigger_lit = out.blob_of_led[*t] >= 0;
  out.status = IdentifyStatus::Identified;
  return out;
}

std::vector<LabelledPoint> labelled_points(const Pattern& pattern, const Identification& id,
                                           std::span<const detect::Target> blobs) {
  std::vector<LabelledPoint> out;
  if (!id.identified()) return out;
  for (int i = 0; i < static_cast<int>(pattern.leds().size()); ++i) {
    const int b = id.blob_of_led[i];
    if (b < 0 || b >= static_cast<int>(blobs.size())) continue;
    const PatternLed& l = pattern.leds()[i];
    out.push_back({i, l.name, l.role, l.position_m, blobs[b].centre});
  }
  return out;
}

}  // namespace vg::identify
