// Centroid accuracy against the synthetic camera's ground truth (docs/detect.md, Accuracy): spots
// 3-8 px wide, read noise sigma 2 DN, centres spread over the sub-pixel offsets of a 8 x 8 grid.
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "vg/detect/blob_detector.hpp"
#include "vg/detect/preprocess.hpp"
#include "vg/detect/red_blue_detector.hpp"
#include "vg/synth/spot.hpp"

namespace vg::detect {
namespace {

constexpr int kSteps = 8;  // sub-pixel offsets per axis
constexpr int kSpacing = 24;

struct Errors {
  std::vector<double> dx, dy;
  std::vector<int> fx, fy;  // offset bin of each sample
  int missed{0};
  int extra{0};

  [[nodiscard]] double rms() const {
    double s = 0.0;
    for (std::size_t i = 0; i < dx.size(); ++i) s += dx[i] * dx[i] + dy[i] * dy[i];
    return dx.empty() ? 0.0 : std::sqrt(s / static_cast<double>(dx.size()));
  }
  // Mean x (y) error of the samples whose x (y) offset falls in each bin: flat (near 0) when
  // the centre has no pull towards pixel centres.
  [[nodiscard]] double worst_bias() const {
    std::array<double, kSteps> sx{}, sy{};
    std::array<int, kSteps> nx{}, ny{};
    for (std::size_t i = 0; i < dx.size(); ++i) {
      sx[static_cast<std::size_t>(fx[i])] += dx[i];
      ++nx[static_cast<std::size_t>(fx[i])];
      sy[static_cast<std::size_t>(fy[i])] += dy[i];
      ++ny[static_cast<std::size_t>(fy[i])];
    }
    double worst = 0.0;
    for (int b = 0; b < kSteps; ++b) {
      const auto k = static_cast<std::size_t>(b);
      if (nx[k] > 0) worst = std::max(worst, std::abs(sx[k] / nx[k]));
      if (ny[k] > 0) worst = std::max(worst, std::abs(sy[k] / ny[k]));
    }
    return worst;
  }
};

synth::SensorModel read_noise_only() {
  synth::SensorModel s;
  s.read_noise_dn = 2.0;
  s.electrons_per_dn = 0.0;  // read noise alone, as the goal states it
  return s;
}

// All kSteps x kSteps offsets of one diameter in one frame, one spot per cell.
Errors measure(Detector& det, double diameter, std::uint64_t seed, int repeats) {
  Errors e;
  const int w = kSteps * kSpacing;
  for (int rep = 0; rep < repeats; ++rep) {
    std::vector<synth::Spot> spots;
    for (int j = 0; j < kSteps; ++j) {
      for (int i = 0; i < kSteps; ++i) {
        synth::Spot s;
        s.u = kSpacing / 2.0 + i * kSpacing + (i + 0.5) / kSteps;
        s.v = kSpacing / 2.0 + j * kSpacing + (j + 0.5) / kSteps;
        s.diameter_px = diameter;
        s.peak_dn = 200.0;
        spots.push_back(s);
      }
    }
    const auto frame =
        synth::render_spots(w, w, spots, read_noise_only(), seed + static_cast<std::uint64_t>(rep));
    DetectParams p = det.params();
    p.threshold = background_sigma_threshold(frame.image, 8.0);
    det.set_params(p);
    const Detections d = det.detect(frame.image);
    std::vector<bool> used(d.targets.size(), false);
    for (std::size_t k = 0; k < spots.size(); ++k) {
      const auto& truth = frame.truth[k];
      int best = -1;
      double best_d = 2.0;  // a match is within 2 px
      for (std::size_t t = 0; t < d.targets.size(); ++t) {
        const double dist =
            std::hypot(d.targets[t].centre.x - truth.u, d.targets[t].centre.y - truth.v);
        if (dist < best_d) {
          best_d = dist;
          best = static_cast<int>(t);
        }
      }
      if (best < 0) {
        ++e.missed;
        continue;
      }
      used[static_cast<std::size_t>(best)] = true;
      const Target& t = d.targets[static_cast<std::size_t>(best)];
      e.dx.push_back(t.centre.x - truth.u);
      e.dy.push_back(t.centre.y - truth.v);
      e.fx.push_back(static_cast<int>(k % kSteps));
      e.fy.push_back(static_cast<int>(k / kSteps));
    }
    for (const bool u : used) e.extra += u ? 0 : 1;
  }
  return e;
}

class Accuracy : public ::testing::TestWithParam<int> {
 protected:
  std::unique_ptr<Detector> make(Refinement r) const {
    DetectParams p;
    p.refinement = r;
    p.min_area = 2;
    if (GetParam() == 0) return std::make_unique<BlobDetector>(p);
    return std::make_unique<RedBlueDetector>(p);
  }
};

TEST_P(Accuracy, WeightedCentroidWithin005PxForSpots3To8PxWide) {
  auto det = make(Refinement::weighted);
  for (const double diameter : {3.0, 4.0, 5.0, 6.0, 8.0}) {
    const Errors e = measure(*det, diameter, 100 + static_cast<std::uint64_t>(diameter), 8);
    std::printf(
        "%-8s diameter %.0f px: rms %.4f px, worst offset-bin bias %.4f px, %d missed, %d extra\n",
        std::string(det->name()).c_str(), diameter, e.rms(), e.worst_bias(), e.missed, e.extra);
    EXPECT_EQ(e.missed, 0) << diameter;
    EXPECT_EQ(e.extra, 0) << diameter;
    EXPECT_LE(e.rms(), 0.05) << diameter;
    EXPECT_LE(e.worst_bias(), 0.02) << diameter;
  }
}

TEST_P(Accuracy, UnrefinedCentresAreCoarserAsTheThesisSays) {
  auto det = make(Refinement::none);
  for (const double diameter : {3.0, 5.0, 8.0}) {
    const Errors e = measure(*det, diameter, 200, 1);
    std::printf("%-8s unrefined, diameter %.0f px: rms %.4f px, worst bias %.4f px\n",
                std::string(det->name()).c_str(), diameter, e.rms(), e.worst_bias());
    EXPECT_EQ(e.missed, 0);
    EXPECT_LE(e.rms(), 0.5);
  }
}

INSTANTIATE_TEST_SUITE_P(Detectors, Accuracy, ::testing::Values(0, 1),
                         [](const ::testing::TestParamInfo<int>& p) {
                           return p.param == 0 ? "blob" : "red_blue";
                         });

}  // namespace
}  // namespace vg::detect
