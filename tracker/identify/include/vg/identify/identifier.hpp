#pragma once
// Which detected blob is which LED of the pattern. Every convex quadrilateral of blobs, in
// each of its four cyclic corner assignments, is a hypothesis; its corner homography maps the
// other blobs into pattern space, where they are matched to the identification and trigger
// LEDs. The labelling that best explains the blobs wins, if it wins clearly.
#include <array>
#include <optional>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include <opencv2/core/matx.hpp>

#include "vg/detect/target.hpp"
#include "vg/identify/pattern.hpp"

namespace vg::identify {

struct IdentifyRules {
  int max_blobs{12};                // beyond this, keep the expected blobs, then the largest
  double match_tolerance{0.08};     // interior match radius, as a fraction of the pattern size
  double miss_identification{1.0};  // score penalty for an identification LED not found
  double miss_trigger{0.5};         // ... for the trigger LED (often legitimately off)
  double unexplained_inside{0.25};  // ... per unmatched blob inside the corner quadrilateral
  double ambiguity_margin{0.25};    // the runner-up must score at least this much worse
  double min_quad_area_px{16};
  double min_area_px{0};  // blobs outside [min, max] area are not LEDs
  // The LEDs of one pattern image at one size: corners whose areas differ by more than this
  // factor are no hypothesis, and only blobs within this factor of every corner can be an
  // interior LED or count as unexplained (a hot pixel or a halo fragment beside 100-pixel
  // LEDs is neither). 0: off. Blobs of area 0 (size unknown) are always in.
  double max_size_ratio{6.0};
  // Below this area a blob's thresholded area says little of its size: the same small LED
  // covers 1-2 px when its peak barely crosses the threshold, 10-15 px well lit (areas 2 to 14
  // on one frame of the pattern 0.7 m away, turned 49 degrees). The size rule reads smaller
  // areas as this; 0: areas as they are.
  double size_floor_px{4.0};
  double max_area_px{1e9};
  bool allow_mirrored{false};       // a front-facing pattern never appears mirrored
  double rigidity_tolerance{0.05};  // see CameraHint; scale of the rigidity score term
  double max_rigidity{0.3};         // hypotheses less rigid than this are rejected outright
  // A tracked labelling (see Identifier::identify) is kept without the full search when it
  // scores at most this: all interior LEDs matched closely, at most the trigger missing.
  double tracked_max_score{0.75};
  // The rigidity constraints read the pattern's perspective, which fades as its image shrinks
  // while the centroid noise does not: the right labelling's violation grows about as
  // size^-4 (measured, 3 mm LEDs, 0.6 px blur: 0.02 at 60 px, 0.2-0.5 at 31 px). Below this
  // image size (square root of the corner quadrilateral's area) the violation is divided by
  // (rigidity_reference_px / size)^4, so far away the interior LEDs decide.
  double rigidity_reference_px{60};
};

// What identification may assume of the camera, to test each corner hypothesis for rigidity:
// with the principal point p known and square pixels, a plane's homography is
// H ~ K [r1 r2 t] with K = [f 0 p; 0 f p; 0 0 1], so r1 . r2 = 0 and |r1| = |r2| must hold for
// one f in [min_focal_px, max_focal_px] (the constraints of thesis eq. 5.1.1-5.1.3). A wrong
// corner assignment (a rectangle turned by 90 degrees, a distractor as a corner) breaks them.
struct CameraHint {
  cv::Point2d principal_point;
  double min_focal_px{100};
  double max_focal_px{20000};
};

enum class IdentifyStatus {
  Identified,
  TooFewBlobs,  // fewer than four blobs
  NoPattern,    // no corner hypothesis explains any interior LED
  Ambiguous,    // two labellings explain the blobs about equally well: refuse to guess
};

std::string_view to_string(IdentifyStatus status);

struct Identification {
  IdentifyStatus status{IdentifyStatus::TooFewBlobs};
  std::vector<int> blob_of_led;    // per pattern LED: index into the blobs, -1 if not seen
  cv::Matx33d image_from_pattern;  // corner homography, pattern metres -> image pixels
  double score{0};                 // lower is better
  double runner_up_score{0};       // best score of any other labelling (inf if none)
  double worst_residual_m{0};      // largest interior match distance, pattern space
  double rigidity{0};              // relative violation of the rigidity constraints
  int hypotheses{0};               // labellings scored
  int leds_seen{0};
  bool trigger_lit{false};  // the trigger LED was found
  bool tracked{false};      // the expected (tracked) labelling was kept, no full search

  bool identified() const { return status == IdentifyStatus::Identified; }
};

class Identifier {
 public:
  // Throws std::invalid_argument when the pattern has no interior LED (the corners alone
  // cannot tell which is which: four points always fit a homography exactly) or bad rules.
  explicit Identifier(Pattern pattern, IdentifyRules rules = {},
                      std::optional<CameraHint> camera = std::nullopt);

  // expected_blob_of_led (optional, one entry per pattern LED, -1 unknown): where the LEDs
  // are expected among `blobs`, e.g. the blobs nearest their positions in the last frame.
  // That labelling is scored first, alone, and kept if it scores at most
  // rules.tracked_max_score (then `tracked` is set and no runner-up is computed); otherwise,
  // or without it, every quadrilateral is searched as described above.
  Identification identify(std::span<const detect::Target> blobs,
                          std::span<const int> expected_blob_of_led = {}) const;

  const Pattern& pattern() const { return pattern_; }
  const IdentifyRules& rules() const { return rules_; }

 private:
  // The quadrilateral (convex order) and corner assignment of an expected labelling.
  std::optional<std::pair<std::array<int, 4>, int>> tracked_hypothesis(
      std::span<const detect::Target> blobs, const std::vector<int>& work,
      std::span<const int> expected_blob_of_led) const;
  struct Best;
  class Search;
  // The Identification of a search's best labelling (`out` carries the search's counts).
  Identification labelling(const Best& best, std::span<const detect::Target> blobs,
                           Identification out) const;

  Pattern pattern_;
  IdentifyRules rules_;
  std::optional<CameraHint> camera_;
  std::vector<cv::Matx33d> square_to_pattern_;
  std::vector<cv::Matx33d> pattern_to_square_;  // per corner assignment (rotation, mirror)
  std::vector<std::array<int, 4>> assignment_;  // image corner k -> pattern LED index
  double tolerance_m_;
};

// The identified LEDs as (pattern point, image point) pairs, for the 6-DOF pose.
struct LabelledPoint {
  int led{-1};
  std::string_view name;
  LedRole role{LedRole::Corner};
  cv::Point2d pattern_m;
  cv::Point2d image_px;
};
std::vector<LabelledPoint> labelled_points(const Pattern& pattern, const Identification& id,
                                           std::span<const detect::Target> blobs);

}  // namespace vg::identify
