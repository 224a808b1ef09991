// The SIMD weighted centroids (SSE2, AVX-512BW) against the per-pixel reference loop: the
// same integer sums, so the same centres to the last bit.
#include "../src/refine.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace vg::detect::detail {
namespace {

class WeightedCentroidIsa : public ::testing::TestWithParam<RefineIsa> {
 protected:
  void SetUp() override {
    if (!refine_supported(GetParam())) GTEST_SKIP() << "instruction set not supported here";
  }
};

TEST_P(WeightedCentroidIsa, EqualsTheReferenceLoopOnRandomWindows) {
  cv::Mat img(60, 90, CV_8UC1);
  cv::RNG rng(11);
  rng.fill(img, cv::RNG::UNIFORM, 0, 256);
  const cv::Rect limit(0, 0, img.cols, img.rows);
  int refined = 0;
  for (int k = 0; k < 4000; ++k) {
    DetectParams p;
    p.threshold = rng.uniform(0, 255);
    p.refine_margin = rng.uniform(0, 3);
    p.background = rng.uniform(0, 3) == 0 ? rng.uniform(0, 80) : -1;
    const cv::Rect box(rng.uniform(0, img.cols - 1), rng.uniform(0, img.rows - 1),
                       rng.uniform(1, 16), rng.uniform(1, 20));
    const cv::Rect clipped = box & limit;
    const auto fast = weighted_centroid(img, clipped, limit, p, GetParam());
    const auto ref = weighted_centroid(img, clipped, limit, p, RefineIsa::scalar);
    ASSERT_EQ(fast.has_value(), ref.has_value()) << k;
    if (!ref) continue;
    ++refined;
    EXPECT_EQ(fast->x, ref->x) << k;
    EXPECT_EQ(fast->y, ref->y) << k;
  }
  EXPECT_GT(refined, 500);  // the comparison saw real centres, not only rejections
}

// Spots on a dark frame: most windows have no bright pixel outside the box (the SIMD paths'
// shortcut for isolated targets), some do (spots close together), some are cut by the image.
TEST_P(WeightedCentroidIsa, EqualsTheReferenceOnIsolatedAndCrowdedSpots) {
  cv::Mat img(120, 160, CV_8UC1);
  cv::RNG rng(23);
  rng.fill(img, cv::RNG::UNIFORM, 0, 30);
  std::vector<cv::Rect> boxes;
  for (int k = 0; k < 150; ++k) {
    const cv::Point c(rng.uniform(-2, img.cols + 2), rng.uniform(-2, img.rows + 2));
    const int r = rng.uniform(1, 7);
    cv::circle(img, c, r, cv::Scalar(rng.uniform(60, 256)), cv::FILLED);
    boxes.emplace_back(c.x - r, c.y - r, 2 * r + 1, 2 * r + 1);
  }
  const cv::Rect limit(0, 0, img.cols, img.rows);
  int refined = 0;
  for (const int margin : {0, 1, 2}) {
    for (const cv::Rect& b : boxes) {
      DetectParams p;
      p.threshold = 45;
      p.refine_margin = margin;
      const cv::Rect clipped = b & limit;
      if (clipped.empty()) continue;
      const auto fast = weighted_centroid(img, clipped, limit, p, GetParam());
      const auto ref = weighted_centroid(img, clipped, limit, p, RefineIsa::scalar);
      ASSERT_EQ(fast.has_value(), ref.has_value()) << b;
      if (!ref) continue;
      ++refined;
      EXPECT_EQ(fast->x, ref->x) << b << " margin " << margin;
      EXPECT_EQ(fast->y, ref->y) << b << " margin " << margin;
    }
  }
  EXPECT_GT(refined, 300);
}

TEST_P(WeightedCentroidIsa, EqualsTheReferenceOnASpotInsideAnRoiView) {
  cv::Mat big(40, 64, CV_8UC1, cv::Scalar(12));
  cv::circle(big, cv::Point(30, 20), 3, cv::Scalar(180), cv::FILLED);
  big.at<std::uint8_t>(19, 31) = 230;
  const cv::Mat view = big(cv::Rect(5, 3, 50, 30));  // not continuous
  DetectParams p;
  p.threshold = 40;
  const cv::Rect box(22, 14, 7, 7);  // view coordinates of the disc
  const cv::Rect limit(0, 0, view.cols, view.rows);
  const auto fast = weighted_centroid(view, box, limit, p, GetParam());
  const auto ref = weighted_centroid(view, box, limit, p, RefineIsa::scalar);
  ASSERT_TRUE(fast && ref);
  EXPECT_EQ(fast->x, ref->x);
  EXPECT_EQ(fast->y, ref->y);
  EXPECT_NEAR(fast->x, 25.0, 0.3);
  EXPECT_NEAR(fast->y, 17.0, 0.3);
}

INSTANTIATE_TEST_SUITE_P(Simd, WeightedCentroidIsa,
                         ::testing::Values(RefineIsa::sse2, RefineIsa::avx512, RefineIsa::best),
                         [](const ::testing::TestParamInfo<RefineIsa>& p) {
                           return p.param == RefineIsa::sse2     ? std::string("sse2")
                                  : p.param == RefineIsa::avx512 ? std::string("avx512bw")
                                                                 : std::string("best");
                         });

}  // namespace
}  // namespace vg::detect::detail
