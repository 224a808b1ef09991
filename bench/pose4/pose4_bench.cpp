// Algorithm-only rate of the 4-DOF mouse (goal: at least 40,000 frames/s on one core;
// thesis Table 4.1: 20 Hz). Frames of a hand moving at 1 m are rendered by vg::synth before
// timing; each iteration processes one frame: detection (full frame or ROI windows), windowed
// centroids, pose. The baseline measured in the same run is a plain copy of a 640x480 frame.
// Counters: frames_per_s, and x_target = frames_per_s / 40,000.
#include <cstring>
#include <vector>

#include <benchmark/benchmark.h>

#include "vg/camera/camera_model.hpp"
#include "vg/pose4/pinhole_model.hpp"
#include "vg/pose4/thesis_model.hpp"
#include "vg/protocol/mouse4d_protocol.hpp"

namespace {

using namespace vg;

constexpr double kTarget = 40000;

const std::vector<cv::Mat>& frames() {
  static const std::vector<cv::Mat> f = [] {
    protocol::Mouse4dSetup s;
    synth::LissajousSpec path;
    path.centre = synth::Pose::from_euler(0, 0, 0, {0, 0, 1.0});
    path.amplitude_m = {0.15, 0.1, 0.1};
    path.angle_amplitude_deg = {0.0, 0.0, 40.0};
    const synth::SyntheticCamera cam(
        protocol::mouse4d_scene(s, synth::lissajous_motion(path, 240)));
    std::vector<cv::Mat> v;
    for (int k = 0; k < 240; ++k) v.push_back(cam.render(k).image);
    return v;
  }();
  return f;
}

void report(benchmark::State& state) {
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["x_target"] = benchmark::Counter(static_cast<double>(state.iterations()) / kTarget,
                                                  benchmark::Counter::kIsRate);
}

void BM_Memcpy640x480(benchmark::State& state) {
  std::vector<unsigned char> a(640 * 480, 7), b(640 * 480);
  for (auto _ : state) {
    std::memcpy(b.data(), a.data(), a.size());
    benchmark::DoNotOptimize(b.data());
    benchmark::ClobberMemory();
  }
  report(state);
}
BENCHMARK(BM_Memcpy640x480);

void process(benchmark::State& state, protocol::Pose4ModelKind model, bool roi) {
  protocol::Mouse4dSetup s;
  s.model = model;
  s.processing.roi_tracking = roi;
  device::Mouse4dProcessor p(protocol::make_model(s), s.processing);
  const auto& f = frames();
  std::size_t k = 0;
  int lost = 0;
  for (auto _ : state) {
    // The motion is continuous over the 240 frames; the jump back to frame 0 costs one
    // acquisition per 240 frames.
    const auto r = p.process(f[k]);
    lost += !r.tracking();
    k = (k + 1) % f.size();
  }
  report(state);
  state.counters["lost"] = lost;
  state.counters["full_search_share"] =
      static_cast<double>(p.full_searches()) / static_cast<double>(state.iterations());
}

void BM_CalibratedFullFrame(benchmark::State& s) {
  process(s, protocol::Pose4ModelKind::Calibrated, false);
}
void BM_CalibratedRoi(benchmark::State& s) {
  process(s, protocol::Pose4ModelKind::Calibrated, true);
}
void BM_ThesisFullFrame(benchmark::State& s) {
  process(s, protocol::Pose4ModelKind::Thesis, false);
}
void BM_ThesisRoi(benchmark::State& s) { process(s, protocol::Pose4ModelKind::Thesis, true); }
BENCHMARK(BM_CalibratedFullFrame)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CalibratedRoi)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ThesisFullFrame)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ThesisRoi)->Unit(benchmark::kMicrosecond);

// The pose alone, from two spot centres (no image work).
void BM_PinholeSolveDistorted(benchmark::State& state) {
  const pose4::PinholeModel m(camera::from_fov(640, 480, 0.6457718232379019, {-0.2, 0, 0, 0, 0}),
                              0.1);
  double u = 300;
  for (auto _ : state) {
    auto p = m.solve({u, 240}, {u + 95.6, 250});
    benchmark::DoNotOptimize(p);
    u = u > 400 ? 300 : u + 0.37;
  }
  report(state);
}
void BM_ThesisSolve(benchmark::State& state) {
  const pose4::ThesisModel m(640, 480, 0.6457718232379019, 0.1);
  double u = 300;
  for (auto _ : state) {
    auto p = m.solve({u, 240}, {u + 95.6, 250});
    benchmark::DoNotOptimize(p);
    u = u > 400 ? 300 : u + 0.37;
  }
  report(state);
}
BENCHMARK(BM_PinholeSolveDistorted);
BENCHMARK(BM_ThesisSolve);

}  // namespace

BENCHMARK_MAIN();
