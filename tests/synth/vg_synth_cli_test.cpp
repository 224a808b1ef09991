// Runs the vg-synth command and checks what it writes against the library it is built on.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "vg/synth/synthetic_camera.hpp"

namespace {

namespace fs = std::filesystem;

struct RunResult {
  int exit_code;
  std::string err;
};

RunResult run(const std::string& args, const fs::path& dir) {
  const fs::path err = dir / "stderr.txt";
  const std::string cmd = std::string(VG_SYNTH_EXE) + " " + args + " 2>" + err.string() + " >" +
                          (dir / "stdout.txt").string();
  const int status = std::system(cmd.c_str());
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}

class VgSynthCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vg_synth_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(VgSynthCli, WritesImagesTruthAndCameraThatMatchTheLibrary) {
  const fs::path out = dir_ / "grid";
  const RunResult r =
      run("--scene mouse4d-grid --frames 5 --seed 9 -q --out " + out.string(), dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int k = 0; k < 5; ++k) {
    char name[16];
    std::snprintf(name, sizeof name, "%05d.png", k);
    EXPECT_TRUE(fs::exists(out / name)) << name;
  }
  EXPECT_FALSE(fs::exists(out / "00005.png"));

  std::ifstream truth(out / "truth.jsonl");
  std::string line;
  int lines = 0;
  nlohmann::json third;
  while (std::getline(truth, line)) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j["frame"], lines);
    if (lines == 3) third = j;
    ++lines;
  }
  EXPECT_EQ(lines, 5);

  vg::synth::Scene scene = vg::synth::make_scene("mouse4d-grid");
  scene.seed = 9;
  const vg::synth::SyntheticCamera cam(scene);
  const vg::synth::SyntheticFrame expected = cam.render(3);
  const cv::Mat written = cv::imread((out / "00003.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(written.type(), CV_8UC1);
  EXPECT_EQ(cv::norm(written, expected.image, cv::NORM_INF), 0.0);
  EXPECT_EQ(third, nlohmann::json::parse(vg::synth::to_jsonl(expected.truth)));
  EXPECT_NEAR(third["pose"]["position_m"][0].get<double>(), 0.04, 1e-12);  // grid point 3

  cv::FileStorage fs_cam((out / "camera.yaml").string(), cv::FileStorage::READ);
  ASSERT_TRUE(fs_cam.isOpened());
  cv::Mat K;
  fs_cam["camera_matrix"] >> K;
  EXPECT_EQ(static_cast<int>(fs_cam["image_width"]), 640);
  EXPECT_NEAR(cv::norm(K, cv::Mat(scene.camera.camera_matrix())), 0.0, 1e-9);
}

TEST_F(VgSynthCli, FlagsChangeTheScene) {
  const fs::path out = dir_ / "custom";
  const RunResult r =
      run("--device mouse6d --pose 0.01,0,0.4,0,20,0 --frames 2 --fov 50 --size 320x240 "
          "--k1 -0.1 --no-noise --distractor 20,20,6,200 --truth-only -q --out " +
              out.string(),
          dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(out / "00000.png"));
  std::ifstream truth(out / "truth.jsonl");
  std::string line;
  ASSERT_TRUE(std::getline(truth, line));
  const auto j = nlohmann::json::parse(line);
  EXPECT_NEAR(j["pose"]["position_m"][2].get<double>(), 0.4, 1e-12);
  EXPECT_NEAR(j["pose"]["euler_deg"][1].get<double>(), 20.0, 1e-9);
  EXPECT_EQ(j["distractors"].size(), 1u);
  cv::FileStorage fs_cam((out / "camera.yaml").string(), cv::FileStorage::READ);
  cv::Mat d;
  fs_cam["distortion_coefficients"] >> d;
  EXPECT_DOUBLE_EQ(d.at<double>(0), -0.1);
  EXPECT_EQ(static_cast<int>(fs_cam["image_height"]), 240);
}

TEST_F(VgSynthCli, DeviceFileSetsTheLedGeometry) {
  const fs::path file = dir_ / "wide.yaml";
  std::ofstream(file) << "name: wide\nunits: mm\nleds:\n"
                         "  - {name: L2, x: -60, y: -40, role: corner}\n"
                         "  - {name: L3, x: 60, y: -40, role: corner}\n"
                         "  - {name: L4, x: 60, y: 40, role: corner}\n"
                         "  - {name: L5, x: -60, y: 40, role: corner}\n"
                         "  - {name: Lt, x: 20, y: 0, role: trigger}\n";
  const fs::path out = dir_ / "wide";
  const RunResult r =
      run("--device-file " + file.string() +
              " --pose 0,0,0.5,0,0,0 --frames 1 --truth-only -q --out " + out.string(),
          dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream truth(out / "truth.jsonl");
  std::string line;
  ASSERT_TRUE(std::getline(truth, line));
  const auto j = nlohmann::json::parse(line);
  ASSERT_EQ(j["leds"].size(), 5u);
  EXPECT_EQ(j["leds"][0]["name"], "L2");
  // Frontal at 0.5 m: L2 -> L3 spans 120 mm, f * 0.12 / 0.5 px.
  const double f = 320.0 / std::tan(18.5 * 3.14159265358979323846 / 180.0);
  EXPECT_NEAR(j["leds"][1]["uv"][0].get<double>() - j["leds"][0]["uv"][0].get<double>(),
              f * 0.12 / 0.5, 1e-6);
  EXPECT_FALSE(j["leds"][4]["on"].get<bool>());  // the trigger LED, button up
  std::ofstream(dir_ / "broken.yaml") << "leds: [\n";
  const RunResult bad =
      run("--device-file " + (dir_ / "broken.yaml").string() + " --out " + out.string(), dir_);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("broken.yaml"), std::string::npos) << bad.err;
}

// The laser screen's placement: --screen-angle turns it (the corners move as the library's
// laser_screen puts them), only in laser scenes and within +-80 degrees.
TEST_F(VgSynthCli, ScreenAngleAndDistancePlaceTheLaserScreen) {
  const fs::path out = dir_ / "screen";
  const RunResult r =
      run("--scene laser --screen-angle 30 --screen-distance 2.5 --frames 1 "
          "--truth-only -q --out " +
              out.string(),
          dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream truth(out / "truth.jsonl");
  std::string line;
  ASSERT_TRUE(std::getline(truth, line));
  const auto c = nlohmann::json::parse(line)["screen"]["corners_px"];
  const auto expected = vg::synth::laser_screen(
      vg::camera::from_fov(640, 480, 37.0 * 3.14159265358979323846 / 180.0), 30.0, 2.5);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(c[i][0].get<double>(), expected.corners_px[i].x, 1e-6);
    EXPECT_NEAR(c[i][1].get<double>(), expected.corners_px[i].y, 1e-6);
  }
  const std::string bad = " --out " + (dir_ / "bad").string();
  RunResult b = run("--scene laser --screen-angle 85" + bad, dir_);
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_NE(b.err.find("--screen-angle"), std::string::npos) << b.err;
  b = run("--scene mouse6d-static --screen-distance 3" + bad, dir_);
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_NE(b.err.find("laser scenes"), std::string::npos) << b.err;
}

TEST_F(VgSynthCli, CameraEffectFlagsAreValidatedAndApplied) {
  const std::string out = " --out " + (dir_ / "fx").string();
  RunResult r = run("--scene mouse6d-static --desk-reflectance 0.2" + out, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("need --desk-y"), std::string::npos) << r.err;
  r = run("--scene mouse6d-static --hot-pixel-pairs 2" + out, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--hot-pixel-pairs"), std::string::npos) << r.err;
  r = run("--scene mouse6d-static --halo-grain 9" + out, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--halo-grain"), std::string::npos) << r.err;
  r = run("--scene laser --device-light 80,0,0" + out, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--device-light: applies to mouse6d and mouse4d"), std::string::npos)
      << r.err;
  r = run("--scene mouse6d-static --device-light 80,0" + out, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("expected x,y,z"), std::string::npos) << r.err;
  r = run("--scene mouse6d-static --rolling-shutter 2" + out, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--rolling-shutter"), std::string::npos) << r.err;
  r = run("--scene mouse6d-static --bloom-rows 0.5" + out, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--bloom-rows needs --full-well"), std::string::npos) << r.err;
  r = run("--scene mouse6d-static --mains-hz 60" + out, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("need --flicker"), std::string::npos) << r.err;
  r = run("--scene mouse6d-static --vignetting 0" + out, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--vignetting"), std::string::npos) << r.err;
  // All of them on one frame: a light beside the pattern and the reflections are in the truth.
  r =
      run("--scene mouse6d-static --frames 1 -q --halo-fraction 0.3 --halo-grain 1 "
          "--hot-pixels 20 --hot-pixel-pairs 0.5 --desk-y 0.02 --desk-reflectance 0.3 "
          "--device-light 80,0,0 --analog-gain 2 --rolling-shutter 0.5 --defocus 1 "
          "--vignetting 0.6 --flicker 0.3 --mains-hz 60 --full-well 400 --bloom-rows 0.2" +
              out,
          dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream truth(dir_ / "fx" / "truth.jsonl");
  std::string line;
  ASSERT_TRUE(std::getline(truth, line));
  const auto j = nlohmann::json::parse(line);
  ASSERT_TRUE(j.contains("distractors"));
  EXPECT_GE(j["distractors"].size(), 2u);  // the device light and at least one reflection
}

TEST_F(VgSynthCli, BadFlagsFailWithAClearMessage) {
  const std::string out = " --out " + (dir_ / "bad").string();
  RunResult r = run("--scene mouse9d" + out, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("mouse9d"), std::string::npos) << r.err;
  r = run("--size 640by480" + out, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--size"), std::string::npos) << r.err;
  r = run("--pose 1,2,3" + out, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--pose"), std::string::npos) << r.err;
  r = run("--scene laser --motion grid" + out, dir_);
  EXPECT_EQ(r.exit_code, 2);
  // Non-finite or behind-the-camera values are refused, not written as a NaN ("null") truth.
  r = run("--pose nan,0,0.3,0,0,0" + out, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--pose: values must be finite"), std::string::npos) << r.err;
  r = run("--device mouse6d --motion grid --depths 0.3,-1" + out, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--depths: must be positive"), std::string::npos) << r.err;
  r = run("--scene mouse6d-static --fps 1e308" + out, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--fps: must be at most 10000"), std::string::npos) << r.err;
  // A lens vg-tracker would refuse in the camera.yaml written beside the frames: barrel
  // distortion that folds back inside a 90 degree view (the same rule as read_camera_file).
  r = run("--scene mouse6d-static --fov 90 --k1 -0.2 --truth-only" + out, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("lens"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("k1"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "bad" / "camera.yaml"));
  r = run("--scene mouse6d-static --fov 37 --k1 -0.2 --truth-only --frames 1" + out, dir_);
  EXPECT_EQ(r.exit_code, 0) << r.err;       // the thesis camera's lens stays accepted
  r = run("--scene mouse6d-static", dir_);  // --out is required
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  r = run("--help", dir_);
  EXPECT_EQ(r.exit_code, 0);
}

// --rig: one source folder per camera beside the rig's truth; bad rigs and an earlier run in
// the way are refused (exit 2).
TEST_F(VgSynthCli, RigWritesOneSourceFolderPerCameraAndItsTruth) {
  const fs::path out = dir_ / "rig";
  const std::string args = "--scene mouse6d-lissajous --rig 2 --frames 3 -q --out " + out.string();
  RunResult r = run(args, dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* cam : {"cam0", "cam1"})
    for (const char* f : {"00000.png", "00002.png", "camera.yaml", "truth.jsonl"})
      EXPECT_TRUE(fs::exists(out / cam / f)) << cam << "/" << f;
  EXPECT_TRUE(fs::exists(out / "rig.yaml"));
  std::ifstream world(out / "world-truth.jsonl");
  int lines = 0;
  for (std::string line; std::getline(world, line);)
    lines += line.find("\"pose\"") != std::string::npos;
  EXPECT_EQ(lines, 3);
  r = run(args, dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("give --overwrite"), std::string::npos) << r.err;
  EXPECT_EQ(run(args + " --overwrite", dir_).exit_code, 0);
  r = run("--rig 1 --out " + (dir_ / "one").string(), dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--rig must be 2 to 4 cameras"), std::string::npos) << r.err;
  r = run("--scene laser --rig 2 --out " + (dir_ / "laser").string(), dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--rig renders an LED device"), std::string::npos) << r.err;
  r = run("--rig 5 --out " + (dir_ / "five").string(), dir_);
  EXPECT_EQ(r.exit_code, 2);
}

// --rig-hide: the device out of one camera's view in a span of frames (no LED drawn there, the
// other camera unaffected); bad spans refused naming the value (exit 2).
TEST_F(VgSynthCli, RigHideTakesTheDeviceOutOfOneCamerasViewForASpan) {
  const fs::path out = dir_ / "hidden";
  RunResult r =
      run("--scene mouse6d-lissajous --rig 2 --frames 4 --rig-hide cam1:1-2 -q "
          "--truth-only --out " +
              out.string(),
          dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> cam0, cam1;
  for (const auto& [cam, lines] : {std::pair{"cam0", &cam0}, std::pair{"cam1", &cam1}}) {
    std::ifstream in(out / cam / "truth.jsonl");
    for (std::string line; std::getline(in, line);) lines->push_back(line);
  }
  ASSERT_EQ(cam0.size(), 4u);
  ASSERT_EQ(cam1.size(), 4u);
  for (int f = 0; f < 4; ++f) {
    const bool hidden = f == 1 || f == 2;
    // A hidden device is behind the camera: no LED in front of it.
    const std::string in_front = "\"in_front\":true";
    EXPECT_NE(cam0[static_cast<std::size_t>(f)].find(in_front), std::string::npos) << f;
    EXPECT_EQ(cam1[static_cast<std::size_t>(f)].find(in_front) == std::string::npos, hidden) << f;
  }
  for (const char* bad : {"cam5:1-2", "cam1:5-2", "cam1:x-2", "cam1", "cam1:-3-4"}) {
    r = run("--scene mouse6d-lissajous --rig 2 --frames 4 --truth-only --rig-hide " +
                std::string(bad) + " --out " + (dir_ / "bad").string(),
            dir_);
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("--rig-hide '" + std::string(bad) + "'"), std::string::npos) << r.err;
  }
  r = run("--scene mouse6d-lissajous --rig-hide cam1:1-2 --out " + (dir_ / "none").string(), dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--rig-hide needs --rig N"), std::string::npos) << r.err;
}

}  // namespace
