#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "vg/identify/pattern.hpp"
#include "vg/testing/mutate_text.hpp"

namespace vg::identify {
namespace {

TEST(Pattern, DefaultMatchesTheDesign) {
  const Pattern p = default_pattern();
  ASSERT_EQ(p.leds().size(), 6u);
  const auto& c = p.corners();
  EXPECT_EQ(p.leds()[c[0]].name, "L2");
  EXPECT_EQ(p.leds()[c[1]].name, "L3");
  EXPECT_EQ(p.leds()[c[2]].name, "L4");
  EXPECT_EQ(p.leds()[c[3]].name, "L5");
  ASSERT_TRUE(p.trigger());
  EXPECT_EQ(p.leds()[*p.trigger()].name, "Lt");
  EXPECT_NEAR(p.leds()[*p.index_of("L1")].position_m.x, -0.025, 1e-12);
  EXPECT_NEAR(p.size_m(), std::sqrt(0.08 * 0.06), 1e-12);
}

TEST(Pattern, ParsesJsonAndYaml) {
  const Pattern j = parse_pattern(R"({"name": "j", "units": "m", "leds": [
      {"name": "a", "x": -0.05, "y": -0.05, "role": "corner"},
      {"name": "b", "x": 0.05, "y": -0.05, "role": "corner"},
      {"name": "c", "x": 0.05, "y": 0.05, "role": "corner"},
      {"name": "d", "x": -0.05, "y": 0.05, "role": "corner"},
      {"name": "i", "x": 0.01, "y": 0.02, "role": "identification"}]})");
  EXPECT_EQ(j.name(), "j");
  EXPECT_NEAR(j.leds()[4].position_m.y, 0.02, 1e-12);
  EXPECT_FALSE(j.trigger());
  const Pattern y = parse_pattern(
      "leds:\n"
      "  - {name: a, x: -50, y: -50, role: corner}\n"
      "  - {name: b, x: 50, y: -50, role: corner}\n"
      "  - {name: c, x: 50, y: 50, role: corner}\n"
      "  - {name: d, x: -50, y: 50, role: corner}\n"
      "  - {name: t, x: 10, y: 20, role: trigger}\n");
  EXPECT_NEAR(y.leds()[0].position_m.x, -0.05, 1e-12);
  EXPECT_TRUE(y.trigger());
}

void expect_error(const std::string& text, const std::string& fragment) {
  try {
    parse_pattern(text, "dev.yaml");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("dev.yaml"), std::string::npos) << e.what();
  }
}

TEST(Pattern, ClearErrors) {
  const std::string corners3 =
      "leds: [{name: a, x: 0, y: 0, role: corner}, {name: b, x: 1, y: 0, role: corner},"
      " {name: c, x: 1, y: 1, role: corner}]";
  expect_error(corners3, "exactly 4 corner");
  expect_error("leds: [{name: a, x: 0, y: 0, role: knob}]", "unknown role");
  expect_error("leds: [{name: a, x: 0, role: corner}]", "needs name, x, y and role");
  // An unknown key would be dropped: a z flattened the LED onto the plane.
  expect_error("leds: [{name: a, x: 0, y: 0, z: 5, role: corner}]",
               "leds[0]: unknown key 'z' (line 1; the keys are name, x, y, role)");
  expect_error("leds: []\nunit: mm\n", "unknown key 'unit' (line 2;");
  expect_error("leds: []\n---\nleds: []\n", "a second YAML document");
  expect_error("units: inch\nleds: []", "units");
  expect_error("[1, 2]", "expected a map");
  expect_error("leds: {", "not YAML/JSON");
  expect_error("leds: [{name: a, x: 0, y: 0, role: corner}, {name: a, x: 1, y: 0, role: corner}]",
               "used twice");
  expect_error(
      "leds: [{name: a, x: 0, y: 0, role: corner}, {name: b, x: 1, y: 0, role: corner},"
      " {name: c, x: 1, y: 1, role: corner}, {name: d, x: 0.9, y: 0.5, role: corner}]",
      "convex");
  expect_error("leds: [{name: a, x: zero, y: 0, role: corner}]", "dev.yaml");
  EXPECT_THROW(load_pattern("/nonexistent/device.yaml"), std::invalid_argument);
}

constexpr double mm = 1e-3;

// The default pattern's four corners (L2..L5) and what is added to them.
std::vector<PatternLed> corners_and(std::vector<PatternLed> more) {
  std::vector<PatternLed> leds = {{"L2", {-40 * mm, -30 * mm}, LedRole::Corner},
                                  {"L3", {40 * mm, -30 * mm}, LedRole::Corner},
                                  {"L4", {40 * mm, 30 * mm}, LedRole::Corner},
                                  {"L5", {-40 * mm, 30 * mm}, LedRole::Corner}};
  leds.insert(leds.end(), more.begin(), more.end());
  return leds;
}

std::string error_of(std::vector<PatternLed> leds) {
  try {
    Pattern("p", std::move(leds));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Pattern, CoincidentLedsAreRefusedNamingBoth) {
  EXPECT_EQ(error_of(corners_and({{"L1", {18 * mm, 0}, LedRole::Identification},
                                  {"Lt", {18 * mm, 0.3 * mm}, LedRole::Trigger}})),
            "pattern: LEDs 'L1' and 'Lt' are less than 0.5 mm apart (one blob in the image)");
  EXPECT_EQ(error_of(corners_and({{"L1", {-40 * mm, -30 * mm}, LedRole::Identification}})),
            "pattern: LEDs 'L2' and 'L1' are less than 0.5 mm apart (one blob in the image)");
  std::vector<PatternLed> repeated_corner = corners_and({});
  repeated_corner[2].position_m = repeated_corner[1].position_m;
  EXPECT_NE(error_of(repeated_corner).find("LEDs 'L3' and 'L4' are less than 0.5 mm apart"),
            std::string::npos);
  // 0.6 mm apart: two blobs a camera can still tell apart close up.
  EXPECT_EQ(error_of(corners_and({{"L1", {18 * mm, 0}, LedRole::Identification},
                                  {"Lt", {18.6 * mm, 0}, LedRole::Trigger}})),
            "accepted");
}

TEST(Pattern, CollinearOrNearlyCollinearCornersAreRefused) {
  std::vector<PatternLed> collinear = corners_and({});
  collinear[2].position_m = {40 * mm, 0};
  collinear[3].position_m = {40 * mm, 30 * mm};  // L3, L4, L5 on x = 40 mm
  EXPECT_EQ(error_of(collinear), "pattern: the 4 corners do not form a convex quadrilateral");
  std::vector<PatternLed> nearly = corners_and({});
  nearly[2].position_m = {0, 0.3 * mm};  // 0.24 mm off the line L3-L5, on the convex side
  const std::string e = error_of(nearly);
  EXPECT_NE(e.find("corner 'L4' is less than 0.5 mm from the line through 'L3' and 'L5'"),
            std::string::npos)
      << e;
}

TEST(Pattern, NonFiniteFarOrTooFewCornersAreRefused) {
  std::vector<PatternLed> nan = corners_and({});
  nan[0].position_m.x = std::nan("");
  EXPECT_EQ(error_of(nan), "pattern: LED 'L2' has a non-finite position");
  std::vector<PatternLed> inf = corners_and({});
  inf[3].position_m.y = -INFINITY;
  EXPECT_EQ(error_of(inf), "pattern: LED 'L5' has a non-finite position");
  std::vector<PatternLed> far = corners_and({});
  far[1].position_m.x = 1e305;
  EXPECT_EQ(error_of(far), "pattern: LED 'L3' is more than 10 m from the device origin");
  std::vector<PatternLed> three = corners_and({});
  three.pop_back();
  EXPECT_EQ(error_of(three), "pattern: needs exactly 4 corner LEDs, has 3");
  EXPECT_EQ(error_of({}), "pattern: needs exactly 4 corner LEDs, has 0");
  EXPECT_EQ(error_of(corners_and({{"L6", {0, 40 * mm}, LedRole::Corner}})),
            "pattern: needs exactly 4 corner LEDs, has 5");
}

TEST(Pattern, DeviceFileErrorsNameTheFileOnce) {
  // parse_pattern runs the same rules, the file in place of "pattern".
  expect_error(
      "leds: [{name: a, x: 0, y: 0, role: corner}, {name: b, x: 50, y: 0, role: corner},"
      " {name: c, x: 50, y: 50, role: corner}, {name: d, x: 0, y: 50, role: corner},"
      " {name: i, x: 50.2, y: 50, role: id}]",
      "dev.yaml: LEDs 'c' and 'i' are less than 0.5 mm apart");
  expect_error(
      "leds: [{name: a, x: 0, y: 0, role: corner}, {name: b, x: 50, y: 0, role: corner},"
      " {name: c, x: 50, y: 50, role: corner}, {name: d, x: 0, y: 1e308, role: corner}]",
      "dev.yaml: LED 'd' is more than 10 m");
  expect_error("leds: [{name: a, x: .nan, y: 0, role: corner}]",
               "dev.yaml: LED 'a' has a non-finite");
}

// Random edits of a valid device file (fixed seed): each either parses to a pattern that passes
// the rules or is refused with std::invalid_argument; never another exception, never a crash.
TEST(Pattern, MutatedDeviceFilesParseOrAreRefusedCleanly) {
  const std::string valid =
      "name: m\nunits: mm\nleds:\n  - {name: L2, x: -40, y: -30, role: corner}\n"
      "  - {name: L3, x: 40, y: -30, role: corner}\n  - {name: L4, x: 40, y: 30, role: corner}\n"
      "  - {name: L5, x: -40, y: 30, role: corner}\n  - {name: L1, x: -25, y: -18, role: id}\n";
  const std::string alphabet = "-.0123456789e:{}[], \n#'\"abcmnxy";
  std::mt19937 rng(7);
  int parsed = 0, refused = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const std::string text = vg::testing::mutate_text(valid, alphabet, rng);
    try {
      const Pattern p = parse_pattern(text, "m.yaml");
      ++parsed;
      EXPECT_EQ(p.corners().size(), 4u);
      for (const PatternLed& l : p.leds()) EXPECT_TRUE(std::isfinite(l.position_m.x)) << text;
      EXPECT_GT(p.size_m(), 0) << text;
    } catch (const std::invalid_argument& e) {
      ++refused;
      EXPECT_EQ(std::string(e.what()).rfind("m.yaml", 0), 0u) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "unexpected " << e.what() << " for:\n" << text;
    }
  }
  EXPECT_GT(parsed, 100);
  EXPECT_GT(refused, 100);
}

}  // namespace
}  // namespace vg::identify
