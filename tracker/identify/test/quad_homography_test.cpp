#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "vg/identify/quad_homography.hpp"

namespace vg::identify {
namespace {

TEST(QuadHomography, AgreesWithOpenCv) {
  const Quad src{{{-0.04, -0.03}, {0.04, -0.03}, {0.04, 0.03}, {-0.04, 0.03}}};
  const Quad dst{{{210.3, 150.2}, {402.7, 171.9}, {380.1, 320.4}, {190.8, 290.0}}};
  const auto h = homography_4pt(src, dst);
  ASSERT_TRUE(h);
  std::vector<cv::Point2f> s, d;
  for (int k = 0; k < 4; ++k) s.emplace_back(src[k]), d.emplace_back(dst[k]);
  const cv::Mat ref = cv::getPerspectiveTransform(s, d);
  for (int k = 0; k < 4; ++k) {
    const auto p = apply(*h, src[k]);
    ASSERT_TRUE(p);
    EXPECT_NEAR(p->x, dst[k].x, 1e-9);
    EXPECT_NEAR(p->y, dst[k].y, 1e-9);
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR((*h)(i, j), ref.at<double>(i, j), 1e-3 * std::abs(ref.at<double>(i, j)) + 1e-6);
}

TEST(QuadHomography, DegenerateQuadHasNoHomography) {
  const Quad line{{{0, 0}, {1, 0}, {2, 0}, {3, 0}}};
  const Quad sq{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  EXPECT_FALSE(homography_4pt(sq, line));
}

}  // namespace
}  // namespace vg::identify
