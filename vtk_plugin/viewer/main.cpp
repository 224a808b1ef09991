// vg-viewer: shows a scene driven by Vision Graph trackers over DDS.
//   vg-viewer SCENE.json [--offscreen] [--size WxH] [--domain N] [--interaction FILE]
//             [--screenshot OUT.png] [--duration S] [--no-dds] [--replay REC.jsonl]
// On screen: an interactor timer drains the input; keys: s = screenshot, r = reset camera,
// q = quit. Off screen (needs an X server, e.g. xvfb-run): renders at ~60 Hz for --duration
// seconds, then writes --screenshot if given. --replay feeds a recorded JSONL session
// (docs/design.md 6) into the plugin at its recorded pace (capture stamps), without DDS.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>
#include <utility>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include "vg/cli/parse.hpp"

#include "scene_changes.hpp"
#include "vg/cli/output_paths.hpp"
#include "vg/dds/participant.hpp"
#include "vg/record/jsonl_reader.hpp"
#include "vg/scene/scene_loader.hpp"
#include "vg/vtk/vgImageCompare.h"
#include "vg/vtk/vgInteractorStyleTracker.h"
#include "vg/vtk/vgSceneView.h"
#include "vg/vtk/vgTrackerInputSource.h"

namespace {

// Feeds a recorded session into the input source at the pace of its capture stamps.
class Replay {
 public:
  explicit Replay(std::vector<vg::record::Sample> samples) : samples_(std::move(samples)) {}
  void Feed(vgTrackerInputSource* source) {
    const auto now = std::chrono::steady_clock::now();
    if (next_ == 0) start_ = now;
    while (next_ < samples_.size()) {
      const auto stamp =
          std::visit([](const auto& x) { return x.header.capture_ns; }, samples_[next_]);
      if (next_ == 0) first_ns_ = stamp;
      if (start_ + std::chrono::nanoseconds(stamp - first_ns_) > now) break;
      source->PushRead(samples_[next_++]);  // the JSONL reader has validated it
    }
  }
  bool Done() const { return next_ >= samples_.size(); }

 private:
  std::vector<vg::record::Sample> samples_;
  std::size_t next_{0};
  std::int64_t first_ns_{0};
  std::chrono::steady_clock::time_point start_{};
};

// The --replay recording, or nullptr after printing why it cannot be read. It is a regular
// file of bounded size: reading /dev/zero would never end.
std::unique_ptr<Replay> LoadReplay(const std::string& file) {
  constexpr std::uintmax_t kMaxReplayBytes = std::uintmax_t{256} << 20;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec) ||
      std::filesystem::file_size(file, ec) > kMaxReplayBytes) {
    std::cerr << "vg-viewer: --replay " << file << ": not a regular file of at most 256 MiB\n";
    return nullptr;
  }
  try {
    return std::make_unique<Replay>(vg::record::JsonlReader::read_all(file));
  } catch (const std::exception& e) {
    std::cerr << "vg-viewer: " << e.what() << "\n";
    return nullptr;
  }
}

struct KeyContext {
  vtkRenderWindow* window;
  vgSceneView* view;
  std::string screenshot;
  int count{0};
};

void OnKey(vtkObject* caller, unsigned long, void* client, void*) {
  auto* ctx = static_cast<KeyContext*>(client);
  auto* interactor = static_cast<vtkRenderWindowInteractor*>(caller);
  const std::string key = interactor->GetKeySym() ? interactor->GetKeySym() : "";
  if (key == "s") {
    std::filesystem::path out = ctx->screenshot.empty() ? "vg-viewer.png" : ctx->screenshot;
    if (ctx->count > 0) {
      out.replace_filename(out.stem().string() + "-" + std::to_string(ctx->count) + ".png");
    }
    ++ctx->count;
    try {
      vg::vtk::WritePng(vg::vtk::Capture(ctx->window), out);
      std::cout << "screenshot: " << out.string() << std::endl;
    } catch (const std::exception& e) {
      std::cerr << "vg-viewer: screenshot: " << e.what() << "\n";
    }
  } else if (key == "r") {
    ctx->view->ResetCamera();
    ctx->window->Render();
  }
}

// Before the run: --screenshot is no input of the run (scene, interaction, replay, meshes),
// exists only with --overwrite, and its folder is writable. False after saying why.
bool CheckScreenshot(const std::string& screenshot, bool overwrite, const vg::scene::Scene& scene,
                     const std::string& interactionFile, const std::string& replayFile) {
  if (screenshot.empty()) return true;
  vg::cli::OutputPaths paths(overwrite);
  paths.add_input("scene", scene.file);
  paths.add_input("--interaction", interactionFile);
  paths.add_input("--replay", replayFile);
  for (const auto& object : scene.objects) paths.add_input("mesh", object.mesh);
  paths.add_output_file("--screenshot", screenshot);
  try {
    paths.check();
  } catch (const vg::cli::OutputPathError& e) {
    std::cerr << "vg-viewer: " << e.what() << "\n";
    return false;
  }
  if (const auto why = vg::cli::unwritable_reason(screenshot)) {
    std::cerr << "vg-viewer: --screenshot " << screenshot << ": " << *why << "\n";
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Vision Graph viewer: a scene driven by trackers over DDS"};
  std::string sceneFile, interactionFile, screenshot, size = "1024x768";
  int domain = -1;
  bool offscreen = false, noDds = false;
  double duration = 2.0;
  app.add_option("scene", sceneFile, "scene JSON file")->required()->check(CLI::ExistingFile);
  app.add_flag("--offscreen", offscreen, "render off screen (still needs an X server)");
  app.add_option("--size", size, "window size WxH")->capture_default_str();
  app.add_option("--domain", domain, "DDS domain 0..232 (default: VG_DOMAIN, VG_TEST_DOMAIN or 0)")
      ->check(CLI::Range(0, 232));
  app.add_option("--interaction", interactionFile, "interaction JSON overriding the scene's");
  app.add_option("--screenshot", screenshot, "PNG written at the end (off screen) or on 's'");
  app.add_option("--duration", duration, "seconds to run off screen (a --replay included)")
      ->capture_default_str();
  app.add_flag("--no-dds", noDds, "do not subscribe (just show the scene)");
  bool overwrite = false;
  app.add_flag("--overwrite", overwrite, "replace an existing --screenshot file");
  std::string replayFile;
  app.add_option("--replay", replayFile, "feed a recorded JSONL session (no DDS needed)")
      ->check(CLI::ExistingFile);
  if (const auto code = vg::cli::parse_command_line(app, argc, argv)) return *code;

  int width = 0, height = 0;
  if (std::sscanf(size.c_str(), "%dx%d", &width, &height) != 2 || width < 64 || height < 64) {
    std::cerr << "vg-viewer: --size is WxH, e.g. 1024x768\n";
    return 2;
  }
  vg::scene::Scene scene;
  try {
    scene = vg::scene::load_scene(sceneFile);
  } catch (const std::exception& e) {
    std::cerr << "vg-viewer: " << e.what() << "\n";
    return 2;
  }
  if (!CheckScreenshot(screenshot, overwrite, scene, interactionFile, replayFile)) return 2;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(offscreen ? 1 : 0);
  window->SetSize(width, height);
  window->SetWindowName(("vg-viewer: " + scene.name).c_str());
  window->AddRenderer(renderer);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  vtkNew<vgSceneView> view;
  try {
    view->Build(scene, renderer);
  } catch (const std::exception& e) {
    std::cerr << "vg-viewer: " << scene.file.string() << ": " << e.what() << "\n";
    return 2;
  }
  const SceneChanges changes(view);  // the objects' places before any input
  vtkNew<vgInteractorStyleTracker> style;
  style->SetInteraction(scene.interaction);
  if (!interactionFile.empty() && !style->LoadInteractionFile(interactionFile.c_str())) return 2;
  // Quad-buffered stereo needs a stereo visual, asked for before the window is shown.
  if (style->GetInteraction().stereo.mode == vg::scene::StereoMode::CrystalEyes) {
    window->SetStereoCapableWindow(1);
  }
  style->SetSceneView(view);
  interactor->SetInteractorStyle(style);
  if (!noDds) {
    try {
      domain = static_cast<int>(vg::dds::domain_or_env(domain));
    } catch (const std::exception& e) {
      std::cerr << "vg-viewer: " << e.what() << "\n";
      return 2;
    }
    if (!style->StartListening(domain)) return 1;
    std::cout << "vg-viewer: " << scene.name << ", listening on DDS domain " << domain << std::endl;
  }
  std::unique_ptr<Replay> replay;
  if (!replayFile.empty() && !(replay = LoadReplay(replayFile))) return 2;
  style->ProcessInput();
  window->Render();

  if (offscreen) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(duration);
    while (std::chrono::steady_clock::now() < end) {
      if (replay) replay->Feed(style->GetInputSource());
      if (style->ProcessInput() > 0) window->Render();
      std::this_thread::sleep_for(std::chrono::milliseconds(16));
    }
    window->Render();
    if (!screenshot.empty()) {
      try {
        vg::vtk::WritePng(vg::vtk::Capture(window), screenshot);
      } catch (const std::exception& e) {
        std::cerr << "vg-viewer: --screenshot: " << e.what() << "\n";
        style->StopListening();
        return 1;
      }
      std::cout << "screenshot: " << screenshot << std::endl;
    }
    std::cout << style->GetStatusText() << std::endl;
    std::cout << changes.Report() << std::endl;
    style->StopListening();
    return 0;
  }
  KeyContext ctx{window, view, screenshot};
  vtkNew<vtkCallbackCommand> keys;
  keys->SetCallback(OnKey);
  keys->SetClientData(&ctx);
  interactor->AddObserver(vtkCommand::KeyPressEvent, keys);
  interactor->Initialize();
  vtkNew<vtkCallbackCommand> feeder;
  std::pair<Replay*, vgInteractorStyleTracker*> feedContext{replay.get(), style.Get()};
  if (replay) {
    // Before the style's own timer observer: the samples are pushed, then drained.
    feeder->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
      auto* c = static_cast<std::pair<Replay*, vgInteractorStyleTracker*>*>(client);
      c->first->Feed(c->second->GetInputSource());
    });
    feeder->SetClientData(&feedContext);
    interactor->AddObserver(vtkCommand::TimerEvent, feeder, 1.0f);
  }
  style->StartInputTimer(10);
  interactor->Start();
  style->StopListening();
  return 0;
}
