#include "vg/graph/queue_buffer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <set>
#include <thread>
#include <vector>

namespace vg::graph {
namespace {

// An item that says who produced it and its rank in that producer's sequence.
struct Tagged {
  int producer;
  int rank;
};

TEST(QueueBuffer, IsFifoForOneConsumer) {
  QueueBuffer<int> q("q", {.capacity = 8});
  auto r = q.connect_reader();
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(q.push(i));
  EXPECT_EQ(q.size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(*r->next(), i);
  EXPECT_EQ(r->try_next(), nullptr);
  EXPECT_EQ(q.size(), 0u);
}

TEST(QueueBuffer, ReadersGetNullAfterCloseOnceDrained) {
  QueueBuffer<int> q("q");
  auto r = q.connect_reader();
  q.add_producer();
  q.push(1);
  q.push(2);
  q.close_producer();
  EXPECT_TRUE(q.closed());
  EXPECT_FALSE(q.push(3));
  EXPECT_EQ(*r->next(), 1);
  EXPECT_EQ(*r->next(), 2);
  EXPECT_EQ(r->next(), nullptr);
}

TEST(QueueBuffer, ClosesOnlyWhenEveryProducerHasClosed) {
  QueueBuffer<int> q("q");
  q.add_producer();
  q.add_producer();
  q.close_producer();
  EXPECT_FALSE(q.closed());
  q.close_producer();
  EXPECT_TRUE(q.closed());
}

TEST(QueueBuffer, DropOldestKeepsTheNewestAndCounts) {
  QueueBuffer<int> q("q", {.capacity = 3, .full = FullPolicy::DropOldest});
  auto r = q.connect_reader();
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(q.push(i));
  EXPECT_EQ(q.stats().dropped, 7u);
  EXPECT_EQ(*r->next(), 7);
  EXPECT_EQ(*r->next(), 8);
  EXPECT_EQ(*r->next(), 9);
}

TEST(QueueBuffer, BlockingProducerWaitsForRoomThenProceeds) {
  QueueBuffer<int> q("q", {.capacity = 2});
  auto r = q.connect_reader();
  q.push(0);
  q.push(1);
  std::atomic<bool> pushed{false};
  std::jthread producer([&] {
    q.push(2);  // blocks: full
    pushed = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_FALSE(pushed.load());  // still waiting: nothing was dropped to make room
  EXPECT_EQ(*r->next(), 0);
  producer.join();
  EXPECT_TRUE(pushed.load());
  EXPECT_EQ(*r->next(), 1);
  EXPECT_EQ(*r->next(), 2);
  EXPECT_EQ(q.stats().dropped, 0u);
}

TEST(QueueBuffer, StopReleasesABlockedProducer) {
  QueueBuffer<int> q("q", {.capacity = 1});
  auto r = q.connect_reader();
  q.push(0);
  std::stop_source stop;
  std::atomic<int> result{-1};
  std::jthread producer([&] { result = q.push(1, stop.get_token()) ? 1 : 0; });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  stop.request_stop();
  producer.join();
  EXPECT_EQ(result.load(), 0);
}

TEST(QueueBuffer, StopReleasesAWaitingConsumer) {
  QueueBuffer<int> q("q");
  auto r = q.connect_reader();
  std::stop_source stop;
  std::jthread consumer([&] { EXPECT_EQ(r->next(stop.get_token()), nullptr); });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  stop.request_stop();
}

TEST(QueueBuffer, HoldModeGivesEveryItemToEveryConsumerAndPopsWhenAllHaveIt) {
  QueueBuffer<int> q("q", {.mode = QueueMode::HoldUntilAllTaken, .capacity = 4});
  auto a = q.connect_reader();
  auto b = q.connect_reader();
  for (int i = 0; i < 3; ++i) q.push(i);
  EXPECT_EQ(*a->next(), 0);
  EXPECT_EQ(*a->next(), 1);
  EXPECT_EQ(q.size(), 3u);  // b has taken nothing yet
  EXPECT_EQ(*b->next(), 0);
  EXPECT_EQ(q.size(), 2u);  // 0 was taken by both
  EXPECT_EQ(*b->next(), 1);
  EXPECT_EQ(*b->next(), 2);
  EXPECT_EQ(q.size(), 1u);
  EXPECT_EQ(b->try_next(), nullptr);
  EXPECT_EQ(*a->next(), 2);
  EXPECT_EQ(q.size(), 0u);
}

TEST(QueueBuffer, HoldModeSlowConsumerBlocksTheProducerAtCapacity) {
  QueueBuffer<int> q("q", {.mode = QueueMode::HoldUntilAllTaken, .capacity = 2});
  auto fast = q.connect_reader();
  auto slow = q.connect_reader();
  q.push(0);
  q.push(1);
  EXPECT_EQ(*fast->next(), 0);
  EXPECT_EQ(*fast->next(), 1);
  std::atomic<bool> pushed{false};
  std::jthread producer([&] {
    q.push(2);
    pushed = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_FALSE(pushed.load());
  EXPECT_EQ(*slow->next(), 0);
  producer.join();
  EXPECT_TRUE(pushed.load());
}

TEST(QueueBuffer, HoldModeDisconnectingAConsumerReleasesItsItems) {
  QueueBuffer<int> q("q", {.mode = QueueMode::HoldUntilAllTaken, .capacity = 4});
  auto a = q.connect_reader();
  auto b = q.connect_reader();
  q.push(0);
  q.push(1);
  EXPECT_EQ(*a->next(), 0);
  EXPECT_EQ(*a->next(), 1);
  EXPECT_EQ(q.size(), 2u);
  b.reset();
  EXPECT_EQ(q.size(), 0u);
}

TEST(QueueBuffer, HoldModeDropOldestCountsWhatEachConsumerMissed) {
  QueueBuffer<int> q(
      "q", {.mode = QueueMode::HoldUntilAllTaken, .capacity = 2, .full = FullPolicy::DropOldest});
  auto a = q.connect_reader();
  for (int i = 0; i < 5; ++i) q.push(i);
  EXPECT_EQ(*a->next(), 3);
  EXPECT_EQ(a->skipped(), 3u);
}

TEST(QueueBuffer, ItemsOutliveTheBufferWhileHeld) {
  Item<std::vector<int>> held;
  std::unique_ptr<Reader<std::vector<int>>> reader;
  {
    QueueBuffer<std::vector<int>> q("q");
    reader = q.connect_reader();
    q.push(std::vector<int>(100, 7));
    held = reader->next();
  }
  ASSERT_NE(held, nullptr);
  EXPECT_EQ(held->size(), 100u);
  EXPECT_EQ(reader->try_next(), nullptr);  // the reader keeps the shared state alive
}

TEST(QueueBuffer, AfterTheLastConsumerLeavesPushesAreRefusedNotBlocked) {
  QueueBuffer<int> q("q", {.capacity = 1});
  EXPECT_TRUE(q.push(0));  // no consumer yet: held for one that connects later
  auto r = q.connect_reader();
  EXPECT_EQ(*r->next(), 0);
  r.reset();
  for (int i = 1; i <= 10; ++i) EXPECT_FALSE(q.push(i));  // would block forever otherwise
  EXPECT_EQ(q.stats().dropped, 10u);
}

TEST(QueueBuffer, RejectsZeroCapacity) {
  EXPECT_THROW(QueueBuffer<int>("q", {.capacity = 0}), std::invalid_argument);
}

// producers threads push per_producer items each, then close; consumers threads read until
// the queue is closed and drained. Returns what each consumer got, in the order it got it.
std::vector<std::vector<Tagged>> run_producers_and_consumers(QueueBuffer<Tagged>& q, int producers,
                                                             int consumers, int per_producer) {
  std::vector<std::unique_ptr<Reader<Tagged>>> readers;
  for (int c = 0; c < consumers; ++c) readers.push_back(q.connect_reader());
  for (int p = 0; p < producers; ++p) q.add_producer();

  std::vector<std::vector<Tagged>> got(static_cast<std::size_t>(consumers));
  {
    std::vector<std::jthread> threads;
    for (int c = 0; c < consumers; ++c)
      threads.emplace_back([&, c] {
        while (Item<Tagged> t = readers[c]->next()) got[c].push_back(*t);
      });
    for (int p = 0; p < producers; ++p)
      threads.emplace_back([&, p] {
        for (int i = 0; i < per_producer; ++i) EXPECT_TRUE(q.push(Tagged{p, i}));
        q.close_producer();
      });
  }
  return got;
}

// Several producers, several competing consumers (pop mode): nothing lost, nothing duplicated,
// and each consumer sees every producer's items in that producer's order.
TEST(QueueBufferConcurrent, PopModeLosesAndDuplicatesNothingAndKeepsOrder) {
  constexpr int kProducers = 4, kConsumers = 3, kPerProducer = 5000;
  QueueBuffer<Tagged> q("q", {.capacity = 16});
  const std::vector<std::vector<Tagged>> got =
      run_producers_and_consumers(q, kProducers, kConsumers, kPerProducer);
  std::set<std::pair<int, int>> seen;
  std::size_t total = 0;
  for (const auto& items : got) {
    std::vector<int> last(kProducers, -1);
    for (const Tagged& t : items) {
      EXPECT_GT(t.rank, last[t.producer]) << "out of order for producer " << t.producer;
      last[t.producer] = t.rank;
      EXPECT_TRUE(seen.insert({t.producer, t.rank}).second) << "duplicate";
    }
    total += items.size();
  }
  EXPECT_EQ(total, static_cast<std::size_t>(kProducers * kPerProducer));
  EXPECT_EQ(seen.size(), total);
  EXPECT_EQ(q.stats().dropped, 0u);
}

// Hold mode: every consumer gets every item, in order, with a small capacity that keeps
// producers blocked on the slowest consumer.
TEST(QueueBufferConcurrent, HoldModeDeliversEverythingToEveryConsumerInOrder) {
  constexpr int kProducers = 2, kConsumers = 3, kPerProducer = 4000;
  QueueBuffer<Tagged> q("q", {.mode = QueueMode::HoldUntilAllTaken, .capacity = 8});
  const std::vector<std::vector<Tagged>> got =
      run_producers_and_consumers(q, kProducers, kConsumers, kPerProducer);
  for (int c = 0; c < kConsumers; ++c) {
    ASSERT_EQ(got[c].size(), static_cast<std::size_t>(kProducers * kPerProducer));
    std::vector<int> next(kProducers, 0);
    for (const Tagged& t : got[c]) EXPECT_EQ(t.rank, next[t.producer]++);
    // Every consumer saw the same interleaving: it is one queue.
    for (std::size_t i = 0; i < got[c].size(); ++i) {
      EXPECT_EQ(got[c][i].producer, got[0][i].producer);
      EXPECT_EQ(got[c][i].rank, got[0][i].rank);
    }
  }
  EXPECT_EQ(q.size(), 0u);
}

}  // namespace
}  // namespace vg::graph
