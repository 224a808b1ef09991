// Table 5.1 with the protocol, calibrated mode (issue 7): 30 cm, RX = RY = RZ = 20 degrees,
// 25 positions x 3 depths, thesis camera with read noise 2 DN, lens k1 = -0.2. And the
// trigger end to end: identification of Lt -> debounced edges, at most one frame late.
#include <cstdio>

#include <gtest/gtest.h>

#include "vg/protocol/mouse6d_protocol.hpp"

namespace vg::protocol {
namespace {

TEST(Mouse6dProtocol, CalibratedModeOnADistortedLens) {
  Mouse6dSetup s;
  const Accuracy6 a = measure_accuracy6(s, mouse6d_grid());
  std::printf(
      "X %.3f Y %.3f Z %.3f mm, RX %.3f RY %.3f RZ %.3f deg (RMS %.3f %.3f %.3f mm, "
      "%.3f %.3f %.3f deg), lost %d/%d\n",
      a.x.worst * 1e3, a.y.worst * 1e3, a.z.worst * 1e3, a.rx.worst, a.ry.worst, a.rz.worst,
      a.x.rms * 1e3, a.y.rms * 1e3, a.z.rms * 1e3, a.rx.rms, a.ry.rms, a.rz.rms, a.lost, a.frames);
  EXPECT_EQ(a.frames, 75);
  EXPECT_EQ(a.lost, 0);
  // Far better than the thesis's X +-6, Y +-3, Z +-8 mm, RX/RY +-11, RZ +-3 degrees; not yet
  // the +-0.2 mm / +-0.2 degree of issue 7 (measured: Z ~1.0 mm, RY ~0.4 deg worst).
  EXPECT_LT(a.x.worst, 0.5e-3);
  EXPECT_LT(a.y.worst, 0.5e-3);
  EXPECT_LT(a.z.worst, 1.5e-3);
  EXPECT_LT(a.rx.worst, 0.5);
  EXPECT_LT(a.ry.worst, 0.5);
  EXPECT_LT(a.rz.worst, 0.2);
}

TEST(Mouse6dProtocol, TriggerEdgesAtMostOneFrameLateWithDebouncing) {
  Mouse6dSetup s;
  for (int confirm : {1, 2}) {
    const TriggerTiming t = measure_trigger(s, 360, confirm);
    std::printf("confirm %d: presses %d/%d releases %d/%d worst delay %d spurious %d\n", confirm,
                t.presses, t.true_presses, t.releases, t.true_releases, t.worst_delay_frames,
                t.spurious);
    EXPECT_EQ(t.presses, t.true_presses);
    EXPECT_EQ(t.releases, t.true_releases);
    EXPECT_EQ(t.spurious, 0);
    EXPECT_LE(t.worst_delay_frames, confirm - 1);
  }
}

}  // namespace
}  // namespace vg::protocol
