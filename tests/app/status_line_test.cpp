// The status line's timing figures: over the frames since the previous line, "n/a" without any.
#include "status_line.hpp"

#include <gtest/gtest.h>

namespace vg::app {
namespace {

TEST(StatusLine, ProcessingTimeIsTheMeanOfTheWindowNotOfTheLifetime) {
  // 10 cold frames at 6 ms (the laser's calibration), then 90 at 50 us: the lifetime mean
  // would be 0.645 ms; the window's is 50 us.
  const ProcessingTotals first{10, 10 * 6e6};
  const ProcessingTotals second{100, 10 * 6e6 + 90 * 5e4};
  EXPECT_DOUBLE_EQ(*window_mean_ns({}, first), 6e6);
  EXPECT_DOUBLE_EQ(*window_mean_ns(first, second), 5e4);
  EXPECT_FALSE(window_mean_ns(second, second));  // no frame since the previous report
}

TEST(StatusLine, BlobCapNoteCountsTheFramesOverTheCapSinceTheLastReport) {
  BlobCapTally tally;
  tally.add(40, 0);  // under the cap: not counted
  EXPECT_EQ(blob_cap_note({}, tally.counts()), "");
  tally.add(125, 61);
  tally.add(90, 26);
  const BlobCapCounts first = tally.counts();
  EXPECT_EQ(blob_cap_note({}, first),
            "blob cap: 2 frames had more blobs than it (up to 125 in a frame of the run), 87 "
            "left out; the largest kept");
  tally.add(70, 6);
  EXPECT_EQ(blob_cap_note(first, tally.counts()),
            "blob cap: 1 frame had more blobs than it (up to 125 in a frame of the run), 6 "
            "left out; the largest kept");
  EXPECT_EQ(blob_cap_note(tally.counts(), tally.counts()), "");
}

TEST(StatusLine, NoFrameInTheWindowReadsNotAvailable) {
  record::StatusSample s;
  s.header.device = "laser";
  s.frames_in = 241;
  s.frames_processed = 241;
  s.state = TrackingState::Tracking;
  const std::string idle = format_status_line(s, 0, 0, 0, 0);
  EXPECT_NE(idle.find("algorithm n/a | latency n/a"), std::string::npos) << idle;
  EXPECT_EQ(idle.find("0.00"), std::string::npos) << idle;
  s.algorithm_rate_hz = 20000;
  s.processing_us = 50;
  s.latency_us = 800;
  const std::string busy = format_status_line(s, 2000, 30, 0, 30);
  EXPECT_NE(busy.find("algorithm 20000 Hz, 0.05 ms/frame | latency 0.80 ms (max 2.00)"),
            std::string::npos)
      << busy;
  EXPECT_NE(busy.find("| tracking (tracked 30, lost 0)"), std::string::npos) << busy;
}

TEST(StatusLine, FinalMessageSaysWhyTheRunEndedOnce) {
  graph::GraphResult r;
  EXPECT_EQ(final_status_message(r, 0), "end of source; figures over the whole run");
  r.outcome = graph::GraphOutcome::Stopped;
  EXPECT_EQ(final_status_message(r, 5), "stopped after --duration; figures over the whole run");
  r.signal = 2;
  EXPECT_EQ(final_status_message(r, 5), "stopped by signal 2; figures over the whole run");
  r.outcome = graph::GraphOutcome::Failed;
  EXPECT_EQ(final_status_message(r, 0), "failed; figures over the whole run");
}

}  // namespace
}  // namespace vg::app
