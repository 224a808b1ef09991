// vg-dds-echo, the subscriber that prints what it receives, run as a separate process.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "child_process.hpp"
#include "vg/dds/participant.hpp"
#include "vg/dds/sample_publisher.hpp"
#include "vg/record/jsonl_codec.hpp"

namespace vg::dds {
namespace {

using namespace std::chrono_literals;

// Publishes a trigger edge and a lost pose every 50 ms until stopped: discovery is
// asymmetric (our writer may match the tool's reader before the reader knows our writer), so
// a sample written once right after matching could be missed.
class Feeder {
 public:
  explicit Feeder(dds_domainid_t domain)
      : participant_(domain), publisher_(participant_), thread_([this] { run(); }) {}
  ~Feeder() {
    stop_.store(true);
    thread_.join();
  }

 private:
  void run() {
    for (std::int64_t frame = 1; !stop_.load(); ++frame) {
      publisher_.publish(record::TriggerSample{{"mouse6d", frame, 100 * frame, 0}, frame % 2 == 1});
      record::Pose6Sample lost;
      lost.header = {"mouse6d", frame, 100 * frame, 0};
      lost.state = record::TrackingState::Lost;
      publisher_.publish(lost);
      std::this_thread::sleep_for(50ms);
    }
  }
  Participant participant_;
  SamplePublisher publisher_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

TEST(DdsEchoTool, PrintsReceivedSamplesAsJsonlAndStopsOnSigterm) {
  const dds_domainid_t domain = domain_from_env(VG_TEST_DOMAIN_DEFAULT);
  test::ChildProcess echo({VG_DDS_ECHO_PATH, "--domain", std::to_string(domain), "--topics",
                           "trigger,pose6", "--timeout", "30"});
  Feeder feeder(domain);
  std::size_t triggers = 0, poses = 0;
  while (triggers < 2 || poses < 1) {
    const auto line = echo.read_line();
    ASSERT_TRUE(line.has_value()) << "vg-dds-echo ended early";
    const record::Sample s = record::from_jsonl(*line);  // every line is valid JSONL
    if (const auto* t = std::get_if<record::TriggerSample>(&s)) {
      ++triggers;
      EXPECT_EQ(t->pressed, t->header.frame % 2 == 1);
      EXPECT_EQ(t->header.capture_ns, 100 * t->header.frame);
      EXPECT_GT(t->header.publish_ns, 0);
    } else {
      ++poses;
      const auto& pose = std::get<record::Pose6Sample>(s);
      EXPECT_EQ(pose.state, record::TrackingState::Lost);
      EXPECT_FALSE(pose.position_m);
    }
  }
  echo.kill(SIGTERM);
  EXPECT_EQ(echo.wait(), 0);
}

TEST(DdsEchoTool, ExitsByItselfAfterCount) {
  const dds_domainid_t domain = domain_from_env(VG_TEST_DOMAIN_DEFAULT);
  test::ChildProcess echo({VG_DDS_ECHO_PATH, "--domain", std::to_string(domain), "--topics",
                           "trigger", "--count", "2", "--timeout", "30"});
  Feeder feeder(domain);
  EXPECT_EQ(echo.wait(), 0);
  std::size_t lines = 0;
  while (echo.read_line()) ++lines;
  EXPECT_EQ(lines, 2u);
}

TEST(DdsEchoTool, TimeoutWithoutEnoughSamplesExitsWithThree) {
  test::ChildProcess echo({VG_DDS_ECHO_PATH, "--topics", "status", "--count", "1", "--timeout",
                           "0.3"});
  EXPECT_EQ(echo.wait(), 3);
}

TEST(DdsEchoTool, BrokenConfigurationIsAClearErrorAndExitCodeOne) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("vg_echo_broken_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(path) << "<CycloneDDS><Domain><Nope></CycloneDDS>";
  test::ChildProcess echo({VG_DDS_ECHO_PATH, "--config", path.string(), "--timeout", "1"});
  EXPECT_EQ(echo.wait(), 1);
  std::filesystem::remove(path);
}

TEST(DdsEchoTool, BadArgumentsExitWithTwo) {
  test::ChildProcess echo({VG_DDS_ECHO_PATH, "--topics", "pose7"});
  EXPECT_EQ(echo.wait(), 2);
}

}  // namespace
}  // namespace vg::dds
