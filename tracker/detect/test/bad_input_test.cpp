// Bad frames give a clear status and no targets, never a crash or an invented target.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "draw.hpp"
#include "vg/detect/blob_detector.hpp"
#include "vg/detect/input.hpp"
#include "vg/detect/red_blue_detector.hpp"

namespace vg::detect {
namespace {

class BadInput : public ::testing::TestWithParam<int> {
 protected:
  std::unique_ptr<Detector> make(const DetectParams& p = {}) {
    if (GetParam() == 0) return std::make_unique<BlobDetector>(p);
    return std::make_unique<RedBlueDetector>(p);
  }
};

TEST_P(BadInput, EmptyImageIsRefused) {
  auto det = make();
  const Detections d = det->detect(cv::Mat());
  EXPECT_EQ(d.status, DetectStatus::bad_input);
  EXPECT_NE(d.message.find("empty"), std::string_view::npos);
  EXPECT_TRUE(d.targets.empty());
}

TEST_P(BadInput, ColourAnd16BitFramesAreRefusedWithAHint) {
  auto det = make();
  for (const int type : {CV_8UC3, CV_16UC1, CV_32FC1, CV_8UC4}) {
    const Detections d = det->detect(cv::Mat(48, 64, type, cv::Scalar::all(200)));
    EXPECT_EQ(d.status, DetectStatus::bad_input);
    EXPECT_NE(d.message.find("to_grey8"), std::string_view::npos);
  }
}

TEST_P(BadInput, SearchAreaOutsideTheImageIsRefused) {
  auto det = make();
  const Detections d = det->detect(testing::blank(), cv::Rect(100, 100, 10, 10));
  EXPECT_EQ(d.status, DetectStatus::bad_input);
}

TEST_P(BadInput, SaturatedFrameIsOneTargetOrNone) {
  const cv::Mat white = testing::blank(640, 480, 255);
  DetectParams p;
  auto det = make(p);
  const Detections d = det->detect(white);
  ASSERT_TRUE(d.ok());
  ASSERT_EQ(d.targets.size(), 1u);
  EXPECT_EQ(d.targets[0].area, 640 * 480);
  p.max_area = 10000;  // what a tracker sets: LEDs are small
  det->set_params(p);
  EXPECT_TRUE(det->detect(white).targets.empty());
}

TEST_P(BadInput, ThousandsOfNoiseBlobsAreCapped) {
  cv::Mat noise(480, 640, CV_8UC1);
  cv::RNG rng(3);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  DetectParams p;
  p.threshold = 200;
  p.max_targets = 64;
  auto det = make(p);
  const Detections d = det->detect(noise);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d.targets.size(), 64u);
  EXPECT_GT(d.found, 1000u);
  EXPECT_TRUE(d.capped);
}

// A lamp array or sparkle: 300 small bright blobs above and around five larger ones. The cap
// keeps the largest (then brightest) in raster order, not the first found, whatever the path
// (the bit plane and the run labelling both).
TEST_P(BadInput, TheCapKeepsTheLargestTargetsNotTheFirstFound) {
  cv::Mat img = testing::blank(640, 480, 10);
  for (int k = 0; k < 300; ++k)  // 2 x 2 sparkles on a grid, from the top
    testing::box(img, 8 + 20 * (k % 30), 6 + 14 * (k / 30), 2, 2, 180 + k % 50);
  const std::vector<cv::Point> leds{{300, 300}, {360, 310}, {330, 350}, {290, 400}, {380, 420}};
  for (const cv::Point& c : leds) cv::circle(img, c, 4, cv::Scalar(250), cv::FILLED);
  for (const Refinement r : {Refinement::none, Refinement::weighted}) {
    DetectParams p = testing::unrefined_params();
    p.refinement = r;
    p.max_targets = 64;
    auto det = make(p);
    const Detections d = det->detect(img);
    ASSERT_TRUE(d.ok());
    ASSERT_EQ(d.targets.size(), 64u);
    EXPECT_EQ(d.found, 305u);
    EXPECT_TRUE(d.capped);
    int leds_kept = 0, last_y = -1;
    for (const Target& t : d.targets) {
      for (const cv::Point& c : leds)
        if (std::abs(t.centre.x - c.x) < 0.6 && std::abs(t.centre.y - c.y) < 0.6) ++leds_kept;
      EXPECT_GE(t.bbox.y, last_y);  // still in the order found (raster order of the top)
      last_y = t.bbox.y;
    }
    EXPECT_EQ(leds_kept, 5);
    // The other 59 are the brightest sparkles (peaks 229 down): none below 229 - 59 / 6.
    int dimmest = 255;
    for (const Target& t : d.targets)
      if (t.area == 4) dimmest = std::min<int>(dimmest, t.peak);
    EXPECT_GE(dimmest, 219);
  }
}

TEST_P(BadInput, NonContinuousViewsWork) {
  cv::Mat big = testing::blank(100, 100);
  testing::box(big, 40, 40, 4, 4);
  const cv::Mat view = big(cv::Rect(30, 30, 40, 40));
  DetectParams p;
  p.refinement = Refinement::none;
  auto det = make(p);
  const Detections d = det->detect(view);
  ASSERT_EQ(d.targets.size(), 1u);
  EXPECT_DOUBLE_EQ(d.targets[0].centre.x, 11.5);
}

INSTANTIATE_TEST_SUITE_P(Detectors, BadInput, ::testing::Values(0, 1),
                         [](const ::testing::TestParamInfo<int>& p) {
                           return p.param == 0 ? "blob" : "red_blue";
                         });

TEST(ToGrey8, PassesGreyThroughWithoutCopy) {
  const cv::Mat grey = testing::blank();
  cv::Mat out;
  ASSERT_TRUE(to_grey8(grey, out));
  EXPECT_EQ(out.data, grey.data);
}

TEST(ToGrey8, ConvertsColourWithLumaWeights) {
  cv::Mat bgr(2, 2, CV_8UC3, cv::Scalar(0, 0, 200));  // pure red
  cv::Mat out;
  ASSERT_TRUE(to_grey8(bgr, out));
  ASSERT_EQ(out.type(), CV_8UC1);
  EXPECT_NEAR(out.at<std::uint8_t>(0, 0), 0.299 * 200, 1.0);
}

TEST(ToGrey8, Shifts16BitBySignificantBits) {
  cv::Mat raw(1, 3, CV_16UC1);
  raw.at<std::uint16_t>(0, 0) = 1023;  // 10-bit full scale
  raw.at<std::uint16_t>(0, 1) = 512;
  raw.at<std::uint16_t>(0, 2) = 65535;
  cv::Mat out;
  ASSERT_TRUE(to_grey8(raw, out, nullptr, 10));
  EXPECT_EQ(out.at<std::uint8_t>(0, 0), 255);
  EXPECT_EQ(out.at<std::uint8_t>(0, 1), 128);
  EXPECT_EQ(out.at<std::uint8_t>(0, 2), 255);  // saturated
  ASSERT_TRUE(to_grey8(raw, out));             // full 16-bit range
  EXPECT_EQ(out.at<std::uint8_t>(0, 0), 3);
  EXPECT_EQ(out.at<std::uint8_t>(0, 2), 255);
}

TEST(ToGrey8, RefusesOtherTypesWithAMessage) {
  cv::Mat out;
  std::string why;
  EXPECT_FALSE(to_grey8(cv::Mat(4, 4, CV_32FC1), out, &why));
  EXPECT_NE(why.find("CV_32FC1"), std::string::npos);
  EXPECT_FALSE(to_grey8(cv::Mat(), out, &why));
  EXPECT_NE(why.find("empty"), std::string::npos);
  EXPECT_FALSE(to_grey8(cv::Mat(4, 4, CV_16UC1), out, &why, 20));
}

}  // namespace
}  // namespace vg::detect
