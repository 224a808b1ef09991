// Rendering cost of the synthetic camera, against a plain copy of a 640x480 frame measured in
// the same run (docs/design.md 3: about 5 us on this machine).
#include <cstring>
#include <vector>

#include <benchmark/benchmark.h>

#include "vg/synth/spot.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace {

using vg::synth::make_scene;
using vg::synth::SensorModel;
using vg::synth::SyntheticCamera;

void BM_Memcpy640x480(benchmark::State& state) {
  std::vector<unsigned char> a(640 * 480, 7), b(640 * 480);
  for (auto _ : state) {
    std::memcpy(b.data(), a.data(), a.size());
    benchmark::DoNotOptimize(b.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Memcpy640x480);

void render_scene(benchmark::State& state, const char* name, bool noise, int blur = 1) {
  auto scene = make_scene(name);
  if (!noise) scene.sensor = SensorModel::noise_free();
  scene.motion_blur_samples = blur;
  const SyntheticCamera cam(scene);
  std::int64_t frame = 0;
  for (auto _ : state) {
    auto f = cam.render(frame++ % 60);
    benchmark::DoNotOptimize(f.image.data);
  }
}

void BM_Mouse6dNoiseFree(benchmark::State& s) { render_scene(s, "mouse6d-lissajous", false); }
void BM_Mouse6dNoisy(benchmark::State& s) { render_scene(s, "mouse6d-lissajous", true); }
void BM_Mouse6dNoisyBlur4(benchmark::State& s) { render_scene(s, "mouse6d-lissajous", true, 4); }
void BM_Mouse4dNoisy(benchmark::State& s) { render_scene(s, "mouse4d-grid", true); }
void BM_LaserNoisy(benchmark::State& s) { render_scene(s, "laser", true); }
void BM_LaserNoiseFree(benchmark::State& s) { render_scene(s, "laser", false); }
BENCHMARK(BM_Mouse6dNoiseFree)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Mouse6dNoisy)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Mouse6dNoisyBlur4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Mouse4dNoisy)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LaserNoisy)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LaserNoiseFree)->Unit(benchmark::kMicrosecond);

void BM_OneSpot(benchmark::State& state) {
  const double d = static_cast<double>(state.range(0));
  const std::vector<vg::synth::Spot> spots{{100.3, 80.6, d, 200.0, 0.02}};
  for (auto _ : state) {
    auto img = vg::synth::render_spots(200, 160, spots, SensorModel::noise_free());
    benchmark::DoNotOptimize(img.image.data);
  }
}
BENCHMARK(BM_OneSpot)->Arg(3)->Arg(8)->Arg(20)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
