// Algorithm-only update rate of each mode's device node (DeviceNode::track, outside a graph)
// (docs/design.md 7: "frames per second of the processor on one core"), on frames of the built-in
// synthetic camera, next to the blob detector alone on the same frames (the baseline, measured in
// the same run). Prints the rate against the thesis's Tables 4.1 / 5.1 / 6.1 (20 / 14 / 605 Hz,
// algorithm only).
#include <benchmark/benchmark.h>

#include <vector>

#include "device_node.hpp"
#include "vg/detect/blob_detector.hpp"
#include "vg/synth/synthetic_camera.hpp"

namespace {

using namespace vg;

std::vector<Frame> frames_of(const std::string& scene, int first, int count) {
  const synth::SyntheticCamera camera(synth::make_scene(scene));
  std::vector<Frame> frames;
  for (int i = first; i < first + count; ++i) {
    Frame f;
    f.image = camera.render(i).image;
    f.index = i;
    f.capture_ns = monotonic_now_ns();
    frames.push_back(f);
  }
  return frames;
}

void run_pipeline(benchmark::State& state, app::Mode mode, const std::string& scene,
                  double thesis_hz) {
  app::DeviceOptions d;
  d.mode = mode;
  d.device_id = app::to_string(mode);
  d.filter = filter::PoseFilterKind::None;  // the processing alone, as its figures were measured
  // Laser: 10 calibration frames first, then the cursor frames are what is measured.
  const int warm = mode == app::Mode::Laser ? 10 : 0;
  const auto frames = frames_of(scene, 0, warm + 30);
  auto node = app::make_device_node(d.device_id, d);
  for (int i = 0; i < warm; ++i) {
    device::Overlay o;
    node->track(frames[static_cast<std::size_t>(i)], o);
  }
  std::size_t k = static_cast<std::size_t>(warm);
  for (auto _ : state) {
    device::Overlay o;
    auto batch = node->track(frames[k], o);
    benchmark::DoNotOptimize(batch);
    if (++k == frames.size()) k = static_cast<std::size_t>(warm);
  }
  state.counters["rate_hz"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["thesis_hz"] = thesis_hz;
}

void run_detector(benchmark::State& state, const std::string& scene, int threshold) {
  const auto frames = frames_of(scene, 10, 30);
  detect::DetectParams p;
  p.threshold = threshold;
  detect::BlobDetector detector(p);
  std::size_t k = 0;
  for (auto _ : state) {
    auto found = detector.detect(frames[k].image);
    benchmark::DoNotOptimize(found);
    if (++k == frames.size()) k = 0;
  }
  state.counters["rate_hz"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(run_detector, mouse6d_detect_only, "mouse6d-lissajous", 25);
BENCHMARK_CAPTURE(run_pipeline, mouse6d, app::Mode::Mouse6d, "mouse6d-lissajous", 14.0);
BENCHMARK_CAPTURE(run_detector, mouse4d_detect_only, "mouse4d-grid", 25);
BENCHMARK_CAPTURE(run_pipeline, mouse4d, app::Mode::Mouse4d, "mouse4d-grid", 20.0);
BENCHMARK_CAPTURE(run_detector, laser_detect_only, "laser", 200);
BENCHMARK_CAPTURE(run_pipeline, laser, app::Mode::Laser, "laser", 605.0);

}  // namespace

BENCHMARK_MAIN();
