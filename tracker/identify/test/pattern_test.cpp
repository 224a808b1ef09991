#include <gtest/gtest.h>

#include "vg/identify/pattern.hpp"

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

}  // namespace
}  // namespace vg::identify
