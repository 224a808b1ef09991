// --preview under Xvfb: the window opens and runs, and --preview-dump saves what it shows
// (the image with target circles, LED labels and pose axes drawn in colour).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "run_command.hpp"

namespace vg::app {
namespace {

using testing::quote;

TEST(TrackerPreview, WindowUnderXvfbAndDumpShowsTheOverlay) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no X display (run under xvfb-run)";
  const auto dir = testing::scratch_dir_for_test("vg-preview");
  const auto png = dir / "preview.png";
  const auto r = testing::run_command(
      std::string(VG_TRACKER_EXE) +
          " --mode mouse6d --source 'synthetic:mouse6d-static?frames=20&fps=0' --no-dds --quiet "
          "--preview --preview-dump " +
          quote(png.string()),
      dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const cv::Mat img = cv::imread(png.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 640);
  // Count strongly coloured pixels (the overlay; the camera image itself is grey).
  cv::Mat hsv;
  cv::cvtColor(img, hsv, cv::COLOR_BGR2HSV);
  cv::Mat saturated;
  cv::inRange(hsv, cv::Scalar(0, 150, 100), cv::Scalar(180, 255, 255), saturated);
  EXPECT_GT(cv::countNonZero(saturated), 200);
  // A screenshot of the X screen, when ImageMagick's import is there.
  if (std::system("command -v import >/dev/null 2>&1") == 0) {
    const auto shot = dir / "screen.png";
    testing::run_command("import -window root " + quote(shot.string()), dir);
    EXPECT_TRUE(std::filesystem::exists(shot));
  }
  std::filesystem::remove_all(dir);
}

TEST(TrackerPreview, WithoutDisplayItIsAClearError) {
  const auto dir = testing::scratch_dir_for_test("vg-preview-nd");
  const auto r = testing::run_command(
      "env -u DISPLAY " + std::string(VG_TRACKER_EXE) +
          " --mode mouse6d --source 'synthetic:mouse6d-static?frames=5&fps=0' --no-dds --preview",
      dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--preview needs an X display"), std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vg::app
