#include <random>
#include <string>

#include <gtest/gtest.h>

#include "projection.hpp"
#include "vg/identify/identifier.hpp"

namespace vg::identify {
namespace {

using test::project;
using test::rotation;

Identifier thesis_identifier(Pattern p = default_pattern(), IdentifyRules rules = {}) {
  return Identifier(std::move(p), rules, CameraHint{{319.5, 239.5}, 300, 5000});
}

// detect::Target index (into `blobs`) that each visible LED should get, given the same hidden list.
std::vector<int> expected_labels(const Pattern& p, const std::vector<std::string>& hidden) {
  std::vector<int> e(p.leds().size(), -1);
  int next = 0;
  for (std::size_t i = 0; i < p.leds().size(); ++i) {
    bool skip = false;
    for (const auto& h : hidden) skip = skip || h == p.leds()[i].name;
    if (!skip) e[i] = next++;
  }
  return e;
}

TEST(Identifier, FrontalPatternWithTrigger) {
  const Identifier id(default_pattern());  // no camera hint: interior LEDs alone decide
  const auto blobs = project(id.pattern(), rotation(0, 0, 0), {0, 0, 0.3});
  const Identification r = id.identify(blobs);
  ASSERT_TRUE(r.identified()) << to_string(r.status);
  EXPECT_EQ(r.blob_of_led, expected_labels(id.pattern(), {}));
  EXPECT_TRUE(r.trigger_lit);
  EXPECT_EQ(r.leds_seen, 6);
  EXPECT_LT(r.worst_residual_m, 1e-9);
  // The corner homography maps the pattern centre to the image centre.
  const cv::Vec3d c = r.image_from_pattern * cv::Vec3d(0, 0, 1);
  EXPECT_NEAR(c[0] / c[2], 319.5, 1e-6);
  EXPECT_NEAR(c[1] / c[2], 239.5, 1e-6);
}

TEST(Identifier, FullTurnInPlaneWithPerspective) {
  const Identifier id = thesis_identifier();
  int cases = 0;
  for (double rz = 0; rz < 360; rz += 10)
    for (double rx : {-40.0, 0.0, 35.0})
      for (double ry : {-45.0, 0.0, 30.0})
        for (const std::vector<std::string>& hidden :
             {std::vector<std::string>{}, {"Lt"}, {"L1"}}) {
          const auto blobs =
              project(id.pattern(), rotation(rx, ry, rz), {0.05, -0.03, 0.35}, hidden);
          const Identification r = id.identify(blobs);
          ASSERT_TRUE(r.identified()) << rx << " " << ry << " " << rz << " " << to_string(r.status);
          ASSERT_EQ(r.blob_of_led, expected_labels(id.pattern(), hidden))
              << rx << " " << ry << " " << rz;
          EXPECT_EQ(r.trigger_lit, hidden.empty() || hidden[0] != "Lt");
          ++cases;
        }
  EXPECT_EQ(cases, 36 * 9 * 3);
}

TEST(Identifier, StrongPerspective) {
  const Identifier id = thesis_identifier();
  for (double tilt : {55.0, 60.0, -60.0}) {
    const auto blobs = project(id.pattern(), rotation(tilt, tilt / 2, 20), {0, 0, 0.25});
    const Identification r = id.identify(blobs);
    ASSERT_TRUE(r.identified()) << tilt;
    EXPECT_EQ(r.blob_of_led, expected_labels(id.pattern(), {}));
  }
}

TEST(Identifier, LostWhenNeitherL1NorLtIsSeen) {
  const Identifier id = thesis_identifier();
  const auto blobs = project(id.pattern(), rotation(10, -5, 30), {0, 0, 0.3}, {"L1", "Lt"});
  const Identification r = id.identify(blobs);
  EXPECT_FALSE(r.identified());
  EXPECT_EQ(r.status, IdentifyStatus::NoPattern);
}

TEST(Identifier, LostWhenACornerIsMissing) {
  const Identifier id = thesis_identifier();
  for (const char* corner : {"L2", "L3", "L4", "L5"}) {
    const auto blobs = project(id.pattern(), rotation(10, -15, 70), {0, 0, 0.3}, {corner});
    EXPECT_FALSE(id.identify(blobs).identified()) << corner;
  }
  EXPECT_EQ(id.identify(std::vector<detect::Target>(3)).status, IdentifyStatus::TooFewBlobs);
}

TEST(Identifier, NeverMislabelsUnderRandomDistractors) {
  const Identifier id = thesis_identifier();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-180, 180), tilt(-35, 35), u(0, 640), v(0, 480);
  std::uniform_real_distribution<double> x(-0.08, 0.08), z(0.25, 0.6);
  std::uniform_int_distribution<int> extra(1, 6), which(0, 2);
  int identified = 0, wrong = 0;
  constexpr int kTrials = 400;
  for (int trial = 0; trial < kTrials; ++trial) {
    std::vector<std::string> hidden;
    if (which(rng) == 1) hidden = {"L1"};
    if (which(rng) == 2) hidden = {"Lt"};
    auto blobs = project(id.pattern(), rotation(tilt(rng), tilt(rng), angle(rng)),
                         {x(rng), x(rng), z(rng)}, hidden);
    const auto expect = expected_labels(id.pattern(), hidden);
    for (int k = extra(rng); k > 0; --k)
      blobs.push_back(detect::Target{{u(rng), v(rng)}, 12, {}, 220});
    const Identification r = id.identify(blobs);
    if (r.identified()) {
      ++identified;
      wrong += r.blob_of_led != expect;
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_GE(identified, kTrials * 9 / 10);
  std::printf("identified %d of %d frames with 1-6 random distractors, %d wrong\n", identified,
              kTrials, wrong);
}

// The labelling expected from the last frame is scored first and kept when it explains the
// blobs: the same answer as the full search, with one hypothesis instead of dozens.
TEST(Identifier, TrackedLabellingIsKeptWhenRight) {
  const Identifier id = thesis_identifier();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 640), v(0, 480);
  int kept = 0, cases = 0;
  for (double rz = 0; rz < 360; rz += 15)
    for (const std::vector<std::string>& hidden : {std::vector<std::string>{}, {"Lt"}}) {
      auto blobs = project(id.pattern(), rotation(20, -15, rz), {0.02, 0.01, 0.35}, hidden);
      for (int k = 0; k < 3; ++k) blobs.push_back(detect::Target{{u(rng), v(rng)}, 12, {}, 220});
      const auto expect = expected_labels(id.pattern(), hidden);
      const Identification full = id.identify(blobs);
      const Identification tracked = id.identify(blobs, expect);
      ASSERT_TRUE(tracked.identified()) << rz;
      EXPECT_EQ(tracked.blob_of_led, expect) << rz;
      if (full.identified()) {
        EXPECT_EQ(full.blob_of_led, tracked.blob_of_led) << rz;
      }
      kept += tracked.tracked;
      if (tracked.tracked) {
        EXPECT_EQ(tracked.hypotheses, 1) << rz;
      }
      ++cases;
    }
  // Not kept (then searched in full, same answer) only when a distractor falls inside the
  // corner quadrilateral while the trigger is off (0.25 + 0.5 + residuals > 0.75).
  EXPECT_GE(kept * 10, cases * 9);
}

// A wrong expectation (the corners turned by one place, or a distractor as a corner) is not
// kept: the full search runs and finds the right labelling.
TEST(Identifier, WrongTrackedLabellingFallsBackToTheFullSearch) {
  const Identifier id = thesis_identifier();
  auto blobs = project(id.pattern(), rotation(20, -15, 30), {0.02, 0.01, 0.35});
  blobs.push_back(detect::Target{{600, 50}, 12, {}, 220});
  const auto expect = expected_labels(id.pattern(), {});
  const auto& c = id.pattern().corners();
  std::vector<int> turned = expect;
  for (int k = 0; k < 4; ++k) turned[c[k]] = expect[c[(k + 1) % 4]];
  std::vector<int> with_distractor = expect;
  with_distractor[c[2]] = static_cast<int>(blobs.size()) - 1;
  std::vector<int> bad_index = expect;
  bad_index[c[0]] = 99;
  for (const auto& wrong : {turned, with_distractor, bad_index, std::vector<int>{1, 2}}) {
    const Identification r = id.identify(blobs, wrong);
    ASSERT_TRUE(r.identified()) << to_string(r.status);
    EXPECT_FALSE(r.tracked);
    EXPECT_EQ(r.blob_of_led, expect);
  }
}

TEST(Identifier, ReflectionsNextToTheLedsDoNotConfuseIt) {
  const Identifier id = thesis_identifier();
  auto blobs = project(id.pattern(), rotation(20, 10, 100), {0.02, 0.01, 0.3});
  const auto expect = expected_labels(id.pattern(), {});
  // Dim reflections of L4 and L5 a little below them, as off a glossy table.
  for (const char* led : {"L4", "L5"})
    blobs.push_back(
        detect::Target{blobs[*id.pattern().index_of(led)].centre + cv::Point2d(0, 25), 6, {}, 90});
  const Identification r = id.identify(blobs);
  ASSERT_TRUE(r.identified()) << to_string(r.status);
  EXPECT_EQ(r.blob_of_led, expect);
}

TEST(Identifier, CapsTheSearch) {
  IdentifyRules rules;
  rules.max_area_px = 400;
  const Identifier id = thesis_identifier(default_pattern(), rules);
  auto blobs = project(id.pattern(), rotation(0, 0, 45), {0, 0, 0.3});
  // 40 lamps, too large to be LEDs: kept out of the search, the pattern is still found.
  for (int k = 0; k < 40; ++k) blobs.push_back(detect::Target{{10.0 + 15 * k, 470}, 900, {}, 255});
  Identification r = id.identify(blobs);
  ASSERT_TRUE(r.identified());
  EXPECT_EQ(r.blob_of_led, expected_labels(id.pattern(), {}));
  EXPECT_LE(r.hypotheses, 15 * 4);
  // 40 LED-like blobs: the search stays bounded (12 blobs: C(12,4) quadrilaterals x 4).
  for (auto& b : blobs) b.area = 12;
  r = id.identify(blobs);
  EXPECT_LE(r.hypotheses, 495 * 4);
  if (r.identified()) {
    EXPECT_EQ(r.blob_of_led, expected_labels(id.pattern(), {}));
  }
}

// Blobs of the pattern through a lens with k1 = -0.2 (cv::projectPoints), raw or undistorted.
std::vector<detect::Target> distorted_blobs(const Pattern& p, double x, double y, double rz,
                                            bool undistort) {
  const std::vector<double> dist{-0.2, 0, 0, 0, 0};
  std::vector<cv::Point3d> obj;
  for (const PatternLed& l : p.leds()) obj.emplace_back(l.position_m.x, l.position_m.y, 0);
  std::vector<cv::Point2d> img;
  cv::Vec3d rvec;
  cv::Rodrigues(test::rotation(20, -15, rz), rvec);
  const cv::Mat k(test::thesis_k());
  cv::projectPoints(obj, rvec, cv::Vec3d(x, y, 0.3), k, dist, img);
  if (undistort) cv::undistortPoints(std::vector<cv::Point2d>(img), img, k, dist, cv::noArray(), k);
  std::vector<detect::Target> blobs;
  for (const auto& pt : img) blobs.push_back(detect::Target{pt, 12, {}, 220});
  return blobs;
}

TEST(Identifier, DistortedLensIdentifiesOnUndistortedPoints) {
  // With a calibrated camera the pipeline undistorts the centroids first: the corner
  // homography and the rigidity test then hold as on an ideal lens.
  const Identifier id = thesis_identifier();
  for (double x : {-0.12, 0.0, 0.12})
    for (double y : {-0.08, 0.0, 0.08})
      for (double rz : {0.0, 90.0, 200.0}) {
        const Identification r = id.identify(distorted_blobs(id.pattern(), x, y, rz, true));
        ASSERT_TRUE(r.identified()) << x << " " << y << " " << rz;
        EXPECT_EQ(r.blob_of_led, expected_labels(id.pattern(), {}));
        EXPECT_LT(r.rigidity, 0.01);
      }
}

TEST(Identifier, RawDistortedPointsNeedTheRigidityTestRelaxed) {
  // Uncalibrated, k1 = -0.2 bends a pattern near the image corner far from any plane's
  // homography (rigidity violation up to ~1.3, as large as a wrong labelling's): with the
  // rigidity test relaxed, the interior LEDs still pick the right labelling.
  IdentifyRules relaxed;
  relaxed.max_rigidity = 3;
  relaxed.rigidity_tolerance = 1;
  relaxed.match_tolerance = 0.12;
  const Identifier id = thesis_identifier(default_pattern(), relaxed);
  int ok = 0;
  for (double x : {-0.12, 0.0, 0.12})
    for (double y : {-0.08, 0.0, 0.08})
      for (double rz : {0.0, 90.0, 200.0}) {
        const Identification r = id.identify(distorted_blobs(id.pattern(), x, y, rz, false));
        if (!r.identified()) continue;
        ++ok;
        EXPECT_EQ(r.blob_of_led, expected_labels(id.pattern(), {})) << x << " " << y << " " << rz;
      }
  EXPECT_GE(ok, 25);
}

TEST(Identifier, WorksOnAPatternFromADeviceFile) {
  const Pattern p = parse_pattern(R"(
name: wide-trapezoid
units: mm
leds:
  - {name: A, x: -60, y: -20, role: corner}
  - {name: B, x: 60, y: -20, role: corner}
  - {name: C, x: 40, y: 25, role: corner}
  - {name: D, x: -40, y: 25, role: corner}
  - {name: I, x: 0, y: -10, role: identification}
  - {name: T, x: 20, y: 10, role: trigger}
)");
  const Identifier id = thesis_identifier(p);
  for (double rz = 0; rz < 360; rz += 30) {
    const auto blobs = project(p, rotation(15, -20, rz), {0, 0, 0.4}, {"T"});
    const Identification r = id.identify(blobs);
    ASSERT_TRUE(r.identified()) << rz;
    EXPECT_EQ(r.blob_of_led, expected_labels(p, {"T"}));
    EXPECT_FALSE(r.trigger_lit);
  }
}

TEST(Identifier, LabelledPointsPairPatternAndImage) {
  const Identifier id = thesis_identifier();
  const auto blobs = project(id.pattern(), rotation(0, 0, 0), {0, 0, 0.3}, {"Lt"});
  const auto pts = labelled_points(id.pattern(), id.identify(blobs), blobs);
  ASSERT_EQ(pts.size(), 5u);
  for (const LabelledPoint& lp : pts) {
    EXPECT_EQ(id.pattern().leds()[lp.led].name, lp.name);
    EXPECT_EQ(lp.image_px, blobs[id.identify(blobs).blob_of_led[lp.led]].centre);
  }
}

TEST(Identifier, RefusesAPatternWithoutInteriorLeds) {
  const Pattern corners_only("corners", {{"a", {-1, -1}, LedRole::Corner},
                                         {"b", {1, -1}, LedRole::Corner},
                                         {"c", {1, 1}, LedRole::Corner},
                                         {"d", {-1, 1}, LedRole::Corner}});
  EXPECT_THROW(Identifier{corners_only}, std::invalid_argument);
}

}  // namespace
}  // namespace vg::identify

namespace vg::identify {
namespace {

// Blobs of a real LED's size (area 100 px) and a halo fragment (area 2) 5 px below corner L2,
// inside the corner quadrilateral: the right labelling has an unexplained blob inside its
// corners, the fragment as L2 has not, and the two score alike.
std::vector<detect::Target> pattern_with_fragment(const Pattern& p) {
  auto blobs = test::project(p, test::rotation(15, -10, 20), {0.01, -0.01, 0.35}, {"Lt"});
  for (auto& b : blobs) b.area = 100;
  const cv::Point2d l2 = blobs[static_cast<std::size_t>(*p.index_of("L2"))].centre;
  blobs.push_back(detect::Target{l2 + cv::Point2d(0, 5), 2, {}, 30});
  return blobs;
}

TEST(Identifier, AHaloFragmentBesideACornerIsNoCandidateOfThePatternsSize) {
  const Identifier id = thesis_identifier();
  const auto blobs = pattern_with_fragment(id.pattern());
  const Identification r = id.identify(blobs);
  ASSERT_TRUE(r.identified()) << to_string(r.status);
  EXPECT_EQ(r.blob_of_led, expected_labels(id.pattern(), {"Lt"}));
  // Without the size rule the two labellings tie: refused as ambiguous (or the fragment taken).
  IdentifyRules off;
  off.max_size_ratio = 0;
  const Identification r0 = thesis_identifier(default_pattern(), off).identify(blobs);
  EXPECT_FALSE(r0.identified() && r0.blob_of_led == expected_labels(id.pattern(), {"Lt"}))
      << "score " << r0.score << " runner-up " << r0.runner_up_score;
}

// The pattern 0.7 m away, turned 49 degrees from the camera, with the areas of the five lit LEDs
// of one such frame of the fusion accuracy run (2 to 14 px: dim spots, their thresholded areas
// measure brightness more than size). Read as they are, the corners' areas differ by 7x and no
// quadrilateral is a hypothesis; with areas under size_floor_px read as 4, they are one size.
TEST(Identifier, SmallDimLedsOfUnequalAreasAreStillOneSize) {
  const Identifier id = thesis_identifier();
  auto blobs = project(id.pattern(), rotation(5, -49, 27), {0.05, -0.027, 0.7}, {"Lt"});
  ASSERT_EQ(blobs.size(), 5u);
  const int areas[] = {10, 9, 2, 5, 14};  // L1, L2, L3, L4, L5
  for (std::size_t i = 0; i < blobs.size(); ++i) blobs[i].area = areas[i];
  const Identification r = id.identify(blobs);
  ASSERT_TRUE(r.identified()) << to_string(r.status);
  EXPECT_EQ(r.blob_of_led, expected_labels(id.pattern(), {"Lt"}));
  IdentifyRules no_floor;
  no_floor.size_floor_px = 0;
  EXPECT_EQ(thesis_identifier(default_pattern(), no_floor).identify(blobs).status,
            IdentifyStatus::NoPattern);
  // LEDs of 30 px and a hot pixel (1 px) beside a corner: the floor leaves it out of the
  // pattern's size (30 / 4 is over the ratio of 6), the labelling is the right one.
  for (auto& b : blobs) b.area = 30;
  blobs.push_back(detect::Target{blobs[4].centre + cv::Point2d(4, 0), 1, {}, 40});
  const Identification h = id.identify(blobs);
  ASSERT_TRUE(h.identified()) << to_string(h.status);
  EXPECT_EQ(h.blob_of_led, expected_labels(id.pattern(), {"Lt"}));
  IdentifyRules bad;
  bad.size_floor_px = -1;
  EXPECT_THROW(thesis_identifier(default_pattern(), bad), std::invalid_argument);
}

TEST(Identifier, HotPixelsInsideThePatternCostNothing) {
  const Identifier id = thesis_identifier();
  auto blobs = test::project(id.pattern(), test::rotation(10, 20, -30), {0, 0, 0.4}, {"Lt"});
  for (auto& b : blobs) b.area = 60;
  // Eight hot pixel pairs inside the corner quadrilateral, one 2 px from where Lt would be.
  const cv::Point2d c = blobs[0].centre;
  for (int k = 0; k < 8; ++k)
    blobs.push_back(detect::Target{c + cv::Point2d(8.0 * k - 20, 6.0 * (k % 3)), 2, {}, 200});
  const Identification r = id.identify(blobs);
  ASSERT_TRUE(r.identified()) << to_string(r.status);
  EXPECT_EQ(r.blob_of_led, expected_labels(id.pattern(), {"Lt"}));
  EXPECT_FALSE(r.trigger_lit);
}

TEST(Identifier, ManySmallBlobsNeverPushTheLedsOutOfTheSearch) {
  const Identifier id = thesis_identifier();
  auto blobs = test::project(id.pattern(), test::rotation(0, 25, 10), {0.02, 0, 0.35});
  for (auto& b : blobs) b.area = 80;
  // 40 hot pixel pairs spread over the image, more than max_blobs (12): the LEDs, larger, are
  // kept in the working set (the median size would be a hot pixel's).
  for (int k = 0; k < 40; ++k)
    blobs.push_back(detect::Target{{7.0 + 15.7 * k, 10.0 + 11.3 * k}, 2, {}, 180});
  const Identification r = id.identify(blobs);
  ASSERT_TRUE(r.identified()) << to_string(r.status);
  EXPECT_EQ(r.blob_of_led, expected_labels(id.pattern(), {}));
  // The expected (tracked) labelling's blobs stay in the working set even when smaller.
  auto small = blobs;
  for (std::size_t i = 0; i < 6; ++i) small[i].area = 2;
  for (std::size_t i = 6; i < small.size(); ++i) small[i].area = 5;
  const std::vector<int> expected = expected_labels(id.pattern(), {});
  const Identification t = id.identify(small, expected);
  ASSERT_TRUE(t.identified()) << to_string(t.status);
  EXPECT_TRUE(t.tracked);
  EXPECT_EQ(t.blob_of_led, expected);
}

}  // namespace
}  // namespace vg::identify
