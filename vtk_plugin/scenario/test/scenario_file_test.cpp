// The scenario file's limits (docs/reliability.md): refused with the file, line and entry.
#include "scenario_file.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "vg/scene/json_file.hpp"

namespace vg::scenario {
namespace {

class ScenarioFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() / (std::string("vg_scenario_") + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  // The error of a scenario whose timeline is `entries` ("" when it loads).
  std::string Error(const std::string& entries) {
    try {
      load_scenario(Write("s.json", "{\"scene\": \"x.json\", \"timeline\": [\n" + entries + "]}"));
    } catch (const scene::JsonFileError& e) {
      return e.what();
    }
    return "";
  }

  std::filesystem::path dir_;
};

const std::string kPose =
    "{\"topic\": \"pose4\", \"device\": \"mouse4d\", \"state\": \"tracking\", \"position_m\": "
    "[0.01, 0, 0.6], \"roll_deg\": 0, \"leds\": 2";

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST_F(ScenarioFiles, RepeatIsAWholeNumberUpToTheLimit) {
  EXPECT_EQ(Error(kPose + ", \"repeat\": 1000}"), "");
  EXPECT_HAS(Error(kPose + ", \"repeat\": 2147483648}"),
             "s.json:2:128: /timeline/0/repeat: repeat is a whole number in [1, 1000], got "
             "2147483648");
  EXPECT_HAS(Error(kPose + ", \"repeat\": 2.5}"), "got 2.5");
  EXPECT_HAS(Error(kPose + ", \"repeat\": 0}"), "/timeline/0/repeat");
  EXPECT_HAS(Error(kPose + ", \"frame\": 1e300}"), "/timeline/0/frame: frame is a whole number");
  EXPECT_HAS(Error(kPose + ", \"frame\": \"x\"}"), "/timeline/0/frame: expected a number");
}

TEST_F(ScenarioFiles, SamplesAreCountedAcrossTheTimeline) {
  std::string entries;
  for (int i = 0; i < 10; ++i) entries += kPose + ", \"repeat\": 1000},\n";
  EXPECT_EQ(Error(entries + "{\"wait_s\": 0}"), "");
  EXPECT_HAS(Error(entries + kPose + "}"),
             "/timeline/10: a scenario has at most 10000 samples (repeats and recorded samples "
             "included)");
}

TEST_F(ScenarioFiles, WaitsAreBounded) {
  EXPECT_EQ(Error("{\"wait_s\": 60}"), "");
  EXPECT_HAS(Error("{\"wait_s\": 1e12}"),
             "/timeline/0/wait_s: wait_s is in [0, 60] seconds, got 1000000000000");
  EXPECT_HAS(Error("{\"wait_s\": -1}"), "got -1");
  std::string waits;
  for (int i = 0; i < 5; ++i) waits += "{\"wait_s\": 60},\n";
  EXPECT_HAS(Error(waits + "{\"wait_s\": 0.5}"),
             "/timeline/5/wait_s: the scenario's waits add up to more than 300 s");
}

TEST_F(ScenarioFiles, RecordsAreRegularBoundedFiles) {
  EXPECT_HAS(Error("{\"record\": \"/dev/zero\"}"),
             "/timeline/0/record: the record is not a regular file: /dev/zero");
  {
    std::ofstream big(dir_ / "big.jsonl", std::ios::binary);
    big.seekp(static_cast<std::streamoff>(limits::kRecordBytes));
    big.put('\n');
  }
  EXPECT_HAS(Error("{\"record\": \"big.jsonl\"}"), "is 16777217 bytes, more than 16 MiB");
  // A record of more samples than a scenario may have stops at the limit.
  std::string lines;
  for (std::size_t i = 0; i <= limits::kSamples; ++i) {
    lines += "{\"topic\": \"pose4\", \"device\": \"m\", \"frame\": " + std::to_string(i) +
             ", \"stamp_ns\": " + std::to_string(i * 1000) +
             ", \"state\": \"tracking\", \"position_m\": [0, 0, 0.6], \"roll_deg\": 0, "
             "\"leds\": 2}\n";
  }
  Write("many.jsonl", lines);
  EXPECT_HAS(Error("{\"record\": \"many.jsonl\"}"),
             "/timeline/0/record: a scenario has at most 10000 samples");
}

}  // namespace
}  // namespace vg::scenario
