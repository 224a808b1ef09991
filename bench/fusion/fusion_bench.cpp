// CPU time of one fused pose (vg::fusion::Fuser::add: the time alignment, the start from the
// best single view, the multi-view Levenberg-Marquardt) with N cameras at 60 Hz each, staggered
// by 1/(60 N) s, on a device moving 0.36 m/s and turning 1 rad/s, points with 0.05 px noise;
// the observations are made before timing. Counters: CPU us per fused pose, and the percent of
// one core fusing every observation of N cameras at 60 Hz (N x 60 fused poses a second).
//   build/bench/fusion/vg_fusion_bench [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>

#include <ctime>
#include <vector>

#include "fusion_scene.hpp"

namespace {

using namespace vg::fusion;

const Eigen::Vector3d kCentre(0, 0, 0.7);

std::vector<RigCamera> rig(int n) {
  std::vector<RigCamera> out;
  for (int k = 0; k < n; ++k)
    out.push_back({"cam" + std::to_string(k),
                   test::camera_around(kCentre, 0.7, n == 1 ? 0 : -40.0 + 80.0 * k / (n - 1))});
  return out;
}

RigidPose moving(std::int64_t t) {
  const double s = static_cast<double>(t) * 1e-9;
  return test::pose(10, -15, s * 57.29577951308232,
                    kCentre + Eigen::Vector3d(0.05 * std::sin(3 * s), 0.05 * std::sin(2 * s), 0));
}

// This thread's CPU time, us (the pauses between passes included: one in 600 N fuses).
double cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

void BM_Fuse(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::vector<RigCamera> cams = rig(n);
  std::mt19937 rng(1);
  const std::int64_t period = 16'666'667;
  std::vector<Observation> obs;
  for (int i = 0; i < 600; ++i)
    for (int k = 0; k < n; ++k) {
      const std::int64_t t = i * period + k * period / n;
      obs.push_back(test::observe(cams[static_cast<std::size_t>(k)].id, t,
                                  cams[static_cast<std::size_t>(k)].world_from_camera, moving(t),
                                  0.05, rng));
    }
  std::int64_t used = 0, fused = 0;
  Fuser fuser(cams);
  std::size_t next = 0;
  FusedPose out;
  const double start_us = cpu_us();
  for (auto _ : state) {
    if (next == obs.size()) {  // a new pass: later stamps, the same motion
      state.PauseTiming();
      fuser = Fuser(cams);
      next = 0;
      state.ResumeTiming();
    }
    fuser.add(obs[next++], out);
    benchmark::DoNotOptimize(out.world_from_device.translation.data());
    used += static_cast<std::int64_t>(out.cameras.size());
    ++fused;
  }
  const double us = cpu_us() - start_us;
  state.counters["us_per_fuse"] = us / static_cast<double>(fused);
  state.counters["cameras_per_fuse"] = static_cast<double>(used) / static_cast<double>(fused);
  // Percent of one core fusing N x 60 observations a second.
  state.counters["core_percent_at_60Hz_each"] = us / static_cast<double>(fused) * 60.0 * n / 1e4;
}
BENCHMARK(BM_Fuse)->Arg(1)->Arg(2)->Arg(3)->Arg(4)->ArgName("cameras");

}  // namespace

BENCHMARK_MAIN();
