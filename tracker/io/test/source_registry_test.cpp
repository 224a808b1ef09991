#include "vg/io/source_registry.hpp"

#include <gtest/gtest.h>

#include "vg/io/source_error.hpp"
#include "vg/io/spots_grabber.hpp"

namespace vg::io {
namespace {

std::string open_error(const SourceRegistry& reg, std::string_view uri) {
  try {
    reg.open(uri);
  } catch (const SourceError& e) {
    return e.what();
  }
  return "";
}

TEST(SourceRegistry, BuiltinsOpenTheSyntheticSpots) {
  const SourceRegistry reg = SourceRegistry::with_builtins();
  EXPECT_TRUE(reg.has("file"));
  EXPECT_TRUE(reg.has("images"));
  EXPECT_TRUE(reg.has("synthetic:spots"));
  OpenedSource src = reg.open("synthetic:spots?w=320&h=240&n=3&frames=5&fps=0&seed=9");
  ASSERT_NE(src.grabber, nullptr);
  EXPECT_FALSE(src.live);  // unpaced, finite: file-like
  auto* spots = dynamic_cast<SpotsGrabber*>(src.grabber.get());
  ASSERT_NE(spots, nullptr);
  EXPECT_EQ(spots->options().width, 320);
  EXPECT_EQ(spots->options().spots, 3);
  EXPECT_EQ(spots->options().seed, 9u);
  EXPECT_NE(src.description.find("320x240"), std::string::npos);
  EXPECT_TRUE(reg.open("synthetic:spots").live);  // default: 60 fps, endless
}

TEST(SourceRegistry, UnknownSchemesAndNamesAreClearErrors) {
  const SourceRegistry reg = SourceRegistry::with_builtins();
  std::string e = open_error(reg, "v4l2:/dev/video0");  // not registered by this module
  EXPECT_NE(e.find("unknown source scheme 'v4l2'"), std::string::npos) << e;
  e = open_error(reg, "synthetic:nonesuch");
  EXPECT_NE(e.find("unknown synthetic source 'nonesuch'"), std::string::npos) << e;
  EXPECT_NE(e.find("synthetic:spots"), std::string::npos) << e;
  e = open_error(reg, "synthetic:spots?colour=red");
  EXPECT_NE(e.find("unknown parameter 'colour'"), std::string::npos) << e;
  e = open_error(reg, "synthetic:spots?n=three");
  EXPECT_NE(e.find("n='three' is not a valid number"), std::string::npos) << e;
  e = open_error(reg, "synthetic:spots?w=4");
  EXPECT_NE(e.find("image size"), std::string::npos) << e;
}

TEST(SourceRegistry, OtherModulesRegisterSchemesAndTheMoreSpecificKeyWins) {
  SourceRegistry reg = SourceRegistry::with_builtins();
  std::string seen_target;
  reg.add("v4l2", [&](const SourceSpec& spec) {
    seen_target = spec.target;
    return OpenedSource{std::make_unique<SpotsGrabber>(), true, "fake camera for the test", {}, true};
  });
  reg.add("synthetic", [](const SourceSpec&) {
    SpotsOptions o;
    o.spots = 5;
    return OpenedSource{std::make_unique<SpotsGrabber>(o), true, "generic synthetic", {}, true};
  });
  OpenedSource cam = reg.open("v4l2:/dev/video3");
  EXPECT_EQ(seen_target, "/dev/video3");
  EXPECT_TRUE(cam.live);
  // "synthetic:spots" still goes to the specific factory, other names to the generic one.
  EXPECT_EQ(dynamic_cast<SpotsGrabber&>(*reg.open("synthetic:spots").grabber).options().spots, 2);
  EXPECT_EQ(dynamic_cast<SpotsGrabber&>(*reg.open("synthetic:scene").grabber).options().spots, 5);
}

TEST(SourceRegistry, AFactoryThatReturnsNothingIsAnError) {
  SourceRegistry reg;
  reg.add("null", [](const SourceSpec&) { return OpenedSource{}; });
  EXPECT_NE(open_error(reg, "null:x").find("factory returned no grabber"), std::string::npos);
  EXPECT_THROW(reg.add("", [](const SourceSpec&) { return OpenedSource{}; }),
               std::invalid_argument);
}

}  // namespace
}  // namespace vg::io
