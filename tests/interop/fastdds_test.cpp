// Vision Graph and Fast DDS (eProsima, from Debian) on loopback, with the shipped profiles
// (config/cyclonedds-loopback.xml, config/fastdds-loopback.xml): vg_fastdds_probe, built from
// idl/vg_topics.idl by fastddsgen, reads vg-tracker's poses and notices the tracker vanish,
// and its default-QoS writer reaches vg-echo. Skipped when Fast DDS is not installed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <time.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "child_process.hpp"
#include "interop_support.hpp"
#include "run_command.hpp"

namespace vg::app {
namespace {

using ::testing::HasSubstr;

using interop::domain;
using interop::now_ns;

// The probe's path, with the Fast DDS profile in the environment; empty without Fast DDS.
std::string probe() {
#ifdef VG_FASTDDS_PROBE_EXE
  return interop::with_loopback_profile(VG_FASTDDS_PROBE_EXE);
#else
  return "";
#endif
}

// One "WORD T ..." line of the probe: the word and the monotonic stamp.
struct Event {
  std::string word;
  long long t{0};
  std::string rest;
};
Event parse(const std::string& line) {
  std::istringstream in(line);
  Event e;
  in >> e.word >> e.t;
  std::getline(in, e.rest);
  return e;
}

TEST(FastDds, AReaderGetsTheTrackersPosesAndNoticesTheTrackerVanishWithin2s) {
  const std::string exe = probe();
  if (exe.empty())
    GTEST_SKIP() << "Fast DDS is not installed (apt-get install libfastrtps-dev fastddsgen): "
                    "nothing checked";
  dds::test::ChildProcess reader({exe, "read", "12"});
  const Event start = parse(reader.read_line().value_or(""));
  ASSERT_EQ(start.word, "start");
  dds::test::ChildProcess tracker({VG_TRACKER_EXE, "--mode", "mouse6d", "--domain", domain(),
                                   "--source", "synthetic:mouse6d-lissajous?loop=1", "--quiet",
                                   "--duration", "20"});
  const long long tracker_started = now_ns();
  Event first, matched;
  while (first.word != "sample") {
    const auto line = reader.read_line();
    ASSERT_TRUE(line.has_value()) << "the Fast DDS reader got no pose from vg-tracker";
    const Event e = parse(*line);
    if (e.word == "matched") matched = e;
    if (e.word == "sample") first = e;
  }
  EXPECT_THAT(first.rest, HasSubstr(" mouse6d"));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  tracker.kill(SIGKILL);  // no goodbye: only its participant's lease tells the reader
  const long long killed = now_ns();
  tracker.wait();
  Event gone;
  long long count = -1;
  for (auto line = reader.read_line(); line; line = reader.read_line()) {
    const Event e = parse(*line);
    if (e.word == "participant-gone" && gone.word.empty()) gone = e;
    if (e.word == "count") count = e.t;
  }
  EXPECT_GT(count, 0);
  ASSERT_EQ(gone.word, "participant-gone") << "the Fast DDS reader never noticed the tracker go";
  const double gone_ms = static_cast<double>(gone.t - killed) / 1e6;
  EXPECT_LT(gone_ms, 2000);
  std::printf(
      "Fast DDS reader: first pose %.0f ms after vg-tracker started (frame%s), %lld poses; "
      "tracker's SIGKILL noticed after %.0f ms\n",
      static_cast<double>(first.t - tracker_started) / 1e6, first.rest.c_str(), count, gone_ms);
}

// Every pose the Fast DDS reader gets equals, field by field and bit for bit, the line of the
// same frame in vg-tracker's record (what vg-echo prints, docs/design.md 6): device, capture
// stamp, state, position, quaternion, Euler angles, LEDs, reprojection error.
TEST(FastDds, AReadersPosesAreTheTrackersRecordFieldByField) {
  const std::string exe = probe();
  if (exe.empty())
    GTEST_SKIP() << "Fast DDS is not installed (apt-get install libfastrtps-dev fastddsgen): "
                    "nothing checked";
  const auto dir = testing::scratch_dir_for_test("vg-fastdds");
  const auto rec = dir / "record.jsonl";
  dds::test::ChildProcess reader({exe, "dump", "8"});
  ASSERT_EQ(parse(reader.read_line().value_or("")).word, "start");
  const auto r = testing::run_command(
      std::string(VG_TRACKER_EXE) + " --mode mouse6d --domain " + domain() +
          " --source 'synthetic:mouse6d-lissajous?frames=180' --quiet --record " +
          testing::quote(rec.string()),
      dir);
  ASSERT_EQ(r.code, 0) << r.err;
  std::map<long long, nlohmann::json> recorded;
  std::ifstream in(rec);
  for (std::string line; std::getline(in, line);) {
    auto j = nlohmann::json::parse(line);
    const long long frame = j["frame"].get<long long>();
    if (j["topic"] == "pose6") recorded[frame] = std::move(j);
  }
  int compared = 0, lost = 0;
  for (auto line = reader.read_line(); line && line->rfind("count", 0) != 0;
       line = reader.read_line()) {
    if (line->rfind("pose6 ", 0) != 0) continue;  // "matched T"
    std::istringstream f(*line);
    std::string topic, device;
    long long frame = 0, capture = 0;
    int state = -1;
    std::array<double, 10> v{};
    unsigned leds = 0;
    double reproj = 0;
    f >> topic >> device >> frame >> capture >> state;
    for (double& x : v) f >> x;
    f >> leds >> reproj;
    ASSERT_TRUE(f) << *line;
    const auto it = recorded.find(frame);
    ASSERT_NE(it, recorded.end()) << "not in the record: " << *line;
    const auto& j = it->second;
    EXPECT_EQ(device, j["device"]);
    EXPECT_EQ(capture, j["stamp_ns"].get<long long>());
    if (state != 0) {  // not TRACKING: the record has no pose fields
      ++lost;
      EXPECT_NE(j["state"], "tracking") << *line;
      continue;
    }
    EXPECT_EQ(j["state"], "tracking");
    const auto p = j["position_m"].get<std::array<double, 3>>();
    const auto q = j["quaternion_wxyz"].get<std::array<double, 4>>();
    const auto e = j["euler_deg"].get<std::array<double, 3>>();
    EXPECT_EQ((std::array<double, 3>{v[0], v[1], v[2]}), p) << *line;
    EXPECT_EQ((std::array<double, 4>{v[3], v[4], v[5], v[6]}), q) << *line;
    EXPECT_EQ((std::array<double, 3>{v[7], v[8], v[9]}), e) << *line;
    EXPECT_EQ(leds, j["leds"].get<unsigned>());
    if (j.contains("reproj_px")) {
      EXPECT_EQ(reproj, j["reproj_px"].get<double>()) << *line;
    }
    ++compared;
  }
  EXPECT_GE(compared + lost, 60) << "fewer than 60 of " << recorded.size() << " poses arrived";
  EXPECT_GT(compared, 0);
  std::printf(
      "Fast DDS reader: %d poses equal to the record field by field (+%d not tracking) of "
      "%zu recorded\n",
      compared, lost, recorded.size());
  std::filesystem::remove_all(dir);
}

TEST(FastDds, ADefaultQosWriterReachesVgEcho) {
  const std::string exe = probe();
  if (exe.empty())
    GTEST_SKIP() << "Fast DDS is not installed (apt-get install libfastrtps-dev fastddsgen): "
                    "nothing checked";
  const auto dir = testing::scratch_dir_for_test("vg-fastdds");
  dds::test::ChildProcess writer({exe, "write", "6"});
  const auto r = testing::run_command(
      std::string(VG_ECHO_EXE) + " --domain " + domain() + " --duration 4 --no-status", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.err, ::testing::Not(HasSubstr("incompatible")));
  int received = 0;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    const auto j = nlohmann::json::parse(line);
    ASSERT_EQ(j["device"], "fastdds") << line;
    EXPECT_EQ(j["topic"], "pose6");
    EXPECT_EQ(j["state"], "tracking");
    EXPECT_EQ(j["position_m"], nlohmann::json::parse("[0.01,-0.02,0.5]"));
    EXPECT_EQ(j["quaternion_wxyz"], nlohmann::json::parse("[1.0,0.0,0.0,0.0]"));
    EXPECT_EQ(j["leds"], 5);
    ++received;
  }
  EXPECT_GE(received, 50) << r.err;  // 50 Hz for about 3 s after discovery
  std::printf("vg-echo received %d samples from the Fast DDS default-QoS writer\n", received);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vg::app
