// Issue 4 "what it must show": on the thesis camera (640x480, 37 deg, read noise 2 DN) at 1 m,
// calibrated model on a k1 = -0.2 lens: X, Y within +-0.25 mm worst case, Z within +-1 mm, roll
// within +-0.1 deg; range at least 13.5 cm to 3 m. A few hundred rendered frames.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "vg/protocol/mouse4d_protocol.hpp"

namespace vg::protocol {
namespace {

Mouse4dSetup setup(Lens lens, Pose4ModelKind model) {
  Mouse4dSetup s;
  s.lens = lens;
  s.model = model;
  return s;
}

void print(const char* what, const Accuracy4& a) {
  std::printf("%s: X %.3f Y %.3f Z %.3f mm (RMS %.3f %.3f %.3f), roll %.4f deg, lost %d/%d\n", what,
              a.x.worst * 1e3, a.y.worst * 1e3, a.z.worst * 1e3, a.x.rms * 1e3, a.y.rms * 1e3,
              a.z.rms * 1e3, a.roll.worst, a.lost, a.frames);
}

TEST(Mouse4dProtocol, CalibratedModelOnADistortedLensMeetsTheTargetsAt1m) {
  const Mouse4dSetup s = setup(Lens::Distorted, Pose4ModelKind::Calibrated);
  const Accuracy4 pos = measure_accuracy(s, accuracy_grid({1.0}, 0.0, 4));
  print("calibrated, k1=-0.2, roll 0", pos);
  EXPECT_EQ(pos.lost, 0);
  EXPECT_EQ(pos.frames, 100);
  EXPECT_LE(pos.x.worst, 0.25e-3);
  EXPECT_LE(pos.y.worst, 0.25e-3);
  EXPECT_LE(pos.z.worst, 1.0e-3);
  const Accuracy4 rot = measure_accuracy(s, accuracy_grid({1.0}, 30.0, 4));
  print("calibrated, k1=-0.2, roll 30", rot);
  EXPECT_EQ(rot.lost, 0);
  EXPECT_LE(rot.roll.worst, 0.1);
  EXPECT_LE(rot.x.worst, 0.25e-3);
  EXPECT_LE(rot.y.worst, 0.25e-3);
}

TEST(Mouse4dProtocol, TheThesisModelNeedsAnIdealLens) {
  const Accuracy4 ideal =
      measure_accuracy(setup(Lens::Ideal, Pose4ModelKind::Thesis), accuracy_grid({1.0}, 0.0, 1));
  print("thesis model, ideal lens", ideal);
  EXPECT_LE(ideal.x.worst, 0.3e-3);
  EXPECT_LE(ideal.z.worst, 1.5e-3);
  const Accuracy4 bent = measure_accuracy(setup(Lens::Distorted, Pose4ModelKind::Thesis),
                                          accuracy_grid({1.0}, 0.0, 1));
  print("thesis model, k1=-0.2", bent);
  // Barrel distortion shrinks the off-centre baselines: Z centimetres too far, X/Y millimetres.
  EXPECT_GT(bent.z.worst, 10e-3);
  EXPECT_GT(bent.x.worst, 1e-3);
  EXPECT_LT(bent.z_centred.worst, 2e-3);  // at the centre distortion barely matters
}

TEST(Mouse4dProtocol, RangeCoversAtLeast135mmTo3m) {
  const Mouse4dSetup s = setup(Lens::Distorted, Pose4ModelKind::Calibrated);
  // At 13.5 cm the 100 mm baseline fits the 37-degree view only along the image diagonal.
  const double diagonal_deg = std::atan2(480.0, 640.0) * 180 / std::numbers::pi;
  for (const auto& [z, roll] : {std::pair{0.135, diagonal_deg}, std::pair{0.2, 0.0},
                                std::pair{2.0, 0.0}, std::pair{3.0, 0.0}}) {
    synth::GridSpec g = accuracy_grid({z}, roll, 3);
    g.points = 1;
    const Accuracy4 a = measure_accuracy(s, g);
    EXPECT_EQ(a.lost, 0) << z;
    EXPECT_LE(a.z.worst, 0.01 * z) << z;
  }
}

TEST(Mouse4dProtocol, StaticDeviceJittersBelowATenthOfAMillimetreLaterally) {
  const Jitter4 j =
      measure_jitter(setup(Lens::Distorted, Pose4ModelKind::Calibrated), {0.0, 0.0, 1.0}, 100);
  std::printf("jitter std X %.4f Y %.4f Z %.4f mm roll %.4f deg; p-p Z %.4f mm\n", j.x.std * 1e3,
              j.y.std * 1e3, j.z.std * 1e3, j.roll.std, j.z.peak_to_peak * 1e3);
  EXPECT_EQ(j.lost, 0);
  EXPECT_EQ(j.x.count, 100);
  EXPECT_LT(j.x.std, 0.05e-3);
  EXPECT_LT(j.y.std, 0.05e-3);
  EXPECT_LT(j.z.std, 0.5e-3);
  EXPECT_GT(j.z.std, 0.0);  // the sensor noise is really there
}

TEST(Mouse4dProtocol, LedLikeDistractorMeansLostNeverAWrongPose) {
  for (const Susceptibility& c :
       measure_susceptibility(setup(Lens::Distorted, Pose4ModelKind::Calibrated))) {
    std::printf("%-28s tracked %d/%d wrong %d\n", c.condition.c_str(), c.tracked, c.frames,
                c.wrong);
    EXPECT_EQ(c.wrong, 0) << c.condition;
    if (c.condition.find("LED-like") == std::string::npos) {
      EXPECT_EQ(c.tracked, c.frames) << c.condition;
    }
  }
}

}  // namespace
}  // namespace vg::protocol
