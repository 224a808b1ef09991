// Time per pose: homography (eq. 2.5.3 LU, normalised DLT), auto-calibrated pose, calibrated
// pose (our IPPE + LM refinement, OpenCV's IPPE + our LM, our homography decomposition + LM),
// against OpenCV's
// solvePnP(IPPE) alone and solvePnP(IPPE) + solvePnPRefineLM on the same frames, in the same
// run; prints each one's ratio to solvePnP(IPPE) at the end (CPU time: the machine is
// shared, wall time is not the solver's).
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/calib3d.hpp>

#include "synthetic_views.hpp"
#include "vg/pose6/autocal_pose_solver.hpp"
#include "vg/pose6/calibrated_pose_solver.hpp"
#include "vg/pose6/homography.hpp"
#include "vg/pose6/rotation.hpp"

namespace {

using namespace vg::pose6;

constexpr double kDeg = std::numbers::pi / 180.0;

// 64 noisy frames of the protocol at 30 cm, RX = RY = RZ = 20 deg, k1 = -0.2 lens.
struct Frames {
  testing::SyntheticCamera camera = testing::SyntheticCamera::thesis(-0.2);
  testing::SyntheticCamera perfect = testing::SyntheticCamera::thesis(0.0);
  std::vector<Correspondences> six, four, four_perfect;
  Frames() {
    std::mt19937 rng(1);
    const auto poses = testing::protocol_poses(camera, 0.3, 20);
    for (int i = 0; i < 64; ++i) {
      const auto& p = poses[static_cast<std::size_t>(i) % poses.size()];
      six.push_back(testing::pattern_view(camera, p.rotation, p.translation, 0.05, rng));
      four.push_back(testing::pattern_view(camera, p.rotation, p.translation, 0.05, rng, false));
      four_perfect.push_back(
          testing::pattern_view(perfect, p.rotation, p.translation, 0.05, rng, false));
    }
  }
};

const Frames& frames() {
  static const Frames f;
  return f;
}

void BM_HomographyLu4(benchmark::State& state) {
  const auto& f = frames();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& c = f.four[i++ % f.four.size()];
    auto h = homography_lu4(std::span<const Eigen::Vector2d, 4>(c.model.data(), 4),
                            std::span<const Eigen::Vector2d, 4>(c.image.data(), 4));
    benchmark::DoNotOptimize(h);
  }
}
BENCHMARK(BM_HomographyLu4);

void BM_HomographyDlt6(benchmark::State& state) {
  const auto& f = frames();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& c = f.six[i++ % f.six.size()];
    auto h = homography_dlt(c.model, c.image);
    benchmark::DoNotOptimize(h);
  }
}
BENCHMARK(BM_HomographyDlt6);

void BM_AutocalPose4(benchmark::State& state) {
  const auto& f = frames();
  AutocalPoseSolver solver(AutocalPoseSolver::options_for_image(640, 480));
  std::size_t i = 0;
  for (auto _ : state) {
    auto pose = solver.solve(f.four_perfect[i++ % f.four_perfect.size()]);
    benchmark::DoNotOptimize(pose);
  }
}
BENCHMARK(BM_AutocalPose4);

void calibrated(benchmark::State& state, PlanarInit init, Refinement refinement) {
  const auto& f = frames();
  CalibratedPoseSolver solver(f.camera.model(), {.init = init, .refinement = refinement});
  std::size_t i = 0;
  for (auto _ : state) {
    auto pose = solver.solve(f.six[i++ % f.six.size()]);
    if (!pose) state.SkipWithError(pose.error().c_str());
    benchmark::DoNotOptimize(pose);
  }
}
void BM_CalibratedIppeRefine6(benchmark::State& s) {
  calibrated(s, PlanarInit::Ippe, Refinement::Own);
}
void BM_CalibratedIppeOnly6(benchmark::State& s) {
  calibrated(s, PlanarInit::Ippe, Refinement::None);
}
void BM_CalibratedHomographyRefine6(benchmark::State& s) {
  calibrated(s, PlanarInit::Homography, Refinement::Own);
}
void BM_CalibratedIppeCvRefine6(benchmark::State& s) {
  calibrated(s, PlanarInit::Ippe, Refinement::OpenCv);
}
void BM_CalibratedCvIppeRefine6(benchmark::State& s) {
  calibrated(s, PlanarInit::OpenCvIppe, Refinement::Own);
}
BENCHMARK(BM_CalibratedIppeRefine6);
BENCHMARK(BM_CalibratedIppeCvRefine6);
BENCHMARK(BM_CalibratedCvIppeRefine6);
BENCHMARK(BM_CalibratedIppeOnly6);
BENCHMARK(BM_CalibratedHomographyRefine6);

struct CvFrames {
  std::vector<std::vector<cv::Point3d>> object;
  std::vector<std::vector<cv::Point2d>> image;
  CvFrames() {
    for (const auto& c : frames().six) {
      object.emplace_back();
      image.emplace_back();
      for (std::size_t k = 0; k < c.model.size(); ++k) {
        object.back().emplace_back(c.model[k].x(), c.model[k].y(), 0.0);
        image.back().emplace_back(c.image[k].x(), c.image[k].y());
      }
    }
  }
};

void opencv(benchmark::State& state, bool refine) {
  static const CvFrames cvf;
  const auto& cam = frames().camera;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % cvf.object.size();
    cv::Vec3d rvec, tvec;
    cv::solvePnP(cvf.object[k], cvf.image[k], cam.k, cam.dist, rvec, tvec, false,
                 cv::SOLVEPNP_IPPE);
    if (refine) cv::solvePnPRefineLM(cvf.object[k], cvf.image[k], cam.k, cam.dist, rvec, tvec);
    benchmark::DoNotOptimize(rvec);
    benchmark::DoNotOptimize(tvec);
  }
}
void BM_CvSolvePnPIppe6(benchmark::State& s) { opencv(s, false); }
void BM_CvSolvePnPIppeRefineLM6(benchmark::State& s) { opencv(s, true); }
BENCHMARK(BM_CvSolvePnPIppe6);
BENCHMARK(BM_CvSolvePnPIppeRefineLM6);

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& run : runs) {
      if (run.run_type == Run::RT_Iteration) {
        ns_[run.benchmark_name()] = run.GetAdjustedCPUTime();  // default unit: ns
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void print_ratios() const {
    const auto base = ns_.find("BM_CvSolvePnPIppe6");
    if (base == ns_.end()) return;
    std::printf(
        "\n| benchmark | CPU ns per pose | poses/s | time / cv::solvePnP(IPPE) |\n"
        "|---|---|---|---|\n");
    for (const auto& [name, ns] : ns_) {
      std::printf("| %s | %.0f | %.0f | %.2f |\n", name.c_str(), ns, 1e9 / ns, ns / base->second);
    }
  }

 private:
  std::map<std::string, double> ns_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_ratios();
  benchmark::Shutdown();
  return 0;
}
