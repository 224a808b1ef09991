#include "vg/dds/waitset.hpp"

#include <chrono>
#include <cstring>
#include <thread>

#include <gtest/gtest.h>

#include "test_domain.hpp"
#include "vg/dds/reader.hpp"
#include "vg/dds/writer.hpp"

namespace vg::dds {
namespace {

using namespace std::chrono_literals;

TEST(WaitSet, TimesOutWithNothingAttachedReady) {
  Participant p(test::test_domain());
  WaitSet ws(p);
  Reader<vg_msg_Trigger> reader(p);
  ws.attach_data(reader.handle(), 1);
  const auto r = ws.wait(50ms);
  EXPECT_TRUE(r.timed_out());
}

TEST(WaitSet, ReportsWhichReaderHasData) {
  Participant p(test::test_domain());
  WaitSet ws(p);
  Reader<vg_msg_Trigger> triggers(p);
  Reader<vg_msg_Status> statuses(p);
  ws.attach_data(triggers.handle(), 1);
  ws.attach_data(statuses.handle(), 2);
  Writer<vg_msg_Status> writer(p);
  ASSERT_TRUE(writer.wait_for_readers(1, 5s));
  vg_msg_Status st{};
  std::strcpy(st.device_id, "d");
  writer.write(st);
  const auto r = ws.wait(2s);
  ASSERT_EQ(r.ready.size(), 1u);
  EXPECT_EQ(r.ready[0], 2);
  EXPECT_FALSE(r.woken);
  EXPECT_EQ(statuses.take_all().size(), 1u);
  EXPECT_TRUE(ws.wait(20ms).timed_out());  // taken: no longer ready
}

TEST(WaitSet, WakeFromAnotherThreadEndsAWaitPromptly) {
  Participant p(test::test_domain());
  WaitSet ws(p);
  std::thread waker([&] {
    std::this_thread::sleep_for(50ms);
    ws.wake();
  });
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = ws.wait(10s);
  const auto waited = std::chrono::steady_clock::now() - t0;
  waker.join();
  EXPECT_TRUE(r.woken);
  EXPECT_LT(waited, 5s);
  EXPECT_TRUE(ws.wait(10ms).timed_out());  // the wake was consumed
}

TEST(WaitSet, StatusConditionTriggersOnMatch) {
  Participant p(test::test_domain());
  WaitSet ws(p);
  Writer<vg_msg_Trigger> writer(p);
  ws.attach_status(writer.handle(), DDS_PUBLICATION_MATCHED_STATUS, 7);
  Reader<vg_msg_Trigger> reader(p);
  const auto r = ws.wait(5s);
  ASSERT_EQ(r.ready.size(), 1u);
  EXPECT_EQ(r.ready[0], 7);
  EXPECT_EQ(writer.publication_matched().current_count, 1u);
}

}  // namespace
}  // namespace vg::dds
