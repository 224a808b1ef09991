#include "scenario_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include "vg/dds/participant.hpp"
#include "vg/dds/sample_publisher.hpp"
#include "vg/dds/writer.hpp"
#include "vg/record/validate.hpp"
#include "vg/scene/scene_loader.hpp"
#include "vg/vtk/vgHeadTracker.h"
#include "vg/vtk/vgImageCompare.h"
#include "vg/vtk/vgInteractorStyleTracker.h"
#include "vg/vtk/vgLaserSelector.h"
#include "vg/vtk/vgSceneView.h"
#include "vg/vtk/vgTrackerInputSource.h"
#include "vg/vtk/vgTrackerMath.h"
#include "vg_topics.h"

namespace vg::scenario {

bool RunReport::ok() const {
  if (!fatal.empty()) return false;
  for (const auto& c : checks) {
    if (!c.passed) return false;
  }
  return true;
}

namespace {

using Clock = std::chrono::steady_clock;
using vg::vtk::Capture;
using vg::vtk::Compare;
using vg::vtk::kBadPixelThreshold;
using vg::vtk::ReadPng;
using vg::vtk::WritePng;

std::string fmt(const std::array<double, 3>& v) {
  std::ostringstream o;
  o.precision(4);
  o << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")";
  return o.str();
}

struct Player {
  const Scenario& scenario;
  const RunOptions& options;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vgSceneView> view;
  vtkNew<vgInteractorStyleTracker> style;
  double startCamera[3]{0, 0, 0};
  // Replay time: advances by the samples' capture-stamp steps and by waits, so "silent for
  // lost_after_s" means the same thing however loaded the machine running the scenario is.
  Clock::time_point replayNow{Clock::now()};
  std::optional<std::int64_t> lastStampNs;

  Player(const Scenario& s, const RunOptions& o) : scenario(s), options(o) {}

  void Setup() {
    const auto scene = vg::scene::load_scene(scenario.scene);
    window->SetOffScreenRendering(1);
    window->SetSize(scenario.window_width, scenario.window_height);
    window->SetMultiSamples(0);
    window->AddRenderer(renderer);
    interactor->SetRenderWindow(window);
    view->Build(scene, renderer);
    style->SetInteraction(scene.interaction);
    style->SetSceneView(view);
    interactor->SetInteractorStyle(style);
    style->SetClock([this] { return replayNow; });
    window->Render();
    const auto start = vgHeadTracker::ViewpointOf(renderer);
    std::copy(start.begin(), start.end(), startCamera);
  }

  void Advance(std::int64_t stampNs) {
    if (lastStampNs && stampNs > *lastStampNs)
      replayNow += std::chrono::nanoseconds(stampNs - *lastStampNs);
    lastStampNs = stampNs;
  }

  void Pump() {
    if (style->ProcessInput() > 0) window->Render();
  }

  // Waits until the plugin's listener has seen `count` samples, pumping the render loop.
  bool WaitSeen(std::uint64_t count) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(options.sample_timeout_s);
    while (style->GetInputSource()->GetSeenCount() < count) {
      if (Clock::now() > deadline) return false;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    Pump();
    return true;
  }

  CheckResult Evaluate(const Check& c) {
    CheckResult r;
    r.where = c.where;
    using K = Check::Kind;
    const auto nameOf = [&](vtkActor* a) { return a ? view->NameOf(a) : std::string(); };
    const auto none = [](const std::string& s) { return s.empty() ? std::string("nothing") : s; };
    switch (c.kind) {
      case K::ObjectAt: {
        r.what = "object_at " + c.object + " " + fmt(c.position_m);
        vtkActor* a = view->FindActor(c.object);
        if (!a) {
          r.detail = "the scene has no object named \"" + c.object + "\"";
          break;
        }
        const auto p = vg::vtk::TranslationOf(a->GetUserMatrix());
        const double d =
            std::hypot(p[0] - c.position_m[0], p[1] - c.position_m[1], p[2] - c.position_m[2]);
        std::ostringstream o;
        o.precision(3);
        o << "at " << fmt(p) << ", " << d * 1000 << " mm from expected (tolerance "
          << c.tolerance_m * 1000 << " mm)";
        r.passed = d <= c.tolerance_m;
        if (c.rotation_deg) {
          double actual[3][3], expected[3][3];
          vg::vtk::RotationOf(a->GetUserMatrix(), actual);
          vg::vtk::RotationFromEulerXYZ(*c.rotation_deg, expected);
          const double angle = vg::vtk::AngleBetweenDeg(actual, expected);
          o << "; rotation " << angle << " deg from expected (tolerance " << c.tolerance_deg
            << " deg)";
          r.passed = r.passed && angle <= c.tolerance_deg;
        }
        r.detail = o.str();
        break;
      }
      case K::Selected:
      case K::Hovered:
      case K::Grabbed: {
        const char* label = c.kind == K::Selected  ? "selected"
                            : c.kind == K::Hovered ? "hovered"
                                                   : "grabbed";
        vtkActor* a = c.kind == K::Selected  ? view->GetSelected()
                      : c.kind == K::Hovered ? view->GetHovered()
                                             : view->GetGrabbed();
        r.what = std::string(label) + " " + none(c.object);
        r.detail = std::string(label) + ": " + none(nameOf(a));
        r.passed = nameOf(a) == c.object;
        break;
      }
      case K::CameraMoved:
      case K::CameraStill: {
        const auto p = vgHeadTracker::ViewpointOf(renderer);
        const double d =
            std::hypot(p[0] - startCamera[0], p[1] - startCamera[1], p[2] - startCamera[2]);
        std::ostringstream o;
        o.precision(4);
        o << "viewpoint moved " << d << " m, now at " << fmt(p);
        r.detail = o.str();
        if (c.kind == K::CameraMoved) {
          r.what = "camera_moved >= " + std::to_string(c.distance_m) + " m";
          r.passed = d >= c.distance_m;
        } else {
          r.what = "camera_still <= " + std::to_string(c.distance_m) + " m";
          r.passed = d <= c.distance_m;
        }
        break;
      }
      case K::RoleState: {
        r.what = "role_state " + c.role + " " + c.state;
        const std::string s = style->GetRoleState(c.role);
        r.detail = c.role + " is " + s;
        r.passed = s == c.state;
        break;
      }
      case K::Dropped: {
        const auto n = style->GetDroppedCount();
        r.what = "dropped in [" + std::to_string(c.min) + ", " +
                 (c.max == ~0ull ? std::string("inf") : std::to_string(c.max)) + "]";
        r.detail = std::to_string(n) + " samples dropped";
        const auto stats = style->GetInputSource()->GetStats();
        if (!stats.last_drop_reason.empty()) r.detail += " (last: " + stats.last_drop_reason + ")";
        r.passed = n >= c.min && n <= c.max;
        break;
      }
      case K::CalibrationImage: {
        const bool shown = style->GetLaserSelector()->IsCalibrationImageShown();
        r.what = std::string("calibration_image ") + (c.shown ? "shown" : "hidden");
        r.detail = std::string("calibration image ") + (shown ? "shown" : "hidden");
        r.passed = shown == c.shown;
        break;
      }
      case K::StatusContains: {
        const std::string text = style->GetStatusText();
        r.what = "status_contains \"" + c.text + "\"";
        r.detail = "status: " + text;
        for (auto& ch : r.detail) ch = ch == '\n' ? '|' : ch;
        r.passed = text.find(c.text) != std::string::npos;
        break;
      }
      case K::Screenshot: {
        r.what = "screenshot ~ " + c.reference.filename().string();
        auto image = Capture(window);
        if (options.update_references) {
          WritePng(image, c.reference);
          r.passed = true;
          r.detail = "reference written: " + c.reference.string();
          break;
        }
        try {
          const auto reference = ReadPng(c.reference);
          const auto diff = Compare(image, reference);
          std::ostringstream o;
          o.precision(3);
          if (!diff.comparable) {
            o << diff.problem;
          } else {
            o << "mean error " << diff.mean_error << " (max " << c.max_mean_error << "), "
              << diff.bad_fraction * 100 << "% pixels off by > " << kBadPixelThreshold << " (max "
              << c.max_bad_fraction * 100 << "%)";
            r.passed =
                diff.mean_error <= c.max_mean_error && diff.bad_fraction <= c.max_bad_fraction;
          }
          if (!r.passed && !options.out_dir.empty()) {
            const auto out =
                options.out_dir / (scenario.name + "-" + c.reference.filename().string());
            WritePng(image, out);
            o << "; actual image written to " << out.string();
          }
          r.detail = o.str();
        } catch (const std::exception& e) {
          r.detail = e.what();
          if (!std::filesystem::exists(c.reference))
            r.detail += " (create it with --update-references)";
        }
        break;
      }
    }
    return r;
  }
};

std::int64_t StampOf(const vg::record::Sample& s) {
  return std::visit([](const auto& x) { return x.header.capture_ns; }, s);
}

vg_msg_Pose6 NanPose(const std::string& device, std::int64_t frame) {
  vg_msg_Pose6 w;
  std::memset(&w, 0, sizeof w);
  std::strncpy(w.device_id, device.c_str(), sizeof w.device_id - 1);
  w.frame = frame;
  w.state = vg_msg_TRACKING;
  w.position_m[0] = std::numeric_limits<double>::quiet_NaN();
  w.position_m[2] = 0.5;
  w.quaternion_wxyz[0] = 1;
  w.leds_seen = 5;
  return w;
}

// The runner's side of DDS: what a tracker process would own.
struct Writers {
  explicit Writers(int domain) : participant(domain), publisher(participant), raw(participant) {}
  vg::dds::Participant participant;
  vg::dds::SamplePublisher publisher;
  vg::dds::Writer<vg_msg_Pose6> raw;  // for samples the publisher would refuse
};

std::unique_ptr<Writers> Connect(int domain, RunReport& report) {
  auto w = std::make_unique<Writers>(domain);
  using vg::dds::TopicKind;
  for (auto kind : {TopicKind::Pose6, TopicKind::Pose4, TopicKind::Trigger, TopicKind::Cursor,
                    TopicKind::Screen, TopicKind::Status}) {
    w->publisher.prepare(kind);
    if (!w->publisher.wait_for_readers(kind, 1, std::chrono::seconds(5))) {
      report.fatal = "the plugin's reader did not match the runner's writer within 5 s";
      return nullptr;
    }
  }
  if (!w->raw.wait_for_readers(1, std::chrono::milliseconds(5000))) {
    report.fatal = "the plugin's pose6 reader did not match the raw writer within 5 s";
    return nullptr;
  }
  return w;
}

}  // namespace

RunReport run_scenario(const Scenario& scenario, const RunOptions& options) {
  RunReport report;
  Player player(scenario, options);
  try {
    player.Setup();
  } catch (const std::exception& e) {
    report.fatal = std::string("cannot show the scene: ") + e.what();
    report.bad_input = true;
    return report;
  }
  if (!player.style->StartListening(options.domain)) {
    report.fatal = player.style->GetInputSource()->GetLastError();
    return report;
  }
  try {
    std::unique_ptr<Writers> writers = Connect(options.domain, report);
    if (!writers) return report;
    std::uint64_t expected = player.style->GetInputSource()->GetSeenCount();
    for (const auto& step : scenario.steps) {
      if (const auto* s = std::get_if<SampleStep>(&step)) {
        try {
          writers->publisher.publish(s->sample);
        } catch (const vg::record::InvalidSample& e) {
          report.fatal = std::string("the DDS layer refused a timeline sample: ") + e.what();
          return report;
        }
        ++report.samples;
        player.Advance(StampOf(s->sample));
        if (!player.WaitSeen(++expected)) {
          report.fatal = "sample " + std::to_string(report.samples) +
                         " was not received by the plugin within the timeout";
          return report;
        }
      } else if (const auto* n = std::get_if<InjectNanStep>(&step)) {
        writers->raw.write(NanPose(n->device, n->frame));
        ++report.samples;
        if (!player.WaitSeen(++expected)) {
          report.fatal = "the injected NaN sample was not seen by the plugin within the timeout";
          return report;
        }
      } else if (std::holds_alternative<DisconnectStep>(step)) {
        const auto before = player.style->GetInputSource()->GetStats().devices_gone;
        writers.reset();
        const auto deadline = Clock::now() + std::chrono::seconds(3);
        while (player.style->GetInputSource()->GetStats().devices_gone == before) {
          if (Clock::now() > deadline) {
            report.fatal = "DDS did not report the tracker's writers gone within 3 s";
            return report;
          }
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        player.Pump();
      } else if (std::holds_alternative<ReconnectStep>(step)) {
        writers = Connect(options.domain, report);
        if (!writers) return report;
      } else if (const auto* w = std::get_if<WaitStep>(&step)) {
        const auto end = Clock::now() + std::chrono::duration<double>(w->seconds);
        while (Clock::now() < end) {
          player.Pump();
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        player.replayNow +=
            std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(w->seconds));
        player.style->ProcessInput();
        player.window->Render();
      } else if (const auto* c = std::get_if<CheckStep>(&step)) {
        report.checks.push_back(player.Evaluate(c->check));
      }
    }
  } catch (const std::exception& e) {
    report.fatal = std::string("DDS: ") + e.what();
  }
  player.style->StopListening();
  return report;
}

std::string format_report(const Scenario& scenario, const RunReport& report) {
  std::ostringstream out;
  out << "scenario " << scenario.name << " (" << scenario.file.string() << "): " << report.samples
      << " samples over DDS\n";
  std::size_t passed = 0;
  for (const auto& c : report.checks) {
    passed += c.passed;
    out << "  " << (c.passed ? "PASS" : "FAIL") << "  " << c.where << "  " << c.what << ": "
        << c.detail << "\n";
  }
  if (!report.fatal.empty()) out << "  ERROR " << report.fatal << "\n";
  out << "result: " << passed << " of " << report.checks.size() << " checks passed -> "
      << (report.ok() ? "PASS" : "FAIL") << "\n";
  return out.str();
}

}  // namespace vg::scenario
