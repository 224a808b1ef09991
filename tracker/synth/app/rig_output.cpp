#include "rig_output.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "synth_output.hpp"
#include "vg/camera/rig_file.hpp"
#include "vg/cli/output_paths.hpp"

namespace vg::synth::app {
namespace {

// OUT's own files (the camera folders are checked as folders of their own).
bool rig_owns(const std::string& name) { return name == "rig.yaml" || name == "world-truth.jsonl"; }

bool prepare_rig_out(const RigRun& run, const std::vector<RigCamera>& rig) {
  cli::OutputPaths paths(run.overwrite);
  paths.add_input("--device-file", run.device_file);
  paths.add_output_folder("--out", run.out_dir, rig_owns);
  for (const auto& c : rig)
    paths.add_output_folder("--out", std::filesystem::path(run.out_dir) / c.id, synth_owns);
  try {
    paths.check();
    paths.clear_folders();
  } catch (const cli::OutputPathError& e) {
    std::cerr << "vg-synth: " << e.what() << "\n";
    return false;
  }
  return true;
}

camera::RigFile rig_truth(const std::vector<RigCamera>& rig) {
  camera::RigFile file;
  file.frame = "world";
  for (const auto& c : rig)
    file.cameras.push_back(
        {c.id, c.id + "/camera.yaml", c.world_from_camera.R, c.world_from_camera.t, std::nullopt});
  return file;
}

// One line per frame: {"frame","stamp_ns","device","trigger","pose":{position_m, quaternion_wxyz,
// euler_deg}} with the pose of the device in the world frame.
bool write_world_truth(const Scene& world, std::int64_t frames, const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::trunc);
  const SyntheticCamera camera(world);  // its truth's pose is the motion's: the world frame
  for (std::int64_t k = 0; k < frames && out; ++k) {
    const FrameTruth t = camera.truth(k);
    nlohmann::json j;
    j["frame"] = t.frame;
    j["stamp_ns"] = t.stamp_ns;
    j["device"] = t.device;
    j["trigger"] = t.trigger;
    if (t.pose)
      j["pose"] = {{"position_m", {t.pose->t.x(), t.pose->t.y(), t.pose->t.z()}},
                   {"quaternion_wxyz", t.pose->quaternion_wxyz()},
                   {"euler_deg", t.pose->euler_deg()}};
    out << j.dump() << '\n';
  }
  out.flush();
  if (!out) std::cerr << "vg-synth: cannot write " << path.string() << "\n";
  return static_cast<bool>(out);
}

// A hidden span of one camera: camera `camera` does not see the device in frames first..last.
struct Hidden {
  std::size_t camera{0};
  std::int64_t first{0}, last{0};
};

// Parses "camK:FIRST-LAST"; throws std::invalid_argument naming the value.
Hidden parse_hidden(const std::string& v, const std::vector<RigCamera>& rig) {
  const auto colon = v.find(':');
  const auto dash = v.find('-', colon == std::string::npos ? 0 : colon);
  const auto bad = [&](const std::string& why) {
    return std::invalid_argument("--rig-hide '" + v + "': " + why);
  };
  if (colon == std::string::npos || dash == std::string::npos)
    throw bad("expected CAMERA:FIRST-LAST, e.g. cam1:100-180");
  Hidden h;
  const std::string id = v.substr(0, colon);
  h.camera = rig.size();
  for (std::size_t i = 0; i < rig.size(); ++i)
    if (rig[i].id == id) h.camera = i;
  if (h.camera == rig.size()) throw bad("no camera '" + id + "' in the rig");
  try {
    std::size_t used = 0;
    const std::string a = v.substr(colon + 1, dash - colon - 1), b = v.substr(dash + 1);
    h.first = std::stoll(a, &used);
    if (used != a.size()) throw std::invalid_argument(a);
    h.last = std::stoll(b, &used);
    if (used != b.size()) throw std::invalid_argument(b);
  } catch (const std::exception&) {
    throw bad("FIRST and LAST must be frame numbers");
  }
  if (h.first < 0 || h.last < h.first) throw bad("needs 0 <= FIRST <= LAST");
  return h;
}

// The device out of camera `scene`'s view in [first, last + 1) frames: moved 1 m behind the
// camera, where nothing is drawn (the camera's truth.jsonl says so: that pose, no LED).
void hide(Scene& scene, const Hidden& h) {
  const Motion seen = scene.motion;
  const double first = static_cast<double>(h.first), end = static_cast<double>(h.last + 1);
  scene.motion = Motion(seen.name(), seen.frame_count(), [seen, first, end](double t) {
    MotionSample s = seen.at(t);
    if (t >= first && t < end) s.pose.t = Eigen::Vector3d(0, 0, -1);
    return s;
  });
}

}  // namespace

int write_rig(const Scene& world, const RigRun& run) {
  if (!world.device || world.screen) {
    std::cerr << "vg-synth: --rig renders an LED device (mouse6d or mouse4d scenes), not a "
                 "projected screen\n";
    return 2;
  }
  std::vector<RigCamera> rig;
  std::vector<Scene> scenes;
  try {
    rig = make_rig(run.spec, working_centre(world));
    for (std::size_t i = 0; i < rig.size(); ++i)
      scenes.push_back(camera_scene(world, rig[i], static_cast<int>(i)));
    for (const auto& v : run.hide) {
      const Hidden h = parse_hidden(v, rig);
      hide(scenes[h.camera], h);
    }
    for (const auto& s : scenes) (void)SyntheticCamera(s);  // validates
  } catch (const std::exception& e) {
    std::cerr << "vg-synth: --rig: " << e.what() << "\n";
    return 2;
  }
  if (!prepare_rig_out(run, rig)) return 2;
  const std::filesystem::path out(run.out_dir);
  for (std::size_t i = 0; i < rig.size(); ++i) {
    const std::filesystem::path dir = out / rig[i].id;
    std::ofstream truth;
    if (!open_outputs(dir, scenes[i], truth)) return 5;
    if (!write_frames(SyntheticCamera(scenes[i]), run.frames, dir, truth, run.truth_only,
                      run.quiet))
      return 5;
  }
  try {
    camera::write_rig_file((out / "rig.yaml").string(), rig_truth(rig));
  } catch (const std::exception& e) {
    std::cerr << "vg-synth: " << e.what() << "\n";
    return 5;
  }
  if (!write_world_truth(world, run.frames, out / "world-truth.jsonl")) return 5;
  if (!run.quiet)
    std::cerr << "vg-synth: wrote " << run.frames << " frames of scene '" << world.name << "' from "
              << rig.size() << " cameras to " << run.out_dir << "\n";
  return 0;
}

}  // namespace vg::synth::app
