// Both detectors give the same targets, to the last bit, with every row scan and refinement
// instruction set this CPU has (the run-time choice, forced through RunImage::set_default_isa).
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "vg/detect/blob_detector.hpp"
#include "vg/detect/red_blue_detector.hpp"
#include "vg/detect/run_image.hpp"

namespace vg::detect {
namespace {

cv::Mat spots_frame() {
  cv::Mat img(240, 333, CV_8UC1);
  cv::RNG rng(5);
  rng.fill(img, cv::RNG::NORMAL, 12, 3);
  for (int k = 0; k < 60; ++k) {
    const cv::Point c(rng.uniform(0, img.cols * 16), rng.uniform(0, img.rows * 16));
    cv::circle(img, c, rng.uniform(16, 6 * 16), cv::Scalar(rng.uniform(80, 255)), cv::FILLED,
               cv::LINE_AA, 4);
  }
  cv::rectangle(img, cv::Rect(10, 100, 200, 3), cv::Scalar(200), cv::FILLED);  // a long run
  cv::GaussianBlur(img, img, cv::Size(3, 3), 0.8);
  return img;
}

std::vector<Target> detect_with(ScanIsa isa, bool red_blue, const cv::Mat& img, Refinement r,
                                const cv::Rect& roi) {
  EXPECT_TRUE(RunImage::set_default_isa(isa));
  DetectParams p;
  p.threshold = 40;
  p.refinement = r;
  std::vector<Target> out;
  if (red_blue) {
    RedBlueDetector det(p);
    const Detections d = det.detect(img, roi);
    out.assign(d.targets.begin(), d.targets.end());
  } else {
    BlobDetector det(p);
    const Detections d = det.detect(img, roi);
    out.assign(d.targets.begin(), d.targets.end());
  }
  return out;
}

TEST(DetectorIsas, EveryInstructionSetGivesTheSameTargets) {
  const ScanIsa saved = RunImage::default_isa();
  const cv::Mat img = spots_frame();
  int compared = 0;
  for (const bool red_blue : {false, true}) {
    for (const Refinement r : {Refinement::none, Refinement::binary, Refinement::weighted}) {
      for (const cv::Rect roi : {cv::Rect(0, 0, img.cols, img.rows), cv::Rect(50, 40, 31, 27)}) {
        const std::vector<Target> ref = detect_with(ScanIsa::portable, red_blue, img, r, roi);
        ASSERT_FALSE(ref.empty());
        for (const ScanIsa isa : {ScanIsa::sse2, ScanIsa::avx2, ScanIsa::avx512}) {
          if (!RunImage::supported(isa)) continue;
          const std::vector<Target> got = detect_with(isa, red_blue, img, r, roi);
          ASSERT_EQ(got.size(), ref.size()) << RunImage::name(isa);
          for (std::size_t k = 0; k < ref.size(); ++k) {
            EXPECT_EQ(got[k].centre.x, ref[k].centre.x) << RunImage::name(isa) << " " << k;
            EXPECT_EQ(got[k].centre.y, ref[k].centre.y) << RunImage::name(isa) << " " << k;
            EXPECT_EQ(got[k].area, ref[k].area);
            EXPECT_EQ(got[k].bbox, ref[k].bbox);
            EXPECT_EQ(got[k].peak, ref[k].peak);
          }
          ++compared;
        }
      }
    }
  }
  RunImage::set_default_isa(saved);
  EXPECT_GT(compared, 0);
}

}  // namespace
}  // namespace vg::detect
