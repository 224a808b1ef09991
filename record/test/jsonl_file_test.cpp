#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "vg/record/jsonl_codec.hpp"
#include "vg/record/jsonl_reader.hpp"
#include "vg/record/jsonl_writer.hpp"

namespace vg::record {
namespace {

using ::testing::HasSubstr;

class JsonlFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() / ("vg_record_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TriggerSample trigger(std::int64_t frame, bool pressed) {
  return TriggerSample{SampleHeader{"mouse6d", frame, frame * 1000, 0}, pressed};
}

TEST_F(JsonlFile, WriterAndReaderRoundTrip) {
  const auto path = dir_ / "a.jsonl";
  {
    JsonlWriter w(path);
    for (int i = 0; i < 10; ++i) w.write(trigger(i, i % 2 == 0));
    EXPECT_EQ(w.lines_written(), 10u);
  }
  const auto samples = JsonlReader::read_all(path);
  ASSERT_EQ(samples.size(), 10u);
  EXPECT_EQ(std::get<TriggerSample>(samples[7]).header.frame, 7);
  EXPECT_FALSE(std::get<TriggerSample>(samples[7]).pressed);
}

TEST_F(JsonlFile, EveryLineIsOnDiskAsSoonAsWriteReturns) {
  const auto path = dir_ / "b.jsonl";
  JsonlWriter w(path);
  w.write(trigger(1, true));
  w.write(trigger(2, false));
  // Still open: what a crash at this point would leave behind.
  const auto samples = JsonlReader::read_all(path);
  EXPECT_EQ(samples.size(), 2u);
}

TEST_F(JsonlFile, InvalidSampleWritesNothing) {
  const auto path = dir_ / "c.jsonl";
  JsonlWriter w(path);
  w.write(trigger(1, true));
  EXPECT_THROW(w.write(trigger(-5, true)), JsonlError);
  EXPECT_EQ(w.lines_written(), 1u);
  EXPECT_EQ(JsonlReader::read_all(path).size(), 1u);
}

TEST_F(JsonlFile, AppendModeKeepsExistingLines) {
  const auto path = dir_ / "d.jsonl";
  { JsonlWriter(path).write(trigger(1, true)); }
  { JsonlWriter(path, JsonlWriter::Mode::Append).write(trigger(2, true)); }
  EXPECT_EQ(JsonlReader::read_all(path).size(), 2u);
}

TEST_F(JsonlFile, ReaderSkipsBlankLinesAndNamesTheBadLine) {
  const auto path = dir_ / "e.jsonl";
  {
    std::ofstream out(path);
    out << to_jsonl(trigger(1, true)) << "\n\n   \n"
        << R"({"topic":"trigger","frame":2,"device":"d","pressed":"yes"})"
        << "\n";
  }
  JsonlReader r(path);
  ASSERT_TRUE(r.next().has_value());
  try {
    r.next();
    FAIL() << "bad line accepted";
  } catch (const JsonlError& e) {
    EXPECT_EQ(e.line(), 4u);
    EXPECT_EQ(e.field(), "pressed");
    EXPECT_THAT(e.what(), HasSubstr(path.string()));
    EXPECT_THAT(e.what(), HasSubstr("line 4"));
  }
}

StatusSample status(std::uint64_t frames, double latency_us) {
  StatusSample s;
  s.header = SampleHeader{"mouse6d", static_cast<std::int64_t>(frames), 7000, 0};
  s.state = TrackingState::Tracking;
  s.frames_in = frames;
  s.frames_processed = frames;
  s.latency_us = latency_us;
  s.message = "camera streaming";
  return s;
}

TEST_F(JsonlFile, StatusLinesSitBetweenTheSamplesAndABadOneIsNamed) {
  const auto path = dir_ / "g.jsonl";
  {
    JsonlWriter w(path);
    w.write(trigger(1, true));
    w.write(status(60, 8000));
    w.write(trigger(2, false));
    EXPECT_THROW(w.write(status(61, std::numeric_limits<double>::quiet_NaN())), JsonlError);
    EXPECT_EQ(w.lines_written(), 3u);
  }
  auto samples = JsonlReader::read_all(path);
  ASSERT_EQ(samples.size(), 3u);
  EXPECT_EQ(std::get<StatusSample>(samples[1]).latency_us, 8000);
  EXPECT_EQ(std::get<StatusSample>(samples[1]).message, "camera streaming");

  {
    std::ofstream out(path, std::ios::app);
    out << R"({"topic":"status","frame":62,"stamp_ns":7000,"device":"mouse6d",)"
        << R"("state":"tracking","frames_in":62,"frames_processed":62,"capture_rate_hz":60,)"
        << R"("algorithm_rate_hz":-250,"processing_us":4000,"latency_us":8000,"message":""})"
        << "\n";
  }
  JsonlReader r(path);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(r.next().has_value());
  try {
    r.next();
    FAIL() << "negative rate accepted";
  } catch (const JsonlError& e) {
    EXPECT_EQ(e.line(), 4u);
    EXPECT_EQ(e.field(), "algorithm_rate_hz");
    EXPECT_THAT(e.what(), HasSubstr(path.string() + ": line 4: \"algorithm_rate_hz\": negative"));
  }
}

TEST_F(JsonlFile, TruncatedLastLineIsReportedAsCut) {
  const auto path = dir_ / "f.jsonl";
  {
    std::ofstream out(path);
    const std::string line = to_jsonl(trigger(2, true));
    out << to_jsonl(trigger(1, true)) << "\n" << line.substr(0, line.size() / 2);
  }
  JsonlReader r(path);
  ASSERT_TRUE(r.next().has_value());
  try {
    r.next();
    FAIL() << "cut line accepted";
  } catch (const JsonlError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cut short"));
  }
}

TEST_F(JsonlFile, MissingFilesGiveClearErrors) {
  EXPECT_THAT([&] { JsonlReader r(dir_ / "none.jsonl"); },
              ::testing::ThrowsMessage<std::system_error>(HasSubstr("none.jsonl")));
  EXPECT_THAT([&] { JsonlWriter w(dir_ / "no" / "such" / "dir.jsonl"); },
              ::testing::ThrowsMessage<std::system_error>(HasSubstr("dir.jsonl")));
}

}  // namespace
}  // namespace vg::record
