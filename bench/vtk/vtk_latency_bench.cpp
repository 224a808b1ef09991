// The plugin's latency and input cost, measured in one run (numbers printed, not asserted):
//  1. render alone: vtkRenderWindow::Render of the lab bench, off screen;
//  2. end to end: a 6-DOF pose published over DDS (loopback) -> seen by the plugin's listener
//     -> drained and applied to the grabbed object -> rendered, per sample;
//  3. input at 1 kHz: a publisher thread sends 1000 poses/s while the render loop runs; the
//     render thread's input handling (drain + apply) per frame, and the listener's cost per
//     sample (push into the latest-value slot).
// Usage (needs an X server): bench/vtk/run.sh, or
//   CYCLONEDDS_URI=file://.../config/cyclonedds-loopback.xml xvfb-run -a vg_vtk_latency_bench
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>
#include <vector>

#include <vtkActor.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include "vg/dds/participant.hpp"
#include "vg/dds/sample_publisher.hpp"
#include "vg/scene/scene_loader.hpp"
#include "vg/vtk/vgInteractorStyleTracker.h"
#include "vg/vtk/vgSceneView.h"
#include "vg/vtk/vgStatusOverlay.h"
#include "vg/vtk/vgTrackerInputSource.h"

namespace {

using Clock = std::chrono::steady_clock;

double Us(Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); }

struct Stats {
  double median, p99;
};
Stats Summarise(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v[std::min(v.size() - 1, v.size() * 99 / 100)]};
}

vg::record::Pose6Sample Pose(std::int64_t frame, double x) {
  vg::record::Pose6Sample s;
  s.header.device = "mouse6d";
  s.header.frame = frame;
  s.header.capture_ns = frame * 1'000'000;
  s.state = vg::record::TrackingState::Tracking;
  s.position_m = std::array<double, 3>{x, 0.06, 0.65};
  s.quaternion_wxyz = std::array<double, 4>{1, 0, 0, 0};
  s.euler_deg = std::array<double, 3>{0, 0, 0};
  s.leds = 5;
  s.reproj_px = 0.1;
  return s;
}

// The plugin under test: the lab bench scene, off screen, the tracker style listening.
struct Rig {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vgSceneView> view;
  vtkNew<vgInteractorStyleTracker> style;

  explicit Rig(const vg::scene::Scene& scene) {
    window->SetOffScreenRendering(1);
    window->SetSize(640, 480);
    window->AddRenderer(renderer);
    interactor->SetRenderWindow(window);
    view->Build(scene, renderer);
    style->SetInteraction(scene.interaction);
    style->SetSceneView(view);
    interactor->SetInteractorStyle(style);
  }
};

std::vector<double> TimeRenders(Rig& rig, int frames) {
  std::vector<double> render;
  for (int i = 0; i < frames; ++i) {
    const auto t0 = Clock::now();
    rig.window->Render();
    render.push_back(Us(Clock::now() - t0));
  }
  return render;
}

// Render of a changed scene without any input: the cube moved and the overlay text changed, as
// after every applied sample (the fair baseline for the end-to-end figure).
std::vector<double> TimeChangedRenders(Rig& rig, int frames) {
  std::vector<double> render;
  vtkActor* cube = rig.view->FindActor("red-cube");
  const double x0 = cube->GetUserMatrix()->GetElement(0, 3);
  for (int i = 0; i < frames; ++i) {
    const auto t0 = Clock::now();
    cube->GetUserMatrix()->SetElement(0, 3, x0 + 0.0005 * (i % 100));
    cube->Modified();
    rig.style->GetStatusOverlay()->SetText("frame " + std::to_string(i));
    rig.window->Render();
    render.push_back(Us(Clock::now() - t0));
  }
  cube->GetUserMatrix()->SetElement(0, 3, x0);
  cube->Modified();
  return render;
}

// Counts the samples the plugin's listener has seen, to wait for each one published.
struct SeenCounter {
  vgTrackerInputSource* source;
  std::uint64_t seen;
  explicit SeenCounter(vgTrackerInputSource* s) : source(s), seen(s->GetSeenCount()) {}
  void WaitNext() {
    ++seen;
    while (source->GetSeenCount() < seen) std::this_thread::yield();
  }
};

// Grabs the red cube so every pose moves an object; false if it was not grabbed.
bool GrabCube(Rig& rig, vg::dds::SamplePublisher& publisher, SeenCounter& seen) {
  publisher.publish(Pose(1, 0.20));
  seen.WaitNext();
  vg::record::TriggerSample press;
  press.header.device = "mouse6d";
  press.header.frame = 2;
  press.pressed = true;
  publisher.publish(press);
  seen.WaitNext();
  rig.style->ProcessInput();
  return rig.view->GetGrabbed() == rig.view->FindActor("red-cube");
}

struct EndToEnd {
  std::vector<double> total, transport, apply, draw;
};

// One sample at a time: published -> seen by the listener -> drained and applied -> drawn.
EndToEnd TimeEndToEnd(Rig& rig, vg::dds::SamplePublisher& publisher, SeenCounter& seen,
                      int frames) {
  EndToEnd e;
  for (int i = 0; i < frames; ++i) {
    const auto t0 = Clock::now();
    publisher.publish(Pose(3 + i, 0.20 - 0.0005 * (i % 100)));
    seen.WaitNext();
    const auto t1 = Clock::now();
    rig.style->ProcessInput();
    const auto t2 = Clock::now();
    rig.window->Render();
    const auto t3 = Clock::now();
    e.total.push_back(Us(t3 - t0));
    e.transport.push_back(Us(t1 - t0));
    e.apply.push_back(Us(t2 - t1));
    e.draw.push_back(Us(t3 - t2));
  }
  return e;
}

struct LoadedLoop {
  std::vector<double> handling;  // input handling per rendered frame, us
  std::int64_t sent{0};
  int frames{0};
  std::uint64_t coalesced{0};
};

// A publisher thread sends 1000 poses/s for 2 s while the render loop runs.
LoadedLoop RunAtOneKilohertz(Rig& rig, vg::dds::SamplePublisher& publisher) {
  std::atomic<bool> run{true};
  std::atomic<std::int64_t> sent{0};
  std::thread pub([&] {
    auto next = Clock::now();
    std::int64_t f = 100000;
    while (run) {
      next += std::chrono::microseconds(1000);
      publisher.publish(Pose(f, 0.15 + 0.0001 * static_cast<double>(f % 200)));
      ++f;
      ++sent;
      std::this_thread::sleep_until(next);
    }
  });
  LoadedLoop l;
  vgTrackerInputSource* source = rig.style->GetInputSource();
  const auto coalescedBefore = source->GetStats().coalesced;
  const auto end = Clock::now() + std::chrono::seconds(2);
  while (Clock::now() < end) {
    const auto t0 = Clock::now();
    rig.style->ProcessInput();
    l.handling.push_back(Us(Clock::now() - t0));
    rig.window->Render();
    ++l.frames;
  }
  run = false;
  pub.join();
  l.sent = sent.load();
  l.coalesced = source->GetStats().coalesced - coalescedBefore;
  return l;
}

// The listener's own cost per sample: pushing into the latest-value slot, us.
double TimeListenerPush(Rig& rig) {
  constexpr int kPushes = 100000;
  vgTrackerInputSource* source = rig.style->GetInputSource();
  const auto p0 = Clock::now();
  for (int i = 0; i < kPushes; ++i) source->Push(Pose(200000 + i, 0.1));
  const double pushUs = Us(Clock::now() - p0) / kPushes;
  rig.style->ProcessInput();
  return pushUs;
}

void Report(int frames, int domain, const std::vector<double>& render,
            const std::vector<double>& renderChanged, const EndToEnd& e2e, const LoadedLoop& loop,
            double pushUs) {
  const auto rc = Summarise(renderChanged);
  const auto r = Summarise(render), e = Summarise(e2e.total), tr = Summarise(e2e.transport),
             ap = Summarise(e2e.apply), dr = Summarise(e2e.draw), h = Summarise(loop.handling);
  std::printf("vg_vtk_latency_bench: lab-bench 640x480 off screen, %d samples, DDS domain %d\n",
              frames, domain);
  std::printf("render alone                  median %8.1f us  p99 %8.1f us\n", r.median, r.p99);
  std::printf("render, scene changed, no input median %8.1f us  p99 %8.1f us\n", rc.median, rc.p99);
  std::printf(
      "published -> applied -> drawn median %8.1f us  p99 %8.1f us  (%.2fx render alone, %.2fx "
      "changed)\n",
      e.median, e.p99, e.median / r.median, e.median / rc.median);
  std::printf("  DDS publish -> listener     median %8.1f us  p99 %8.1f us\n", tr.median, tr.p99);
  std::printf("  drain + apply               median %8.1f us  p99 %8.1f us\n", ap.median, ap.p99);
  std::printf("  render                      median %8.1f us  p99 %8.1f us\n", dr.median, dr.p99);
  std::printf("1 kHz input for 2 s: %lld samples sent, %d frames (%.1f fps), %llu coalesced\n",
              static_cast<long long>(loop.sent), loop.frames, loop.frames / 2.0,
              static_cast<unsigned long long>(loop.coalesced));
  std::printf(
      "  input handling per frame    median %8.1f us  p99 %8.1f us  (%.3f%% of a %.1f ms frame)\n",
      h.median, h.p99, 100.0 * h.median / r.median, r.median / 1000);
  std::printf("  listener push per sample    %8.3f us  (%.2f ms per second at 1 kHz)\n", pushUs,
              pushUs * 1000 / 1000);
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 300;
  const auto domain = static_cast<int>(vg::dds::domain_from_env(71));
  const auto scene = vg::scene::load_scene(std::filesystem::path(VG_SCENES_DIR) / "lab-bench.json");
  Rig rig(scene);
  if (!rig.style->StartListening(domain)) return 1;
  vg::dds::Participant participant(domain);
  vg::dds::SamplePublisher publisher(participant);
  publisher.prepare(vg::dds::TopicKind::Pose6);
  publisher.prepare(vg::dds::TopicKind::Trigger);
  if (!publisher.wait_for_readers(vg::dds::TopicKind::Pose6, 1, std::chrono::seconds(5))) {
    std::fprintf(stderr, "no reader matched\n");
    return 1;
  }
  for (int i = 0; i < 20; ++i) rig.window->Render();  // warm up

  const std::vector<double> render = TimeRenders(rig, frames);
  const std::vector<double> renderChanged = TimeChangedRenders(rig, frames);
  SeenCounter seen(rig.style->GetInputSource());
  if (!GrabCube(rig, publisher, seen)) {
    std::fprintf(stderr, "the cube was not grabbed\n");
    return 1;
  }
  const EndToEnd e2e = TimeEndToEnd(rig, publisher, seen, frames);
  const LoadedLoop loop = RunAtOneKilohertz(rig, publisher);
  const double pushUs = TimeListenerPush(rig);
  rig.style->StopListening();
  Report(frames, domain, render, renderChanged, e2e, loop, pushUs);
  return 0;
}
