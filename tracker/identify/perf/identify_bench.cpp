// Cost of identification (which blob is which LED) against one cv::getPerspectiveTransform
// (a single 4-point homography, measured in the same run): the identifier scores every convex
// quadrilateral of blobs in 4 corner assignments.
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>

#include "../test/projection.hpp"
#include "vg/identify/identifier.hpp"

namespace {

using namespace vg::identify;

std::vector<vg::detect::Target> scene_blobs(int distractors) {
  auto blobs = test::project(default_pattern(), test::rotation(20, -15, 70), {0.02, 0.01, 0.3});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 640), v(0, 480);
  for (int k = 0; k < distractors; ++k)
    blobs.push_back(vg::detect::Target{{u(rng), v(rng)}, 12, {}, 220});
  return blobs;
}

void BM_GetPerspectiveTransform(benchmark::State& state) {
  const std::vector<cv::Point2f> a{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<cv::Point2f> b{{210, 150}, {402, 171}, {380, 320}, {190, 290}};
  for (auto _ : state) benchmark::DoNotOptimize(cv::getPerspectiveTransform(a, b));
}
BENCHMARK(BM_GetPerspectiveTransform);

void BM_Identify(benchmark::State& state) {
  const Identifier id(default_pattern(), {}, CameraHint{{319.5, 239.5}, 300, 5000});
  const auto blobs = scene_blobs(static_cast<int>(state.range(0)));
  int ok = 0;
  for (auto _ : state) ok += id.identify(blobs).identified();
  state.counters["blobs"] = static_cast<double>(blobs.size());
  state.counters["identified_share"] =
      static_cast<double>(ok) / static_cast<double>(state.iterations());
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Identify)->Arg(0)->Arg(2)->Arg(6)->Unit(benchmark::kMicrosecond);

// The same frames with the labelling of the previous frame expected (tracking): one
// hypothesis scored instead of every quadrilateral.
void BM_IdentifyTracked(benchmark::State& state) {
  const Identifier id(default_pattern(), {}, CameraHint{{319.5, 239.5}, 300, 5000});
  const auto blobs = scene_blobs(static_cast<int>(state.range(0)));
  const Identification first = id.identify(blobs);
  int kept = 0;
  for (auto _ : state) kept += id.identify(blobs, first.blob_of_led).tracked;
  state.counters["blobs"] = static_cast<double>(blobs.size());
  state.counters["tracked_share"] =
      static_cast<double>(kept) / static_cast<double>(state.iterations());
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_IdentifyTracked)->Arg(0)->Arg(2)->Arg(6)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
