// vg-tracker --self-calibrate: the 6-DOF mouse moving in front of a k1 = -0.2 lens (vg-synth's
// mouse6d-lissajous, 400 frames, its camera.yaml the truth) calibrates the lens from the LED
// pattern alone, writes the camera file and draws the coverage in the preview; too short a run
// writes nothing and says what to do (exit 4); the options it does not go with are refused.
#include <gtest/gtest.h>

#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "run_command.hpp"
#include "vg/camera/camera_file.hpp"

namespace vg::app {
namespace {

using testing::quote;

std::filesystem::path rendered(const std::filesystem::path& dir, int frames) {
  const auto r = testing::run_command(std::string(VG_SYNTH_EXE) +
                                          " --scene mouse6d-lissajous --k1 -0.2 --frames " +
                                          std::to_string(frames) + " --out " + quote(dir.string()),
                                      dir.parent_path());
  EXPECT_EQ(r.code, 0) << r.err;
  return dir;
}

std::string tracker(const std::filesystem::path& frames, const std::string& args,
                    const std::string& mode = "mouse6d") {
  return std::string(VG_TRACKER_EXE) + " --mode " + mode + " --no-dds --source " +
         quote((frames / "%05d.png").string()) + " " + args;
}

TEST(SelfCalibrationE2E, TheLensFromThePatternMovingThenTrackingWithIt) {
  const auto dir = testing::scratch_dir_for_test("vg-selfcal");
  const auto frames = rendered(dir / "frames", 400);
  const auto out = dir / "self.yaml";
  const auto preview = dir / "preview.png";
  const auto r =
      testing::run_command(tracker(frames, "--self-calibrate " + quote(out.string()) +
                                               " --preview-dump " + quote(preview.string())),
                           dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("vg-tracker: self-calibration: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("wrote " + out.string()), std::string::npos) << r.err;
  const camera::CameraModel truth = camera::read_camera_file((frames / "camera.yaml").string());
  const camera::CameraModel m = camera::read_camera_file(out.string());
  std::printf("self-calibrated fx %.2f fy %.2f cx %.2f cy %.2f k1 %.4f (truth fx %.2f k1 %.2f)\n",
              m.fx(), m.fy(), m.cx(), m.cy(), m.distortion()[0], truth.fx(), truth.distortion()[0]);
  EXPECT_NEAR(m.fx() / truth.fx(), 1.0, 0.005);
  EXPECT_NEAR(m.fy() / truth.fy(), 1.0, 0.005);
  EXPECT_NEAR(m.cx(), truth.cx(), 2.0);
  EXPECT_NEAR(m.cy(), truth.cy(), 2.0);
  EXPECT_NEAR(m.distortion()[0], truth.distortion()[0], 0.01);
  // The preview: the coverage grid tints the cells the pattern went through (green).
  const cv::Mat p = cv::imread(preview.string());
  ASSERT_FALSE(p.empty());
  int green = 0;
  for (int y = 0; y < p.rows; y += 4)
    for (int x = 0; x < p.cols; x += 4) {
      const cv::Vec3b c = p.at<cv::Vec3b>(y, x);
      green += c[1] > c[0] + 20 && c[1] > c[2] + 20;
    }
  EXPECT_GT(green, p.rows * p.cols / 16 / 4) << "a quarter of the image tinted at least";
  // The camera file it wrote is one vg-tracker takes.
  const auto again = testing::run_command(tracker(frames, "--camera " + quote(out.string())), dir);
  EXPECT_EQ(again.code, 0) << again.err;
  std::filesystem::remove_all(dir);
}

TEST(SelfCalibrationE2E, TooFewViewsWritesNothingAndSaysWhatToDo) {
  const auto dir = testing::scratch_dir_for_test("vg-selfcal");
  const auto frames = rendered(dir / "frames", 8);
  const auto out = dir / "self.yaml";
  const auto r =
      testing::run_command(tracker(frames, "--self-calibrate " + quote(out.string())), dir);
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_NE(r.err.find("frames show the whole pattern (12 needed): move the 6-DOF mouse"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  std::filesystem::remove_all(dir);
}

TEST(SelfCalibrationE2E, WhatItDoesNotGoWithIsRefused) {
  const auto dir = testing::scratch_dir_for_test("vg-selfcal");
  const auto frames = rendered(dir / "frames", 2);
  const std::string self = " --self-calibrate " + quote((dir / "self.yaml").string());
  const struct {
    std::string args, message, mode = "mouse6d";
  } cases[] = {
      {"--camera " + quote((frames / "camera.yaml").string()) + self,
       "it does not go with --camera"},
      {"--publish-observations" + self, "it does not go with --publish-observations"},
      {self, "--self-calibrate (config key self_calibrate) does nothing in laser", "laser"},
  };
  for (const auto& c : cases) {
    const auto r = testing::run_command(tracker(frames, c.args, c.mode), dir);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
  }
  // An existing camera file is not replaced without --overwrite.
  const auto existing = dir / "existing.yaml";
  std::filesystem::copy_file(frames / "camera.yaml", existing);
  const auto r =
      testing::run_command(tracker(frames, "--self-calibrate " + quote(existing.string())), dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("exists; give --overwrite"), std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vg::app
