// The bit-plane labelling (AVX-512 fast path) against the run labelling it stands in for: the
// same components with the same area, box, moments and peak, in the same order, on frames
// of every kind (spots of 1-30 px, rings and U shapes that need up-and-down passes, targets
// straddling 64-column words, long runs, noise, all-white), both connectivities, whole
// frames and search areas; and the detectors' targets the same with the fast path as with
// the portable scan (which never takes it). Skipped where the CPU lacks AVX-512.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "../src/bit_plane.hpp"
#include "../src/components.hpp"
#include "vg/detect/blob_detector.hpp"
#include "vg/detect/red_blue_detector.hpp"
#include "vg/detect/run_image.hpp"

namespace vg::detect {
namespace {

bool fast_path_here() { return RunImage::supported(ScanIsa::avx512); }

// Frame `kind` of a family: small LEDs, large discs, rings and U shapes, thin lines, noise.
cv::Mat frame(int kind, int seed) {
  cv::RNG rng(static_cast<std::uint64_t>(seed) * 7919 + static_cast<std::uint64_t>(kind));
  const int w = 64 + rng.uniform(0, 600);
  const int h = 16 + rng.uniform(0, 300);
  cv::Mat img(h, w, CV_8UC1);
  rng.fill(img, cv::RNG::NORMAL, 20, 4);
  const int shapes = 1 + rng.uniform(0, kind == 0 ? 200 : 40);
  for (int k = 0; k < shapes; ++k) {
    const cv::Point c(rng.uniform(-8, w + 8), rng.uniform(-8, h + 8));
    const cv::Scalar v(rng.uniform(60, 256));
    switch (kind) {
      case 0:  // LEDs
        cv::circle(img, c, rng.uniform(0, 5), v, cv::FILLED, cv::LINE_AA);
        break;
      case 1:  // large discs, some wider than a lane
        cv::circle(img, c, rng.uniform(3, 45), v, cv::FILLED);
        break;
      case 2:  // rings and U shapes (components that go down and back up)
        cv::circle(img, c, rng.uniform(3, 20), v, rng.uniform(1, 3));
        cv::ellipse(img, c, cv::Size(rng.uniform(3, 25), rng.uniform(3, 25)), 0, 0, 180, v, 2);
        break;
      case 3:  // thin lines: diagonal chains (8-connected only), long runs
        cv::line(img, c, c + cv::Point(rng.uniform(-80, 80), rng.uniform(-30, 30)), v, 1,
                 rng.uniform(0, 2) == 0 ? cv::LINE_8 : cv::LINE_4);
        break;
      default:  // salt noise: thousands of one-pixel targets
        for (int n = 0; n < 50; ++n)
          img.at<std::uint8_t>(rng.uniform(0, h), rng.uniform(0, w)) = 250;
        break;
    }
  }
  if (kind == 1 && seed % 5 == 0) img.setTo(255);  // all white
  return img;
}

struct Part {
  int area, x0, y0, x1, y1, peak;
  std::int64_t sum_x2, sum_y;
  bool operator==(const Part&) const = default;
};

std::vector<Part> by_runs(const cv::Mat& img, const cv::Rect& area, int threshold, int grow) {
  RunImage runs;
  runs.encode(img, area, threshold);
  detail::Components parts;
  parts.label(img, runs, grow);
  std::vector<Part> out;
  for (std::size_t c = 0; c < parts.size(); ++c) {
    if (!parts.is_root(c)) continue;
    const detail::Component& p = parts[c];
    out.push_back({p.area, p.x0, p.y0, p.x1, p.y1, p.peak.value(), p.sum_x2, p.sum_y});
  }
  return out;
}

TEST(BitPlane, SameComponentsAsTheRunLabelling) {
  if (!fast_path_here()) GTEST_SKIP() << "no AVX-512 on this CPU: the fast path is not used here";
  detail::BitPlane plane;
  int frames = 0, on_plane = 0, given_up = 0;
  std::size_t components = 0;
  for (int kind = 0; kind < 5; ++kind) {
    for (int seed = 0; seed < 60; ++seed) {
      const cv::Mat img = frame(kind, seed);
      for (const int grow : {0, 1}) {
        for (const int threshold : {40, 128, 254, 0}) {
          for (const cv::Rect area :
               {cv::Rect(0, 0, img.cols, img.rows), cv::Rect(3, 2, img.cols / 2, img.rows - 3),
                cv::Rect(img.cols / 3, img.rows / 4, 37, 29)}) {
            const cv::Rect a = area & cv::Rect(0, 0, img.cols, img.rows);
            if (a.empty()) continue;
            ++frames;
            const std::vector<Part> want = by_runs(img, a, threshold, grow);
            if (!plane.label(img, a, threshold, grow, false, ScanIsa::avx512)) {
              ++given_up;
              continue;
            }
            ++on_plane;
            std::vector<Part> got;
            for (const detail::PlaneComponent& p : plane.components()) {
              got.push_back({p.area, p.x0, p.y0, p.x1, p.y1, p.peak, p.sum_x2, p.sum_y});
            }
            components += got.size();
            ASSERT_EQ(got.size(), want.size())
                << "kind " << kind << " seed " << seed << " grow " << grow << " t " << threshold;
            for (std::size_t i = 0; i < got.size(); ++i) {
              ASSERT_TRUE(got[i] == want[i])
                  << "kind " << kind << " seed " << seed << " part " << i;
            }
          }
        }
      }
    }
  }
  // The fast path must be the usual one (threshold 0 makes nearly every pixel bright: a
  // quarter of the cases give up there alone), and must give up on some (all white, wide
  // discs, long lines).
  EXPECT_GT(on_plane, frames / 2) << on_plane << " of " << frames;
  EXPECT_GT(given_up, 0);
  EXPECT_GT(components, 100000u);
}

TEST(BitPlane, PlaneIsClearedAfterEveryFrame) {
  if (!fast_path_here()) GTEST_SKIP() << "no AVX-512 on this CPU: the fast path is not used here";
  // The plane must be all zero again after a frame it gave up on, or the next frame would
  // see its pixels: a white frame, then a dark one, must find nothing in the dark one.
  detail::BitPlane plane;
  cv::Mat white(120, 200, CV_8UC1, cv::Scalar(255));
  cv::Mat dark(120, 200, CV_8UC1, cv::Scalar(0));
  EXPECT_FALSE(plane.label(white, cv::Rect(0, 0, 200, 120), 100, 1, false, ScanIsa::avx512));
  ASSERT_TRUE(plane.label(dark, cv::Rect(0, 0, 200, 120), 100, 1, false, ScanIsa::avx512));
  EXPECT_TRUE(plane.components().empty());
  cv::circle(dark, {100, 60}, 4, cv::Scalar(200), cv::FILLED);
  ASSERT_TRUE(plane.label(dark, cv::Rect(0, 0, 200, 120), 100, 1, false, ScanIsa::avx512));
  EXPECT_EQ(plane.components().size(), 1u);
}

TEST(BitPlane, DetectorsGiveTheSameTargetsWithAndWithoutIt) {
  if (!fast_path_here()) GTEST_SKIP() << "no AVX-512 on this CPU: the fast path is not used here";
  const ScanIsa saved = RunImage::default_isa();
  int compared = 0;
  for (int kind = 0; kind < 5; ++kind) {
    for (int seed = 0; seed < 12; ++seed) {
      const cv::Mat img = frame(kind, seed);
      for (const Refinement r : {Refinement::none, Refinement::binary, Refinement::weighted}) {
        for (const bool red_blue : {false, true}) {
          DetectParams p;
          p.threshold = 50;
          p.refinement = r;
          p.min_area = seed % 3;
          p.max_targets = seed % 4 == 0 ? 5 : 1024;
          struct Result {
            std::vector<Target> targets;
            std::size_t found;
          };
          // The targets are copied out: they live in the detector, which goes with the call.
          const auto run = [&](ScanIsa isa) {
            EXPECT_TRUE(RunImage::set_default_isa(isa));
            std::unique_ptr<Detector> det;
            if (red_blue) {
              det = std::make_unique<RedBlueDetector>(p);
            } else {
              det = std::make_unique<BlobDetector>(p);
            }
            const Detections d = det->detect(img);
            return Result{{d.targets.begin(), d.targets.end()}, d.found};
          };
          const Result want = run(ScanIsa::portable);
          const Result got = run(ScanIsa::avx512);
          ASSERT_EQ(got.targets.size(), want.targets.size()) << kind << " " << seed;
          EXPECT_EQ(got.found, want.found);
          for (std::size_t i = 0; i < got.targets.size(); ++i) {
            EXPECT_EQ(got.targets[i].centre.x, want.targets[i].centre.x) << kind << " " << seed;
            EXPECT_EQ(got.targets[i].centre.y, want.targets[i].centre.y);
            EXPECT_EQ(got.targets[i].area, want.targets[i].area);
            EXPECT_EQ(got.targets[i].bbox, want.targets[i].bbox);
            EXPECT_EQ(got.targets[i].peak, want.targets[i].peak);
          }
          ++compared;
        }
      }
    }
  }
  RunImage::set_default_isa(saved);
  EXPECT_EQ(compared, 5 * 12 * 3 * 2);
}

}  // namespace
}  // namespace vg::detect
