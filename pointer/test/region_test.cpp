// The projected screen mapped to a desktop region.
#include "vg/pointer/region.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace vg::pointer {
namespace {

TEST(PointerRegion, ParsesXYWH) {
  std::string error;
  const auto r = parse_region("100,50,1024,768", error);
  ASSERT_TRUE(r.has_value()) << error;
  EXPECT_EQ(r->x, 100);
  EXPECT_EQ(r->y, 50);
  EXPECT_EQ(r->width, 1024);
  EXPECT_EQ(r->height, 768);
}

TEST(PointerRegion, RefusesMalformedRegionsNamingTheValue) {
  for (const char* bad : {"", "1,2,3", "1,2,3,4,5", "a,b,c,d", "1,2,0,4", "-1,0,10,10", "1,,3,4",
                          "1.5,2,3,4", "0,0,70000,10", "0,0,10,10 "}) {
    std::string error;
    EXPECT_FALSE(parse_region(bad, error).has_value()) << bad;
    EXPECT_NE(error.find(std::string("'") + bad + "'"), std::string::npos) << error;
  }
}

TEST(PointerRegion, CursorToDesktopPixelWithinOnePixelAndClamped) {
  const Region r{100, 50, 1024, 768};
  const auto c = desktop_pixel(r, {0.0, 0.0});
  EXPECT_EQ(c.x, 100);
  EXPECT_EQ(c.y, 50);
  const auto mid = desktop_pixel(r, {0.5, 0.5});
  EXPECT_EQ(mid.x, 100 + 512);
  EXPECT_EQ(mid.y, 50 + 384);
  for (double n = 0; n < 1; n += 0.0137) {  // the pixel holds the continuous position
    const auto p = desktop_pixel(r, {n, 1 - n});
    EXPECT_LE(std::abs(p.x - (100 + n * 1024)), 1.0);
    EXPECT_LE(std::abs(p.y - (50 + (1 - n) * 768)), 1.0);
  }
  const auto out = desktop_pixel(r, {1.2, -0.3});  // off the screen: its edge
  EXPECT_EQ(out.x, 100 + 1023);
  EXPECT_EQ(out.y, 50);
  const auto nan = desktop_pixel(r, {std::nan(""), 1.0});
  EXPECT_EQ(nan.x, 100);
  EXPECT_EQ(nan.y, 50 + 767);
}

}  // namespace
}  // namespace vg::pointer
