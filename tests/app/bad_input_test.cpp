// Bad input to vg-tracker: a one-line error naming the problem, a documented non-zero exit
// code, no crash, and nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_command.hpp"

namespace vg::app {
namespace {

using testing::quote;

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::scratch_dir_for_test("vg-tracker-bad");
    record_ = dir_ / "r.jsonl";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Runs vg-tracker and checks: exit code, one line on stderr containing `expected`, no record.
  void expect_failure(const std::string& args, int code, const std::string& expected) {
    const auto r = testing::run_command(std::string(VG_TRACKER_EXE) + " " + args +
                                            " --no-dds --quiet --record " + quote(record_.string()),
                                        dir_);
    EXPECT_EQ(r.code, code) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line expected:\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(record_)) << "a record was written for " << args;
  }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }

  std::filesystem::path dir_, record_;
};

const char* kCamera = R"(%YAML:1.0
---
image_width: 1280
image_height: 720
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 900., 0., 640., 0., 900., 360., 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
)";

TEST_F(BadInput, UnknownMode) { expect_failure("--mode mouse9d", 2, "unknown mode 'mouse9d'"); }

TEST_F(BadInput, MissingMode) {
  expect_failure("--source synthetic:laser", 2, "--mode is required");
}

TEST_F(BadInput, CameraFileWithMissingKeys) {
  std::string text = kCamera;
  text = text.substr(0, text.find("distortion_coefficients"));
  expect_failure("--mode mouse6d --camera " + quote(write("cam.yaml", text)), 3,
                 "missing key 'distortion_coefficients'");
}

TEST_F(BadInput, CameraFileForAnotherImageSize) {
  // Found on the first frame: the record may then exist but holds no sample (only the
  // tracker's final status report).
  const auto r = testing::run_command(
      std::string(VG_TRACKER_EXE) + " --mode mouse6d --source 'synthetic:mouse6d-static?fps=0' " +
          "--no-dds --quiet --camera " + quote(write("cam.yaml", kCamera)) + " --record " +
          quote(record_.string()),
      dir_);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("calibrated for 1280x720 but the source gives 640x480"), std::string::npos)
      << r.err;
  if (std::filesystem::exists(record_)) {
    std::ifstream in(record_);
    for (std::string line; std::getline(in, line);) {
      EXPECT_NE(line.find(R"("topic":"status")"), std::string::npos) << line;
    }
  }
}

TEST_F(BadInput, CameraFileThatDoesNotExist) {
  expect_failure("--mode mouse4d --camera /nonexistent/cam.yaml", 3,
                 "camera file /nonexistent/cam.yaml: cannot be read");
}

TEST_F(BadInput, UnreadableDeviceFile) {
  expect_failure("--mode mouse6d --device /nonexistent/device.yaml", 3, "/nonexistent/device.yaml");
  expect_failure("--mode mouse6d --device " + quote(write("d.yaml", "leds: [1, 2\n")), 3, "d.yaml");
  expect_failure("--mode mouse4d --device " + quote(write("d4.yaml", "baseline_mm: -3\n")), 3,
                 "baseline_mm must be positive");
}

TEST_F(BadInput, SourceThatDoesNotExist) {
  expect_failure("--mode mouse6d --source /nonexistent/video.avi", 3, "/nonexistent/video.avi");
  expect_failure("--mode mouse6d --source v4l2:/dev/video-none", 3, "/dev/video-none");
  expect_failure("--mode mouse6d --source synthetic:nope", 3, "unknown synthetic scene 'nope'");
  expect_failure("--mode mouse6d --source foo:bar", 3, "unknown source scheme");
}

TEST_F(BadInput, BadFlagValues) {
  expect_failure("--mode laser --screen 1024by768", 2, "--screen must be WIDTHxHEIGHT");
  expect_failure("--mode mouse6d --filter kalman", 2, "unknown filter 'kalman'");
  expect_failure("--mode mouse6d --fov 200", 2, "--fov must be in (0, 180)");
  expect_failure("--mode mouse6d --bogus", 2, "--bogus");
}

// An option the mode does not use would do nothing: refused (exit 2), naming it and the modes
// it is for, on the command line and in a config file.
TEST_F(BadInput, OptionsTheModeDoesNotUseAreRefused) {
  expect_failure("--mode mouse4d --roi", 2, "--roi (config key roi) does nothing in mouse4d");
  expect_failure("--mode mouse4d --autocal", 2, "--autocal (config key autocal) does nothing");
  expect_failure("--mode laser --autocal", 2, "it is for mouse6d");
  expect_failure("--mode laser --filter oneeuro", 2, "--filter (config key filter) does nothing");
  expect_failure("--mode laser --device " + quote(write("d.yaml", "x: 1\n")), 2,
                 "--device (config key device) does nothing in laser");
  expect_failure(
      "--config " + quote(write("c.yaml", "devices:\n  - mode: mouse4d\n    roi: true\n")), 2,
      "does nothing in mouse4d (device 'mouse4d'): it is for mouse6d and laser");
  expect_failure("--mode laser --publish-observations", 2,
                 "--publish-observations (config key publish_observations) does nothing in laser");
  expect_failure("--mode mouse6d --clock utc", 2, "unknown clock 'utc' (monotonic, realtime)");
  expect_failure("--mode mouse6d --camera-id left", 2,
                 "--camera-id (config key camera_id) does nothing in mouse6d (device 'mouse6d'): "
                 "it is for --publish-observations");
  expect_failure("--mode mouse6d --autocal --publish-observations", 2,
                 "needs a known camera model (--camera or --fov), not --autocal");
  expect_failure("--mode mouse6d --publish-observations --camera-id " + quote("cam\tleft"), 2,
                 "--camera-id (config key camera_id) has the control character 0x09 at position 4 "
                 "(not allowed in a camera id)");
  expect_failure("--mode mouse6d --publish-observations --camera-id " + std::string(65, 'c'), 2,
                 "--camera-id (config key camera_id) has 65 characters, at most 64");
  expect_failure(
      "--config " + quote(write("o.yaml", "mode: mouse4d\npublish_observations: true\n")), 2,
      "does nothing in mouse4d");
}

// A device id the DDS key (string<64>) or the record cannot carry would publish and record
// nothing while the status said "tracking": refused at start.
TEST_F(BadInput, DeviceIdsTheKeyCannotCarryAreRefused) {
  const std::string src = " --source 'synthetic:mouse6d-static?frames=2&fps=0'";
  expect_failure("--mode mouse6d --device-id " + std::string(65, 'a') + src, 2,
                 "--device-id (config key device_id) has 65 characters, at most 64 are allowed");
  expect_failure("--mode mouse6d --device-id " + quote("ab\x1b[31m") + src, 2,
                 "has the control character 0x1b at position 3");
  expect_failure("--config " + quote(write("c.yaml",
                                           "devices:\n  - mode: mouse4d\n"
                                           "    device_id: \"a\\tb\"\n")),
                 2, "has the control character 0x09 at position 2");
  // 64 characters are allowed.
  const auto r = testing::run_command(std::string(VG_TRACKER_EXE) + " --mode mouse6d --device-id " +
                                          std::string(64, 'a') + src + " --no-dds --quiet",
                                      dir_);
  EXPECT_EQ(r.code, 0) << r.err;
}

// The laser's click settings: out of range refused naming the setting and the value, from a
// flag or a config key; for another mode refused as unused.
TEST_F(BadInput, LaserClickSettingsOutOfRangeAreRefused) {
  expect_failure("--mode laser --dwell 0.05", 2,
                 "--dwell (config key dwell) must be 0 (off) or 0.1..60 seconds, got 0.05");
  expect_failure("--mode laser --dwell-radius -3", 2,
                 "--dwell-radius (config key dwell_radius) must be 0.5..10000 screen px, got -3");
  expect_failure("--mode laser --blink 0.08", 2,
                 "--blink-min (config key blink_min) must be above 0 and below --blink");
  expect_failure("--mode laser --blink-min 0", 2, "--blink-min");
  expect_failure("--mode laser --blink-radius nan", 2, "--blink-radius");
  expect_failure("--config " + quote(write("c.yaml", "mode: laser\ndwell: 100\n")), 2,
                 "--dwell (config key dwell) must be 0 (off) or 0.1..60 seconds, got 100");
  expect_failure("--mode mouse6d --dwell 1", 2, "does nothing in mouse6d");
}

TEST_F(BadInput, BadConfigFile) {
  expect_failure("--config " + quote(write("c.yaml", "mode: mouse6d\nsorce: x\n")), 2,
                 "unknown key 'sorce'");
  expect_failure("--config /nonexistent/c.yaml", 2, "cannot be read");
}

// Values in a config file are checked where they are read: the message names the file, the
// key and its line (not the command-line flag it mirrors).
TEST_F(BadInput, ConfigValuesOutOfRangeNameTheFileKeyAndLine) {
  const std::string c = (dir_ / "c.yaml").string();
  const std::pair<const char*, std::string> cases[] = {
      {"mode: mouse6d\nfov: 200\n", "'fov' must be in (0, 180) degrees, got 200 (line 2)"},
      {"mode: mouse6d\nwidth: -640\n", "'width' must be 1..16384, got -640 (line 2)"},
      {"mode: mouse6d\n\nthreshold: -7\n", "'threshold' must be 0..255, got -7 (line 3)"},
      {"mode: mouse6d\nfps: 0\n", "'fps' must be in (0, 1000], got 0 (line 2)"},
      {"domain: 999\nmode: mouse6d\n", "'domain' must be 0..232, got 999 (line 1)"},
      {"mode: mouse9d\n", "'mode': unknown mode 'mouse9d' (mouse4d, mouse6d, laser) (line 1)"},
      {"mode: mouse6d\nfilter: ~\n", "'filter': unknown filter"},
      {"mode: mouse6d\nstall_timeout: 0.001\n",
       "'stall_timeout' must be 0 (from the frame rate) or 0.01 to 3600 seconds, got 0.001 (line "
       "2)"},
  };
  for (const auto& [text, expected] : cases) {
    write("c.yaml", text);
    expect_failure("--config " + quote(c), 2, "config file " + c + ": " + expected);
  }
}

// A device section without 'mode' ran as mouse6d, whatever the user meant.
TEST_F(BadInput, ConfigDeviceWithoutModeIsRefused) {
  const std::string c =
      write("c.yaml", "devices:\n  - mode: laser\n  - source: 'synthetic:mouse4d-static'\n");
  expect_failure("--config " + quote(c), 2,
                 c + ": devices[1]: no 'mode' (mouse4d, mouse6d or laser) (line 3)");
  const std::string top = write("t.yaml", "source: 'synthetic:mouse4d-static'\n");
  expect_failure("--config " + quote(top), 2,
                 "config file " + top + ": no 'mode' (mouse4d, mouse6d or laser), and no --mode");
}

// Unknown keys in device and camera files were ignored (an LED's z: the LED flattened).
TEST_F(BadInput, UnknownKeysInDeviceAndCameraFilesAreRefused) {
  const std::string leds =
      "leds:\n  - {name: L2, x: -40, y: -30, z: 50, role: corner}\n"
      "  - {name: L3, x: 40, y: -30, role: corner}\n  - {name: L4, x: 40, y: 30, role: corner}\n"
      "  - {name: L5, x: -40, y: 30, role: corner}\n  - {name: L1, x: -25, y: -18, role: id}\n";
  const std::string p = write("p.yaml", leds);
  expect_failure("--mode mouse6d --device " + quote(p), 3,
                 p + ": leds[0]: unknown key 'z' (line 2; the keys are name, x, y, role)");
  const std::string q = write("q.yaml", "unit: mm\n" + leds);
  expect_failure("--mode mouse6d --device " + quote(q), 3, q + ": unknown key 'unit' (line 1;");
  std::string text = kCamera;
  text += "focal_mm: 4\n";
  const std::string cam = write("cam.yaml", text);
  expect_failure("--mode mouse6d --camera " + quote(cam), 3,
                 "camera file " + cam + ": unknown key 'focal_mm' (line 15)");
  text = kCamera;
  text.replace(text.find("   dt: d\n"), 9, "   dtype: d\n");
  const std::string m = write("m.yaml", text);
  expect_failure("--mode mouse6d --camera " + quote(m), 3,
                 "camera file " + m + ": 'camera_matrix': unknown key 'dtype' (line 8)");
}

// yaml-cpp reads the first document of a file; a second one was silently ignored.
TEST_F(BadInput, ASecondYamlDocumentIsRefused) {
  const std::string c = write("c.yaml", "mode: mouse6d\n---\nmode: laser\n");
  expect_failure("--config " + quote(c), 2, "config file " + c + ": not valid YAML (line 3");
  expect_failure("--config " + quote(c), 2, "a second YAML document (after ---)");
  const std::string d4 = write("d4.yaml", "baseline_mm: 100\n---\nbaseline_mm: 50\n");
  expect_failure("--mode mouse4d --device " + quote(d4), 3,
                 d4 + ": not valid YAML (line 3: a second YAML document");
  const std::string d6 =
      write("d6.yaml", "leds: [{name: a, x: 0, y: 0, role: corner}]\n---\nleds: []\n");
  expect_failure("--mode mouse6d --device " + quote(d6), 3, "a second YAML document");
  const std::string cam = write("cam.yaml", std::string(kCamera) + "---\nimage_width: 640\n");
  expect_failure("--mode mouse6d --camera " + quote(cam), 3,
                 "camera file " + cam + ": is not valid YAML (line 16: a second YAML document");
}

TEST_F(BadInput, ConfigKeyGivenTwiceOrNotAName) {
  // YAML parsers keep repeated keys; without the check the later one would win silently.
  expect_failure("--config " + quote(write("c.yaml", "mode: mouse6d\nmode: laser\n")), 2,
                 "c.yaml: key 'mode' is given twice (line 2)");
  expect_failure(
      "--config " + quote(write("l.yaml", "devices:\n  - mode: laser\n    fov: 40\n    fov: 50\n")),
      2, "l.yaml: devices[0]: key 'fov' is given twice (line 4)");
  // A key that is a list: a usage error, not an uncaught yaml-cpp exception.
  expect_failure("--config " + quote(write("k.yaml", "? [a, b]\n: 1\n")), 2,
                 "k.yaml: a key must be a plain name (line 1)");
}

TEST_F(BadInput, ConfigThatIsADirectory) {
  // Used to abort with an uncaught std::ios_base::failure.
  std::filesystem::create_directories(dir_ / "conf.d");
  expect_failure("--config " + quote((dir_ / "conf.d").string()), 2, "conf.d cannot be read");
}

TEST_F(BadInput, ConfigDeviceIdUsedTwiceNamesBothSections) {
  const std::string c = write("c.yaml",
                              "devices:\n  - mode: mouse6d\n    device_id: a\n"
                              "  - mode: mouse4d\n    device_id: a\n");
  expect_failure("--config " + quote(c), 2,
                 c + ": devices[1]: device_id 'a' is also devices[0]'s (line 5)");
}

// Out-of-range flag values are refused: a negative threshold or domain is not "the default",
// a NaN duration is not "to the end of the source".
TEST_F(BadInput, OutOfRangeFlagValues) {
  const std::string src = " --source 'synthetic:mouse6d-static?frames=2&fps=0'";
  expect_failure("--mode mouse6d --threshold -5" + src, 2, "--threshold");
  expect_failure("--mode mouse6d --threshold 256" + src, 2, "--threshold");
  expect_failure("--mode mouse6d --domain -5" + src, 2, "--domain");
  expect_failure("--mode mouse6d --duration nan" + src, 2, "--duration must be");
  expect_failure("--mode mouse6d --duration 1e300" + src, 2, "--duration must be");
  expect_failure("--mode mouse6d --status-interval inf" + src, 2, "--status-interval must be");
  // 1e-9 printed 30,000 status lines in half a second.
  expect_failure(
      "--mode mouse6d --status-interval 1e-9" + src, 2,
      "--status-interval must be 0.05 to 1e6 seconds (--quiet: no status line), got 0.0");
  expect_failure("--config " + quote(write("s.yaml", "mode: mouse6d\nstatus_interval: 0.01\n")), 2,
                 "'status_interval' must be 0.05 to 1e6 seconds, got 0.01 (line 2)");
  expect_failure("--mode mouse6d --fps 0" + src, 2, "--fps must be in (0, 1000], got 0");
  expect_failure("--mode mouse6d --width 100000" + src, 2, "--width and --height must be 1..16384");
  expect_failure("--mode mouse6d --exposure -5" + src, 2, "--exposure must be positive");
  expect_failure("--mode mouse6d --stall-timeout -1" + src, 2, "--stall-timeout must be 0");
  expect_failure("--mode mouse6d --stall-timeout nan" + src, 2, "--stall-timeout must be 0");
  expect_failure("--mode mouse6d --max-blobs 15" + src, 2,
                 "--max-blobs (config key max_blobs) must be 16..1024, got 15");
  expect_failure("--mode mouse4d --max-blobs 1025" + src, 2,
                 "--max-blobs (config key max_blobs) must be 16..1024, got 1025");
  expect_failure("--mode mouse6d --max-blobs -1" + src, 2, "must be 16..1024, got -1");
  expect_failure("--mode mouse6d --max-blobs x" + src, 2, "--max-blobs");
  expect_failure("--config " + quote(write("m.yaml", "mode: mouse4d\nmax_blobs: 8\n")), 2,
                 "'max_blobs' must be 16..1024, got 8 (line 2)");
  expect_failure("--config " + quote(write("a.yaml", "mode: mouse6d\nadaptive_threshold: 3\n")), 2,
                 "'adaptive_threshold' has a wrong type (line 2)");
  // The laser follows the screen's background itself and keeps its own cap.
  expect_failure("--mode laser --adaptive-threshold", 2,
                 "--adaptive-threshold (config key adaptive_threshold) does nothing in laser");
  expect_failure("--mode laser --max-blobs 64", 2,
                 "--max-blobs (config key max_blobs) does nothing in laser");
  // A screen this large could publish nothing the record accepts (no screen, no cursor).
  expect_failure("--mode laser --screen 2147483647x2147483647", 2, "at most 65536 a side");
}

TEST_F(BadInput, FourDofDeviceFileFaults) {
  const std::string src = " --source 'synthetic:mouse4d-static?frames=2&fps=0'";
  // Each of these would otherwise run with a wrong model or give no pose at all.
  expect_failure("--mode mouse4d --device " +
                     quote(write("a.yaml", "baseline_mm: 100\nbaseline_mm: 50\n")) + src,
                 3, "a.yaml: key 'baseline_mm' is given twice (line 2)");
  expect_failure("--mode mouse4d --device " + quote(write("b.yaml", "led_diameter_mm: -3\n")) + src,
                 3, "b.yaml: led_diameter_mm must be 0 (unknown) to 100");
  expect_failure("--mode mouse4d --device " + quote(write("c.yaml", "baseline_mm: 1e308\n")) + src,
                 3, "c.yaml: baseline_mm must be positive (at most 10000)");
  expect_failure(
      "--mode mouse4d --device " + quote(write("d.yaml", "cue: peak\nmarked: [A]\n")) + src, 3,
      "d.yaml: a value has the wrong type (line 2)");
  // A directory: the message names it (not a bare "basic_filebuf::underflow error").
  std::filesystem::create_directories(dir_ / "dev.d");
  expect_failure("--mode mouse4d --device " + quote((dir_ / "dev.d").string()) + src, 3,
                 "device file " + (dir_ / "dev.d").string() + " cannot be read");
}

TEST_F(BadInput, SixDofPatternWithCoincidentLeds) {
  // Accepted before, and then every frame was lost (the two LEDs make one blob), exit 0.
  const std::string corners =
      "leds:\n  - {name: L2, x: -40, y: -30, role: corner}\n"
      "  - {name: L3, x: 40, y: -30, role: corner}\n  - {name: L4, x: 40, y: 30, role: corner}\n"
      "  - {name: L5, x: -40, y: 30, role: corner}\n";
  const std::string src = " --source 'synthetic:mouse6d-static?frames=2&fps=0'";
  expect_failure(
      "--mode mouse6d --device " +
          quote(write("p.yaml", corners + "  - {name: L1, x: 18, y: 0, role: id}\n"
                                          "  - {name: Lt, x: 18, y: 0, role: trigger}\n")) +
          src,
      3, "p.yaml: LEDs 'L1' and 'Lt' are less than 0.5 mm apart");
  expect_failure(
      "--mode mouse6d --device " +
          quote(write("q.yaml", corners + "  - {name: L1, x: -40, y: -30, role: id}\n")) + src,
      3, "q.yaml: LEDs 'L2' and 'L1' are less than 0.5 mm apart");
}

TEST_F(BadInput, CameraFileWithAFocalLengthBelowOnePixel) {
  // fx = 0.001 (a focal length in metres?) would lose every frame: refused at once.
  std::string text = kCamera;
  text.replace(text.find("900., 0., 640., 0., 900."), 24, "0.001, 0., 640., 0., 0.001");
  expect_failure("--mode mouse6d --camera " + quote(write("cam.yaml", text)), 3,
                 "focal length below 1 px");
}

// Intrinsics no camera has were accepted and then every frame was lost: refused at start.
TEST_F(BadInput, CameraFilesWithImplausibleIntrinsicsAreRefused) {
  const std::pair<const char*, const char*> cases[] = {
      {"1.5, 0., 640., 0., 1.5", "'camera_matrix' fx 1.5 px gives a field of view of 179.7"},
      {"1e300, 0., 640., 0., 1e300", "'camera_matrix' fx 1e+300 px gives a field of view of 7.3"},
  };
  for (const auto& [matrix, expected] : cases) {
    std::string text = kCamera;
    text.replace(text.find("900., 0., 640., 0., 900."), 24, matrix);
    expect_failure("--mode mouse6d --camera " + quote(write("cam.yaml", text)), 3, expected);
  }
  std::string text = kCamera;
  text.replace(text.find("[ 0., 0., 0., 0., 0. ]"), 22, "[ 999., 0., 0., 0., 0. ]");
  expect_failure("--mode mouse6d --camera " + quote(write("k1.yaml", text)), 3,
                 "k1.yaml: 'distortion_coefficients' k1 = 999 is beyond +-10 for a polynomial");
}

// vg-measure's own inputs: a number that is not one is named (not a bare "stod"), an image it
// cannot decode is named, a negative depth is refused (it would be a camera looking backwards).
TEST_F(BadInput, MeasureToolNamesTheBadNumber) {
  auto measure = [&](const std::string& args) {
    return testing::run_command(std::string(VG_MEASURE_EXE) + " " + args, dir_);
  };
  auto r = measure("fov --sample 1:abc --sample 2:50");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("--sample 1:abc: 'abc' is not a number"), std::string::npos) << r.err;
  const std::string csv = write("f.csv", "1,100\n2,x50\n");
  r = measure("fov --csv " + quote(csv));
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find(csv + ":2: 'x50' is not a number"), std::string::npos) << r.err;
  // An image goes through the image-sequence source's checks: a header over the pixel limit.
  const std::string huge = write("huge.pgm", "P5 40000 40000 255\n");
  r = measure("fov --image 1=" + quote(huge) + " --image 2=" + quote(huge));
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot read image " + huge +
                       ": cannot decode (the PNM header declares 40000 x 40000 pixels, more than"),
            std::string::npos)
      << r.err;
  r = measure("tilt --z -1");
  EXPECT_NE(r.code, 0) << r.out;
  EXPECT_NE(r.err.find("--z"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

// vg-calibrate's numbers: NaN passed CLI11's PositiveNumber check (the board pitch scales
// every object point), and the range messages printed DBL_MAX in full.
TEST_F(BadInput, CalibrateRefusesNonFiniteOrTooSmallBoards) {
  auto calibrate = [&](const std::string& args) {
    return testing::run_command(std::string(VG_CALIBRATE_EXE) + " --images " +
                                    quote(dir_.string()) + " -o " +
                                    quote((dir_ / "cam.yaml").string()) + " " + args,
                                dir_);
  };
  auto r = calibrate("--cols 9 --rows 6 --pitch-mm nan");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--pitch-mm: must be a size in (0, 10000] mm"), std::string::npos) << r.err;
  r = calibrate("--cols 9 --rows 6 --interval -1");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--interval"), std::string::npos) << r.err;
  r = calibrate("--cols 0 --rows 6");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--cols: Value 0 not in range 2 to 100"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "cam.yaml"));
}

// An image OpenCV refuses by throwing (a PNM header of 8 x 21111111 pixels), or cannot decode:
// exit 3 naming the file and why.
TEST_F(BadInput, CalibrateNamesAnImageItCannotDecode) {
  for (const std::string& body :
       {std::string("P4\n8 21111111\n\x0e\x05\xd5"), std::string("\x89PNG\r\n\x1a\ngarbage")}) {
    const auto image = dir_ / "shot.pbm";
    {
      std::ofstream f(image, std::ios::binary | std::ios::trunc);
      f << body;
    }
    const auto r =
        testing::run_command(std::string(VG_CALIBRATE_EXE) + " --images " + quote(image.string()) +
                                 " --cols 9 --rows 6 -o " + quote((dir_ / "cam.yaml").string()),
                             dir_);
    EXPECT_EQ(r.code, 3) << r.err;
    EXPECT_NE(r.err.find("cannot read image " + image.string() + ": cannot decode"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "cam.yaml"));
  }
}

TEST_F(BadInput, RecordThatCannotBeWritten) {
  const auto r = testing::run_command(
      std::string(VG_TRACKER_EXE) +
          " --mode mouse6d --source 'synthetic:mouse6d-static?fps=0' --no-dds --quiet "
          "--record /nonexistent/dir/r.jsonl",
      dir_);
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/dir/r.jsonl"), std::string::npos) << r.err;
}

// --fps where the frames have their own times is refused (it would do nothing); a recording
// whose stamps file is damaged is unusable input, naming the file and the line.
TEST_F(BadInput, FpsWhereTheFramesHaveTheirOwnTimesAndDamagedStamps) {
  expect_failure("--mode mouse6d --source 'synthetic:mouse6d-static?frames=2&fps=0' --fps 30", 2,
                 "a synthetic source takes its rate as its fps= parameter");
  const auto seq = dir_ / "seq";
  const auto ok = testing::run_command(
      std::string(VG_TRACKER_EXE) +
          " --mode mouse4d --source 'synthetic:mouse4d-static?frames=2&fps=0' --no-dds --quiet "
          "--record-video " +
          quote(seq.string()),
      dir_);
  ASSERT_EQ(ok.code, 0) << ok.err;
  const std::string source = " --source " + quote((seq / "%06d.png").string());
  expect_failure("--mode mouse4d" + source + " --fps 60", 2,
                 "it is a recording, its frames carry their capture stamps (" +
                     (seq / "frames.csv").string() + ")");
  std::ofstream(seq / "frames.csv") << "index,capture_ns\n0,12\n1,1.5e9\n";
  expect_failure("--mode mouse4d" + source, 3,
                 "frame stamps '" + (seq / "frames.csv").string() +
                     "' line 3: '1,1.5e9' is not 'index,capture_ns' (two integers)");
}

TEST_F(BadInput, CorruptFrameInAnImageSequence) {
  std::filesystem::create_directories(dir_ / "seq");
  const auto seq = dir_ / "seq";
  // Two good frames, then garbage with a .png name.
  const auto ok = testing::run_command(
      std::string(VG_TRACKER_EXE) +
          " --mode mouse4d --source 'synthetic:mouse4d-static?frames=2&fps=0' --no-dds --quiet "
          "--record-video " +
          quote(seq.string()),
      dir_);
  ASSERT_EQ(ok.code, 0) << ok.err;
  std::ofstream(seq / "000002.png") << "not a png";
  std::ofstream(seq / "frames.csv", std::ios::app) << "2,99000000\n";  // a stamp for it
  const auto r = testing::run_command(std::string(VG_TRACKER_EXE) + " --mode mouse4d --source " +
                                          quote((seq / "%06d.png").string()) +
                                          " --no-dds --quiet --record " + quote(record_.string()),
                                      dir_);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("000002.png"), std::string::npos) << r.err;
  // The record holds the two good frames, complete lines only, then the tracker's final
  // status report.
  const std::string text = testing::slurp(record_);
  ASSERT_FALSE(text.empty());
  std::istringstream lines(text);
  int samples = 0;
  std::string line, last_status;
  while (std::getline(lines, line)) {
    if (line.find(R"("topic":"status")") != std::string::npos)
      last_status = line;
    else
      ++samples;
  }
  EXPECT_EQ(samples, 2) << text;
  EXPECT_NE(last_status.find(R"("message":"failed; figures over the whole run")"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.back(), '\n');
}

// Outputs never replace the run's inputs (even with --overwrite); an existing output is
// replaced only with --overwrite. Each case: exit 2, the option and path named, the input
// unchanged.
class OutputsAndInputs : public BadInput {
 protected:
  testing::CommandResult tracker(const std::string& args) {
    return testing::run_command(std::string(VG_TRACKER_EXE) + " " + args + " --no-dds --quiet",
                                dir_);
  }
  // A recording of `frames` synthetic mouse4d frames in dir_/NAME.
  std::filesystem::path recording(const std::string& name, int frames) {
    const auto rec = dir_ / name;
    const auto r =
        tracker("--mode mouse4d --overwrite --source 'synthetic:mouse4d-static?frames=" +
                std::to_string(frames) + "&fps=0' --record-video " + quote(rec.string()));
    EXPECT_EQ(r.code, 0) << r.err;
    return rec;
  }
  void expect_refused(const std::string& args, const std::filesystem::path& input,
                      const std::string& expected) {
    const std::string before = testing::slurp(input);
    const auto r = tracker(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(testing::slurp(input), before) << input << " was changed by " << args;
  }
};

TEST_F(OutputsAndInputs, RecordNamingAnInputIsRefusedEvenWithOverwrite) {
  const std::string cam = write("cam.yaml", kCamera);
  expect_refused("--mode mouse6d --overwrite --camera " + quote(cam) + " --record " + quote(cam),
                 cam, "--record " + cam + ": is the input --camera " + cam);
  const std::string conf = write("c.yaml", "mode: mouse4d\nsource: 'synthetic:mouse4d-static'\n");
  expect_refused("--config " + quote(conf) + " --overwrite --record " + quote(conf), conf,
                 "--record " + conf + ": is the input --config");
  const std::string dev = write("d.yaml", "baseline_mm: 100\n");
  expect_refused(
      "--mode mouse4d --device " + quote(dev) + " --overwrite --preview-dump " + quote(dev), dev,
      "--preview-dump " + dev + ": is the input --device");
  const auto seq = recording("seq", 3);
  const std::string frame = (seq / "000001.png").string();
  expect_refused("--mode mouse4d --overwrite --source " + quote((seq / "%06d.png").string()) +
                     " --record " + quote(frame),
                 frame, "--record " + frame + ": is the input --source " + frame);
  // A hard link to the camera file is the camera file.
  std::filesystem::create_hard_link(cam, dir_ / "link.yaml");
  expect_refused("--mode mouse6d --overwrite --camera " + quote(cam) + " --record " +
                     quote((dir_ / "link.yaml").string()),
                 cam, "is the input --camera");
}

TEST_F(OutputsAndInputs, RecordVideoIntoTheSourcesFolderIsRefused) {
  const auto seq = recording("seq", 3);
  expect_refused(
      "--mode mouse4d --overwrite --source " + quote((seq / "%06d.png").string()) +
          " --record-video " + quote(seq.string()),
      seq / "000000.png",
      "--record-video " + seq.string() + ": would replace 000000.png, the input --source");
}

TEST_F(OutputsAndInputs, AnExistingOutputNeedsOverwrite) {
  const std::string rec = write("old.jsonl", "old\n");
  const std::string src = " --source 'synthetic:mouse4d-static?frames=2&fps=0'";
  expect_refused("--mode mouse4d" + src + " --record " + quote(rec), rec,
                 "--record " + rec + ": exists; give --overwrite to replace it");
  const auto r = tracker("--mode mouse4d" + src + " --record " + quote(rec) + " --overwrite");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(testing::slurp(rec).find("old"), std::string::npos);
}

// A second --record-video into a recording: refused; with --overwrite the old frames go first,
// so the folder is the new recording alone (3 frames, frames.csv of 3 rows).
TEST_F(OutputsAndInputs, RecordVideoIntoAnExistingRecording) {
  const auto rec = recording("rec", 5);
  const std::string again =
      "--mode mouse4d --source 'synthetic:mouse4d-static?frames=3&fps=0' --record-video " +
      quote(rec.string());
  expect_refused(again, rec / "frames.csv",
                 "--record-video " + rec.string() +
                     ": holds 6 files this output writes (000000.png, ...); give --overwrite");
  const auto r = tracker(again + " --overwrite");
  ASSERT_EQ(r.code, 0) << r.err;
  int pngs = 0;
  for (const auto& e : std::filesystem::directory_iterator(rec))
    pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, 3);
  const std::string csv = testing::slurp(rec / "frames.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4) << csv;  // header + 3 frames
}

// An unwritable --preview-dump is refused before the run (not after the whole run).
TEST_F(OutputsAndInputs, PreviewDumpThatCannotBeWrittenIsRefusedAtStart) {
  const auto r =
      tracker("--mode mouse4d --source 'synthetic:mouse4d-static?frames=2&fps=0' --record " +
              quote(record_.string()) + " --preview-dump /nonexistent-vg/p.png");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err,
            "vg-tracker: --preview-dump /nonexistent-vg/p.png: the folder /nonexistent-vg does not "
            "exist\n");
  EXPECT_FALSE(std::filesystem::exists(record_));
}

// A frame of another size mid-sequence (no camera file) kept "tracking" with the pose 0.3 m
// off: the run stops at that frame (exit 3) naming it, like a corrupt frame.
TEST_F(OutputsAndInputs, AFrameOfAnotherSizeStopsTheSequence) {
  const auto seq = recording("seq", 4);
  const auto small = dir_ / "small";
  const auto synth =
      testing::run_command(std::string(VG_SYNTH_EXE) +
                               " -q --scene mouse4d-static --frames 1 --size 320x240 "
                               "--out " +
                               quote(small.string()),
                           dir_);
  ASSERT_EQ(synth.code, 0) << synth.err;
  std::filesystem::copy_file(small / "00000.png", seq / "000002.png",
                             std::filesystem::copy_options::overwrite_existing);
  const auto r = tracker("--mode mouse4d --source " + quote((seq / "%06d.png").string()) +
                         " --record " + quote(record_.string()));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("frame 2 ('" + (seq / "000002.png").string() +
                       "'): it is 320x240, the sequence's first frame 640x480"),
            std::string::npos)
      << r.err;
}

// The other tools' outputs follow the same rule.
TEST_F(OutputsAndInputs, CalibrateNeverReplacesAnImageAndNeedsOverwrite) {
  const std::string shot = write("shot.png", "not really a png");
  auto calibrate = [&](const std::string& out, const std::string& flags) {
    return testing::run_command(std::string(VG_CALIBRATE_EXE) + " --images " +
                                    quote(dir_.string()) + " --cols 9 --rows 6 -o " + quote(out) +
                                    flags,
                                dir_);
  };
  auto r = calibrate(shot, " --overwrite");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("-o " + shot + ": is the input --images"), std::string::npos) << r.err;
  EXPECT_EQ(testing::slurp(shot), "not really a png");
  const std::string cam = write("cam.yaml", kCamera);
  r = calibrate(cam, "");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("-o " + cam + ": exists; give --overwrite"), std::string::npos) << r.err;
  r = calibrate("/nonexistent-vg/cam.yaml", "");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("the folder /nonexistent-vg does not exist"), std::string::npos) << r.err;
}

TEST_F(OutputsAndInputs, MeasureRefusesAnEarlierReportBeforeTheRun) {
  const std::string old = write("mouse4d-report.md", "earlier report\n");
  const auto r = testing::run_command(
      std::string(VG_MEASURE_EXE) + " mouse4d --quick --out " + quote(dir_.string()), dir_);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--out " + old + ": exists; give --overwrite"), std::string::npos) << r.err;
  EXPECT_EQ(testing::slurp(old), "earlier report\n");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "mouse4d-raw.csv"));
}

TEST_F(OutputsAndInputs, SynthIntoAnEarlierRunNeedsOverwriteWhichRemovesItsFrames) {
  const auto out = dir_ / "synth";
  auto synth = [&](int frames, const std::string& flags) {
    return testing::run_command(std::string(VG_SYNTH_EXE) + " -q --scene mouse4d-static --frames " +
                                    std::to_string(frames) + " --out " + quote(out.string()) +
                                    flags,
                                dir_);
  };
  ASSERT_EQ(synth(4, "").code, 0);
  auto r = synth(2, "");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--out " + out.string() + ": holds 6 files this output writes"),
            std::string::npos)
      << r.err;
  r = synth(2, " --overwrite");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out / "00001.png"));
  EXPECT_FALSE(std::filesystem::exists(out / "00002.png"));  // the earlier run's
  const std::string truth = testing::slurp(out / "truth.jsonl");
  EXPECT_EQ(std::count(truth.begin(), truth.end(), '\n'), 2);
}

}  // namespace
}  // namespace vg::app
