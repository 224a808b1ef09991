// A second process receives over DDS (loopback config, this test's own domain) the samples
// vg-tracker records: vg-echo's JSONL is compared with the tracker's record.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "jsonl_lines.hpp"
#include "run_command.hpp"

namespace vg::app {
namespace {

using nlohmann::json;
using testing::quote;
using testing::read_jsonl;

TEST(TrackerDds, SecondProcessReceivesTheRecordedSamples) {
  const char* domain_env = std::getenv("VG_TEST_DOMAIN");
  const std::string domain = domain_env ? domain_env : std::to_string(VG_TEST_DOMAIN_DEFAULT);
  const auto dir = testing::scratch_dir_for_test("vg-dds-e2e");
  const auto rec = dir / "record.jsonl", echo = dir / "echo.jsonl";
  const std::string echo_cmd = std::string(VG_ECHO_EXE) + " --domain " + domain +
                               " --duration 20 >" + quote(echo.string()) + " 2>" +
                               quote((dir / "echo.err").string());
  const std::string tracker_cmd = std::string(VG_TRACKER_EXE) + " --mode mouse6d --domain " +
                                  domain +
                                  " --source 'synthetic:mouse6d-lissajous?frames=150' "
                                  "--publish-observations --quiet --record " +
                                  quote(rec.string());
  // vg-echo first (discovery), the tracker publishing at 60 fps, then stop vg-echo.
  const auto r =
      testing::run_command("sh -c " + quote(echo_cmd + " & e=$!; sleep 1; " + tracker_cmd +
                                            "; t=$?; sleep 0.5; kill -INT $e; wait $e; exit $t"),
                           dir);
  ASSERT_EQ(r.code, 0) << r.err << testing::slurp(dir / "echo.err");

  std::map<std::pair<std::string, std::int64_t>, json> recorded;
  for (auto j : read_jsonl(rec)) recorded[{j["topic"], j["frame"]}] = j;
  const auto received = read_jsonl(echo);
  int matched = 0, status = 0, triggers_recorded = 0, triggers_received = 0;
  int observations_recorded = 0, observations_received = 0, poses_recorded = 0;
  for (const auto& [key, j] : recorded) {
    triggers_recorded += key.first == "trigger";
    observations_recorded += key.first == "observation6";
    poses_recorded += key.first == "pose6";
  }
  for (auto j : received) {
    if (j["topic"] == "status") {
      ++status;
      continue;
    }
    EXPECT_GT(j["received_ns"].get<std::int64_t>(), j["stamp_ns"].get<std::int64_t>());
    const auto it = recorded.find({j["topic"], j["frame"]});
    ASSERT_NE(it, recorded.end()) << "received a sample that was not recorded: " << j.dump();
    triggers_received += j["topic"] == "trigger";
    observations_received += j["topic"] == "observation6";
    for (const char* field :
         {"state", "position_m", "quaternion_wxyz", "euler_deg", "pressed", "camera", "points"})
      if (it->second.contains(field)) {
        EXPECT_EQ(j[field], it->second[field]) << field;
      }
    ++matched;
  }
  std::printf(
      "recorded %zu samples, received %d of them over DDS (+%d status); observation6 %d of %d\n",
      recorded.size(), matched, status, observations_received, observations_recorded);
  // Best-effort pose topic on loopback: allow for the samples sent before discovery finished.
  EXPECT_GE(matched, static_cast<int>(recorded.size() * 8 / 10));
  EXPECT_GE(status, 1);
  EXPECT_GE(triggers_received, triggers_recorded - 1);
  // One observation per frame beside its pose. The paced synthetic camera is a live source: a
  // tracker that falls behind takes the newest frame, so a loaded machine processes fewer than
  // the 150 frames.
  EXPECT_EQ(observations_recorded, poses_recorded);
  EXPECT_GE(poses_recorded, 100);
  EXPECT_GE(observations_received, observations_recorded * 8 / 10);
  std::filesystem::remove_all(dir);
}

// vg-echo's start-up line names the topics it subscribes to: observation6 too, status only
// without --no-status.
TEST(EchoCli, TheStartLineNamesTheTopicsSubscribed) {
  const char* domain_env = std::getenv("VG_TEST_DOMAIN");
  const std::string domain = domain_env ? domain_env : std::to_string(VG_TEST_DOMAIN_DEFAULT);
  const auto dir = testing::scratch_dir_for_test("vg-echo-topics");
  const std::string echo = std::string(VG_ECHO_EXE) + " --domain " + domain + " --duration 0.1";
  const auto all = testing::run_command(echo, dir);
  EXPECT_EQ(all.code, 0) << all.err;
  EXPECT_NE(all.err.find("listening on domain " + domain +
                         " (pose6,pose4,trigger,cursor,screen,observation6,status)"),
            std::string::npos)
      << all.err;
  const auto no_status = testing::run_command(echo + " --no-status", dir);
  EXPECT_EQ(no_status.code, 0) << no_status.err;
  EXPECT_NE(no_status.err.find("listening on domain " + domain +
                               " (pose6,pose4,trigger,cursor,screen,observation6)\n"),
            std::string::npos)
      << no_status.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vg::app
