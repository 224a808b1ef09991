// Real camera images (Zhang's calibration target, ../shared/data/zhang): the 64 black squares,
// inverted, are 64 bright targets. Their true centres are the intersections of the diagonals
// of the measured corners in dataN.txt.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "vg/detect/blob_detector.hpp"
#include "vg/detect/preprocess.hpp"
#include "vg/detect/red_blue_detector.hpp"

namespace vg::detect {
namespace {

std::string zhang_dir() {
  const char* shared = std::getenv("VG_SHARED_DIR");
  if (shared == nullptr) return {};
  return std::string(shared) + "/data/zhang";
}

cv::Point2d cross(cv::Point2d a, cv::Point2d b, cv::Point2d c, cv::Point2d d) {
  // Intersection of lines a-c and b-d (the diagonals of the quadrilateral abcd).
  const cv::Point2d r = c - a;
  const cv::Point2d s = d - b;
  const double t = ((b - a).x * s.y - (b - a).y * s.x) / (r.x * s.y - r.y * s.x);
  return a + t * r;
}

std::vector<cv::Point2d> square_centres(const std::string& path) {
  std::ifstream in(path);
  std::vector<cv::Point2d> centres;
  std::array<double, 8> v{};
  while (in >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5] >> v[6] >> v[7]) {
    centres.push_back(cross({v[0], v[1]}, {v[2], v[3]}, {v[4], v[5]}, {v[6], v[7]}));
  }
  return centres;
}

struct Score {
  double rms{0.0};
  double worst{0.0};
  int missed{0};
  int false_targets{0};
};

Score compare(const Detections& d, const std::vector<cv::Point2d>& truth) {
  Score s;
  std::vector<bool> used(d.targets.size(), false);
  double sum = 0.0;
  int matched = 0;
  for (const auto& c : truth) {
    int best = -1;
    double best_d = 5.0;  // squares are ~30 px wide on a ~55 px pitch
    for (std::size_t t = 0; t < d.targets.size(); ++t) {
      const double dist = std::hypot(d.targets[t].centre.x - c.x, d.targets[t].centre.y - c.y);
      if (dist < best_d) {
        best_d = dist;
        best = static_cast<int>(t);
      }
    }
    if (best < 0) {
      ++s.missed;
      continue;
    }
    used[static_cast<std::size_t>(best)] = true;
    sum += best_d * best_d;
    s.worst = std::max(s.worst, best_d);
    ++matched;
  }
  for (const bool u : used) s.false_targets += u ? 0 : 1;
  s.rms = matched > 0 ? std::sqrt(sum / matched) : 0.0;
  return s;
}

// What a user sets for this target: squares of 0.5 in seen at 20-40 px, the Otsu level of
// the inverted image, nothing touching the image border (the dark surroundings), and the
// binary centroid: the squares are large and flat, and their uneven lighting would pull an
// intensity-weighted centre (measured: 0.2-0.32 px rms weighted against 0.16-0.23 binary).
DetectParams square_params(const cv::Mat& inverted) {
  DetectParams p;
  p.threshold = otsu_threshold(inverted);
  p.min_area = 200;
  p.max_area = 4000;
  p.reject_border = true;
  p.refinement = Refinement::binary;
  return p;
}

class Zhang : public ::testing::TestWithParam<int> {};

TEST_P(Zhang, FindsAll64SquaresWithin03PxRms) {
  const std::string dir = zhang_dir();
  if (dir.empty() || !std::ifstream(dir + "/data1.txt")) {
    GTEST_SKIP() << "Zhang's data not found (VG_SHARED_DIR unset or ../shared/data/zhang "
                    "absent): real-image detection test skipped";
  }
  for (int n = 1; n <= 5; ++n) {
    const cv::Mat grey =
        cv::imread(dir + "/CalibIm" + std::to_string(n) + ".png", cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(grey.empty()) << "cannot read CalibIm" << n << ".png";
    const auto truth = square_centres(dir + "/data" + std::to_string(n) + ".txt");
    ASSERT_EQ(truth.size(), 64u);
    cv::Mat inverted;
    invert(grey, inverted);
    std::unique_ptr<Detector> det;
    if (GetParam() == 0) {
      det = std::make_unique<BlobDetector>(square_params(inverted));
    } else {
      det = std::make_unique<RedBlueDetector>(square_params(inverted));
    }
    const Detections d = det->detect(inverted);
    ASSERT_TRUE(d.ok());
    const Score s = compare(d, truth);
    std::printf(
        "%-8s CalibIm%d: threshold %d, %zu targets, rms %.3f px, worst %.3f px, %d missed, %d "
        "false\n",
        std::string(det->name()).c_str(), n, det->params().threshold, d.targets.size(), s.rms,
        s.worst, s.missed, s.false_targets);
    EXPECT_EQ(s.missed, 0) << "CalibIm" << n;
    EXPECT_EQ(s.false_targets, 0) << "CalibIm" << n;
    EXPECT_LE(s.rms, 0.3) << "CalibIm" << n;
  }
}

INSTANTIATE_TEST_SUITE_P(Detectors, Zhang, ::testing::Values(0, 1),
                         [](const ::testing::TestParamInfo<int>& p) {
                           return p.param == 0 ? "blob" : "red_blue";
                         });

}  // namespace
}  // namespace vg::detect
