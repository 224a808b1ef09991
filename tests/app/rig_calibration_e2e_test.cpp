// The rig end to end: vg-synth --rig 3 renders one device from three cameras, a vg-tracker per
// camera records its observations, vg-calibrate extrinsics solves the rig; its camera poses
// against the rig vg-synth rendered (within 1 mm and 0.05 degrees, docs/tracker.md).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include <unistd.h>

#include <Eigen/Geometry>

#include "rig_records.hpp"
#include "run_command.hpp"
#include "vg/camera/rig_file.hpp"

namespace vg::app {
namespace {

using testing::quote;
using testing::run_command;

class RigCalibrationE2E : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Once for the suite (no test is running yet: not scratch_dir_for_test).
    dir_ = new std::filesystem::path(std::filesystem::temp_directory_path() /
                                     ("vg-rig-e2e-" + std::to_string(::getpid())));
    std::filesystem::create_directories(*dir_);
    ASSERT_TRUE(testing::render_and_track(*dir_, 3, "--frames 300", false));
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete dir_;
  }
  static std::string records() {
    std::string s;
    for (int k = 0; k < 3; ++k)
      s += " " + quote((*dir_ / ("cam" + std::to_string(k) + ".jsonl")).string());
    return s;
  }
  static std::filesystem::path* dir_;
};
std::filesystem::path* RigCalibrationE2E::dir_ = nullptr;

TEST_F(RigCalibrationE2E, RecoveredCameraPosesMatchTheRenderedRig) {
  const auto out = *dir_ / "solved.yaml";
  const auto r = run_command(std::string(VG_CALIBRATE_EXE) + " extrinsics --match frame" +
                                 records() + " -o " + quote(out.string()),
                             *dir_);
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  std::printf("%s", r.out.c_str());
  const camera::RigFile solved = camera::read_rig_file(out.string());
  const camera::RigFile truth = camera::read_rig_file((*dir_ / "rig" / "rig.yaml").string());
  ASSERT_EQ(solved.cameras.size(), 3u);
  EXPECT_EQ(solved.frame, "cam0");
  const camera::RigCameraPose& t0 = *truth.find("cam0");
  double worst_mm = 0, worst_deg = 0;
  for (const auto& c : solved.cameras) {
    const camera::RigCameraPose& t = *truth.find(c.id);
    // The true pose of camera k in camera 0's frame: T_w0^-1 T_wk.
    const Eigen::Matrix3d r0k = t0.rotation.transpose() * t.rotation;
    const Eigen::Vector3d p0k = t0.rotation.transpose() * (t.position_m - t0.position_m);
    const double mm = 1000 * (c.position_m - p0k).norm();
    const double deg =
        Eigen::AngleAxisd(r0k.transpose() * c.rotation).angle() * 180 / std::numbers::pi;
    std::printf("%s: position off by %.4f mm, rotation by %.5f deg (%.1f mm from cam0)\n",
                c.id.c_str(), mm, deg, 1000 * p0k.norm());
    worst_mm = std::max(worst_mm, mm);
    worst_deg = std::max(worst_deg, deg);
  }
  EXPECT_LT(worst_mm, 1.0);
  EXPECT_LT(worst_deg, 0.05);
}

TEST_F(RigCalibrationE2E, TooLittleOverlapIsRefused) {
  const auto out = *dir_ / "refused.yaml";
  const auto r = run_command(std::string(VG_CALIBRATE_EXE) + " extrinsics --match frame" +
                                 records() + " --min-instants 5000 -o " + quote(out.string()),
                             *dir_);
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_NE(r.err.find("camera cam1 sees the device at the same time as cam0 at "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("instants, 5000 needed"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(RigCalibrationE2E, RecordsWithoutObservationsAreAnInputError) {
  const auto plain = *dir_ / "plain.jsonl";
  const auto t =
      run_command(std::string(VG_TRACKER_EXE) +
                      " --mode mouse6d --source 'synthetic:mouse6d-static?frames=5&fps=0' "
                      "--no-dds --quiet --record " +
                      quote(plain.string()),
                  *dir_);
  ASSERT_EQ(t.code, 0) << t.err;
  const auto r =
      run_command(std::string(VG_CALIBRATE_EXE) + " extrinsics " + quote(plain.string()) + " -o " +
                      quote((*dir_ / "none.yaml").string()),
                  *dir_);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("no observation6 samples in the records"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace vg::app
