#include "vg/detect/run_image.hpp"

#include <string>

#include <gtest/gtest.h>

#include "draw.hpp"

namespace vg::detect {
namespace {

using testing::blank;
using testing::box;

TEST(RunImage, FindsRunsAcrossBlockBoundariesAndRowEnds) {
  cv::Mat img = blank(200, 3);
  img.at<std::uint8_t>(0, 0) = 255;    // first pixel
  img.at<std::uint8_t>(0, 199) = 255;  // last pixel (tail block)
  box(img, 60, 1, 10, 1);              // crosses the 64-pixel block boundary
  box(img, 0, 2, 200, 1);              // the whole row
  RunImage runs;
  runs.encode(img, cv::Rect(0, 0, 200, 3), 100);
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[0].x0, 0);
  EXPECT_EQ(runs[0].x1, 0);
  EXPECT_EQ(runs[1].x0, 199);
  EXPECT_EQ(runs[1].x1, 199);
  EXPECT_EQ(runs[2].x0, 60);
  EXPECT_EQ(runs[2].x1, 69);
  EXPECT_EQ(runs[2].y, 1);
  EXPECT_EQ(runs[3].x0, 0);
  EXPECT_EQ(runs[3].x1, 199);
  EXPECT_EQ(runs.row_begin(1), 2);
  EXPECT_EQ(runs.find(1, 65), 2);
  EXPECT_EQ(runs.find(1, 70), -1);
  EXPECT_EQ(runs.find(5, 0), -1);
}

// Every row scan this CPU has (portable, SSE2, AVX2, AVX-512BW), on uniform noise (runs
// everywhere) and on sparse bright pixels (long dark stretches skipped in blocks).
class RunImageIsa : public ::testing::TestWithParam<ScanIsa> {};

TEST_P(RunImageIsa, MatchesAPlainPixelLoop) {
  if (!RunImage::supported(GetParam())) {
    GTEST_SKIP() << RunImage::name(GetParam()) << " not supported by this CPU or build";
  }
  cv::Mat noise(37, 301, CV_8UC1);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::Mat sparse(40, 700, CV_8UC1, cv::Scalar(5));
  for (int k = 0; k < 300; ++k) {
    sparse.at<std::uint8_t>(rng.uniform(0, sparse.rows), rng.uniform(0, sparse.cols)) = 250;
  }
  box(sparse, 100, 10, 400, 3, 240);  // whole bright blocks inside a run
  box(sparse, 0, 20, 700, 1, 240);    // a whole row
  for (const cv::Mat& img : {noise, sparse}) {
    // A wide area (full blocks and a copied tail) and a narrow window (read in place).
    for (const cv::Rect area :
         {cv::Rect(3, 2, 290, 33), cv::Rect(40, 5, 23, 20), cv::Rect(0, 0, img.cols, img.rows)}) {
      for (const int t : {0, 100, 128, 200, 254}) {
        RunImage runs;
        ASSERT_TRUE(runs.set_isa(GetParam()));
        runs.encode(img, area, t);
        std::size_t k = 0;
        for (int y = area.y; y < area.y + area.height; ++y) {
          for (int x = area.x; x < area.x + area.width;) {
            if (img.at<std::uint8_t>(y, x) <= t) {
              ++x;
              continue;
            }
            const int x0 = x;
            while (x < area.x + area.width && img.at<std::uint8_t>(y, x) > t) ++x;
            ASSERT_LT(k, runs.size());
            EXPECT_EQ(runs[k].x0, x0);
            EXPECT_EQ(runs[k].x1, x - 1);
            EXPECT_EQ(runs[k].y, y);
            ++k;
          }
        }
        EXPECT_EQ(k, runs.size()) << "threshold " << t;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllScans, RunImageIsa,
                         ::testing::Values(ScanIsa::portable, ScanIsa::sse2, ScanIsa::avx2,
                                           ScanIsa::avx512),
                         [](const ::testing::TestParamInfo<ScanIsa>& p) {
                           return std::string(RunImage::name(p.param));
                         });

TEST(RunImage, BestIsaIsSupportedAndDefault) {
  EXPECT_TRUE(RunImage::supported(RunImage::best_isa()));
  RunImage runs;
  EXPECT_EQ(runs.isa(), RunImage::default_isa());
  EXPECT_TRUE(runs.set_isa(ScanIsa::portable));
  EXPECT_EQ(runs.isa(), ScanIsa::portable);
}

// find_overlap / find against a linear search of the row, on rows of 0 to ~60 runs.
TEST(RunImage, FindOverlapIsTheFirstOverlappingRunOfTheRow) {
  cv::Mat img(40, 250, CV_8UC1);
  cv::RNG rng(3);
  rng.fill(img, cv::RNG::UNIFORM, 0, 256);
  for (int y = 0; y < img.rows; y += 7) img.row(y).setTo(0);  // rows without runs
  RunImage runs;
  runs.encode(img, cv::Rect(0, 0, img.cols, img.rows), 150);
  for (int k = 0; k < 5000; ++k) {
    const int y = rng.uniform(-1, img.rows + 1);
    const int x0 = rng.uniform(-3, img.cols + 3);
    const int x1 = x0 + rng.uniform(0, 9);
    int want = -1;
    if (y >= 0 && y < img.rows) {
      for (int r = runs.row_begin(y); r < runs.row_begin(y + 1); ++r) {
        if (runs[static_cast<std::size_t>(r)].x1 >= x0 &&
            runs[static_cast<std::size_t>(r)].x0 <= x1) {
          want = r;
          break;
        }
      }
    }
    ASSERT_EQ(runs.find_overlap(y, x0, x1), want) << y << " " << x0 << ".." << x1;
    if (want >= 0 && x0 == x1) {
      EXPECT_EQ(runs.find(y, x0), want);
    }
  }
}

// VG_DETECT_ISA: a name this CPU has is used silently; an unknown or unsupported one falls
// back to the best ISA and says why (the message goes to stderr once at start-up).
TEST(RunImage, IsaSettingUsesTheNamedIsaOrSaysWhyNot) {
  std::string why = "stale";
  EXPECT_EQ(RunImage::isa_from_setting("sse2", &why),
            RunImage::supported(ScanIsa::sse2) ? ScanIsa::sse2 : RunImage::best_isa());
  if (RunImage::supported(ScanIsa::sse2)) {
    EXPECT_TRUE(why.empty()) << why;
  }
  EXPECT_EQ(RunImage::isa_from_setting("portable", &why), ScanIsa::portable);
  EXPECT_TRUE(why.empty()) << why;

  const std::string best(RunImage::name(RunImage::best_isa()));
  EXPECT_EQ(RunImage::isa_from_setting("avx9000", &why), RunImage::best_isa());
  EXPECT_NE(why.find("VG_DETECT_ISA=avx9000: unknown"), std::string::npos) << why;
  EXPECT_NE(why.find("using " + best), std::string::npos) << why;
  EXPECT_EQ(RunImage::isa_from_setting("", &why), RunImage::best_isa());
  EXPECT_NE(why.find("unknown"), std::string::npos) << why;
  EXPECT_EQ(RunImage::isa_from_setting("best", &why), RunImage::best_isa());  // not a setting
  EXPECT_NE(why.find("unknown"), std::string::npos) << why;

  for (const ScanIsa isa : {ScanIsa::avx2, ScanIsa::avx512}) {
    if (RunImage::supported(isa)) continue;
    EXPECT_EQ(RunImage::isa_from_setting(RunImage::name(isa), &why), RunImage::best_isa());
    EXPECT_NE(why.find("not supported"), std::string::npos) << why;
  }
}

TEST(RunImage, GrowsItsBufferForAFrameFullOfRuns) {
  cv::Mat img = blank(64, 300);
  for (int y = 0; y < img.rows; ++y) {
    for (int x = y % 2; x < img.cols; x += 2) img.at<std::uint8_t>(y, x) = 200;
  }
  RunImage runs;
  runs.encode(img, cv::Rect(0, 0, img.cols, img.rows), 100);
  EXPECT_EQ(runs.size(), 32u * 300u);
  EXPECT_EQ(runs.row_begin(299), 32 * 299);
  EXPECT_EQ(runs[32 * 299 + 31].x0, 63);
}

TEST(RunImage, ThresholdsOutsideTheByteRange) {
  cv::Mat img = blank(10, 4, 255);
  RunImage runs;
  runs.encode(img, cv::Rect(0, 0, 10, 4), 255);
  EXPECT_EQ(runs.size(), 0u);
  runs.encode(img, cv::Rect(0, 0, 10, 4), -1);
  EXPECT_EQ(runs.size(), 4u);
  // A narrow, tall area: one run per row, more rows than a row's worth of runs (fuzz case).
  const cv::Mat tall = blank(1, 40, 0);
  RunImage narrow;
  narrow.encode(tall, cv::Rect(0, 0, 1, 40), -1);
  ASSERT_EQ(narrow.size(), 40u);
  EXPECT_EQ(narrow[39].y, 39);
}

}  // namespace
}  // namespace vg::detect
