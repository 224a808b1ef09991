#include "synth_output.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>

#include <opencv2/imgcodecs.hpp>

#include "vg/camera/camera_file.hpp"
#include "vg/cli/output_paths.hpp"

namespace vg::synth::app {

// The files vg-synth writes into --out: NNNNN.png, truth.jsonl, camera.yaml.
bool synth_owns(const std::string& name) {
  static const cli::OwnedName frame = cli::numbered_files(5, ".png");
  return name == "truth.jsonl" || name == "camera.yaml" || frame(name);
}

// Creates dir, opens its truth.jsonl into truth and writes its camera.yaml; false after
// reporting what could not be written.
bool open_outputs(const std::filesystem::path& dir, const Scene& scene, std::ofstream& truth) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  truth.open(dir / "truth.jsonl");
  if (ec || !truth) {
    std::cerr << "vg-synth: cannot write to " << dir.string() << (ec ? ": " + ec.message() : "")
              << "\n";
    return false;
  }
  try {
    // What vg-tracker --camera reads: the images were made with this camera.
    camera::write_camera_file((dir / "camera.yaml").string(), scene.camera);
  } catch (const std::exception& e) {
    std::cerr << "vg-synth: " << e.what() << "\n";
    return false;
  }
  return true;
}

// Renders (or, truth_only, only computes the truth of) every frame into dir; false after
// reporting a file it could not write.
bool write_frames(const SyntheticCamera& camera, std::int64_t frames,
                  const std::filesystem::path& dir, std::ofstream& truth, bool truth_only,
                  bool quiet) {
  auto last_report = std::chrono::steady_clock::now();
  for (std::int64_t k = 0; k < frames; ++k) {
    if (truth_only) {
      truth << to_jsonl(camera.truth(k)) << '\n';
    } else {
      const SyntheticFrame f = camera.render(k);
      char name[32];
      std::snprintf(name, sizeof name, "%05lld.png", static_cast<long long>(k));
      if (!cv::imwrite((dir / name).string(), f.image)) {
        std::cerr << "vg-synth: cannot write " << (dir / name).string() << "\n";
        return false;
      }
      truth << to_jsonl(f.truth) << '\n';
    }
    const auto now = std::chrono::steady_clock::now();
    if (!quiet && now - last_report > std::chrono::seconds(1)) {
      std::cerr << "vg-synth: " << (k + 1) << "/" << frames << " frames\r" << std::flush;
      last_report = now;
    }
  }
  truth.flush();
  if (!truth) {
    std::cerr << "vg-synth: writing truth.jsonl failed\n";
    return false;
  }
  return true;
}

}  // namespace vg::synth::app
