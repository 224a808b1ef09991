// vg-ros2-bridge's command line: a bad frame id or option is refused naming it (exit 2).
#include <gtest/gtest.h>

#include "run_command.hpp"

namespace vg::app {
namespace {

TEST(Ros2BridgeCli, BadFrameIdsAndOptionsAreRefusedNamingTheValue) {
  const auto dir = testing::scratch_dir_for_test("vg-ros2-cli");
  const std::string exe = VG_ROS2_BRIDGE_EXE;
  struct Case {
    std::string args, message;
  };
  for (const Case& c : {Case{"--frame-id /map", "--frame-id: '/map': a leading '/'"},
                        Case{"--cursor-frame-id 'a b'", "--cursor-frame-id: 'a b': only letters"},
                        Case{"--frame-id ''", "--frame-id: '': empty frame id"},
                        Case{"--domain 999", "--domain: Value 999 not in range 0 to 232"},
                        Case{"--clock utc", "--clock: utc not in {monotonic,realtime}"},
                        Case{"--duration -1", "--duration"}, Case{"--bogus", "--bogus"}}) {
    const auto r = testing::run_command(exe + " " + c.args, dir);
    EXPECT_EQ(r.code, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
  }
  EXPECT_EQ(testing::run_command(exe + " --help", dir).code, 0);
}

}  // namespace
}  // namespace vg::app
