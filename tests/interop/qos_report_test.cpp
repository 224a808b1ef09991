// vg-echo and vg-tracker name an endpoint of another process they cannot match (incompatible
// QoS): policy, topic, both settings and the remote, on stderr and in their summary / status.
// The other side is vg_dds_test_peer with a QoS the project's profiles do not have.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "child_process.hpp"
#include "run_command.hpp"

namespace vg::app {
namespace {

using ::testing::HasSubstr;
using testing::quote;

std::string domain() {
  const char* d = std::getenv("VG_TEST_DOMAIN");
  return d ? d : std::to_string(VG_TEST_DOMAIN_DEFAULT);
}

TEST(QosReport, EchoNamesAScreenWriterItCannotMatch) {
  const auto dir = testing::scratch_dir_for_test("vg-interop");
  // Volatile: the screen readers request transient local.
  dds::test::ChildProcess peer({VG_DDS_PEER_EXE, "screen-volatile", "odd"});
  const auto r = testing::run_command(
      std::string(VG_ECHO_EXE) + " --domain " + domain() + " --duration 3 --no-status", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("vg-echo: DDS: vg/screen: incompatible QoS Durability: this reader "
                               "requests transient local durability; not matched: writer "));
  EXPECT_THAT(r.err, HasSubstr("(Eclipse Cyclone DDS; offers volatile durability)"));
  EXPECT_THAT(r.err, HasSubstr("vg-echo: 0 samples; incompatible QoS (writers not matched): "
                               "vg/screen Durability\n"));
  std::printf("%s", r.err.c_str());
  std::filesystem::remove_all(dir);
}

TEST(QosReport, TrackerNamesAPoseReaderItCannotMatchOnStderrAndInItsStatus) {
  const auto dir = testing::scratch_dir_for_test("vg-interop");
  const auto rec = dir / "record.jsonl";
  // Reliable: the pose writers offer best effort.
  dds::test::ChildProcess peer({VG_DDS_PEER_EXE, "read-reliable"});
  const auto r = testing::run_command(
      std::string(VG_TRACKER_EXE) + " --mode mouse6d --domain " + domain() +
          " --source 'synthetic:mouse6d-lissajous?frames=150' --quiet --record " +
          quote(rec.string()),
      dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("vg-tracker: DDS: vg/pose6: incompatible QoS Reliability: this "
                               "writer offers best effort; not matched: reader "));
  EXPECT_THAT(r.err, HasSubstr("(Eclipse Cyclone DDS; requests reliable)"));
  int naming = 0;
  std::ifstream in(rec);
  for (std::string line; std::getline(in, line);) {
    const auto j = nlohmann::json::parse(line);
    if (j["topic"] == "status" &&
        j["message"].get<std::string>().find("incompatible QoS: vg/pose6 Reliability") !=
            std::string::npos)
      ++naming;
  }
  EXPECT_GE(naming, 1) << "no status message names the incompatible QoS";
  std::printf("%s%d status line(s) name it\n", r.err.c_str(), naming);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vg::app
