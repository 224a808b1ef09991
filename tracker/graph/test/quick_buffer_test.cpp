#include "vg/graph/quick_buffer.hpp"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <latch>
#include <numeric>
#include <thread>
#include <vector>

namespace vg::graph {
namespace {

// A payload whose content can be checked: every word equals the sequence number.
struct Payload {
  std::uint64_t seq;
  std::array<std::uint64_t, 64> words;
  explicit Payload(std::uint64_t s) : seq(s) { words.fill(s); }
  bool intact() const {
    return std::all_of(words.begin(), words.end(), [&](std::uint64_t w) { return w == seq; });
  }
};

TEST(QuickBuffer, HandsOutOnlyTheNewestItem) {
  QuickBuffer<int> b("b");
  auto r = b.connect_reader();
  EXPECT_EQ(r->try_next(), nullptr);
  for (int i = 1; i <= 5; ++i) b.push(i);
  EXPECT_EQ(*r->next(), 5);
  EXPECT_EQ(r->skipped(), 4u);
  EXPECT_EQ(r->try_next(), nullptr);  // nothing newer than what it had
  b.push(6);
  EXPECT_EQ(*r->next(), 6);
  EXPECT_EQ(b.stats().dropped, 4u);  // 1..4 overwritten before anyone took them
}

TEST(QuickBuffer, EachConsumerHasItsOwnNotionOfNewer) {
  QuickBuffer<int> b("b");
  auto a = b.connect_reader();
  auto c = b.connect_reader();
  b.push(1);
  EXPECT_EQ(*a->next(), 1);
  EXPECT_EQ(*c->next(), 1);  // the same item, shared
  EXPECT_EQ(a->try_next(), nullptr);
}

TEST(QuickBuffer, LatestAndWaitNewerCarryStampAndSequence) {
  QuickBuffer<int> b("b");
  EXPECT_EQ(b.latest().item, nullptr);
  const Nanos before = monotonic_now_ns();
  b.push(10);
  const Stamped<int> s = b.latest();
  ASSERT_NE(s.item, nullptr);
  EXPECT_EQ(*s.item, 10);
  EXPECT_EQ(s.seq, 1u);
  EXPECT_GE(s.stamp_ns, before);
  std::jthread later([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    b.push(11);
  });
  const Stamped<int> n = b.wait_newer(s.seq);
  ASSERT_NE(n.item, nullptr);
  EXPECT_EQ(*n.item, 11);
  EXPECT_GT(n.seq, s.seq);
  EXPECT_GE(n.stamp_ns, s.stamp_ns);
}

TEST(QuickBuffer, AfterCloseAConsumerGetsTheLastItemThenEndOfStream) {
  QuickBuffer<int> b("b");
  auto r = b.connect_reader();
  b.add_producer();
  b.push(1);
  b.push(2);
  b.close_producer();
  EXPECT_FALSE(b.push(3));
  EXPECT_EQ(*r->next(), 2);
  EXPECT_EQ(r->next(), nullptr);
}

TEST(QuickBuffer, RefusesItemsOnceEveryConsumerHasGone) {
  QuickBuffer<int> b("b");
  EXPECT_TRUE(b.push(1));
  auto r = b.connect_reader();
  EXPECT_TRUE(b.push(2));
  r.reset();
  EXPECT_FALSE(b.push(3));
}

TEST(QuickBuffer, StopReleasesAWaitingConsumer) {
  QuickBuffer<int> b("b");
  auto r = b.connect_reader();
  std::stop_source stop;
  std::jthread consumer([&] { EXPECT_EQ(r->next(stop.get_token()), nullptr); });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  stop.request_stop();
}

TEST(QuickBuffer, AHeldItemStaysValidWhileTheProducerMovesOn) {
  QuickBuffer<Payload> b("b");
  auto r = b.connect_reader();
  b.push(Payload(1));
  Item<Payload> held = r->next();
  std::weak_ptr<const Payload> watch = held;
  for (std::uint64_t s = 2; s < 1000; ++s) b.push(Payload(s));
  ASSERT_TRUE(held->intact());
  EXPECT_EQ(held->seq, 1u);
  held.reset();
  EXPECT_TRUE(watch.expired());  // freed as soon as nobody references it
}

// The producer must finish all its pushes while every consumer is parked holding an item: if
// push() ever waited for a consumer, this would deadlock (and the test would time out).
TEST(QuickBufferConcurrent, ProducerIsNeverBlockedByConsumers) {
  constexpr int kItems = 50000;
  QuickBuffer<Payload> b("b");
  std::latch producer_done(1);
  std::latch consumers_holding(3);
  std::vector<std::jthread> consumers;
  for (int c = 0; c < 3; ++c)
    consumers.emplace_back([&] {
      auto r = b.connect_reader();
      Item<Payload> held = r->next();  // takes one, then sits on it
      consumers_holding.count_down();
      producer_done.wait();
      EXPECT_TRUE(held->intact());
    });
  b.push(Payload(0));
  consumers_holding.wait();
  for (int i = 1; i <= kItems; ++i) ASSERT_TRUE(b.push(Payload(static_cast<std::uint64_t>(i))));
  producer_done.count_down();
  consumers.clear();
  EXPECT_EQ(b.latest().item->seq, static_cast<std::uint64_t>(kItems));
}

// Many consumers reading as fast as they can while two producers push: every consumer sees
// strictly newer items, each intact, and the last one it sees is the final item.
TEST(QuickBufferConcurrent, ConsumersSeeStrictlyNewerIntactItemsAndTheLastOne) {
  constexpr int kPerProducer = 20000, kConsumers = 4;
  QuickBuffer<Payload> b("b");
  b.add_producer();
  b.add_producer();
  std::atomic<std::uint64_t> counter{0};
  std::vector<std::uint64_t> last_seen(kConsumers, 0), taken(kConsumers, 0);
  {
    std::vector<std::jthread> threads;
    for (int c = 0; c < kConsumers; ++c)
      threads.emplace_back([&, c] {
        auto r = b.connect_reader();
        Item<Payload> prev;  // held, so its address cannot be reused by a newer item
        while (Item<Payload> p = r->next()) {
          EXPECT_TRUE(p->intact());
          EXPECT_NE(p, prev) << "the same item twice";
          last_seen[c] = p->seq;
          prev = p;
          ++taken[c];
        }
      });
    for (int p = 0; p < 2; ++p)
      threads.emplace_back([&] {
        for (int i = 0; i < kPerProducer; ++i) b.push(Payload(++counter));
        b.close_producer();
      });
  }
  const std::uint64_t final_seq = b.latest().item->seq;
  for (int c = 0; c < kConsumers; ++c) {
    EXPECT_EQ(last_seen[c], final_seq) << "consumer " << c << " missed the newest item";
    EXPECT_GT(taken[c], 0u);
  }
  const NodeStats s = b.stats();
  EXPECT_EQ(s.items_in, 2u * kPerProducer);
}

// One producer numbering its items: each consumer's sequence strictly increases (newest only,
// never an older item after a newer one), with wait_newer() as well as with a reader.
TEST(QuickBufferConcurrent, OneProducerConsumersSeeIncreasingSequence) {
  constexpr std::uint64_t kItems = 30000;
  QuickBuffer<Payload> b("b");
  b.add_producer();
  std::vector<std::jthread> threads;
  for (int c = 0; c < 3; ++c)
    threads.emplace_back([&] {
      auto r = b.connect_reader();
      std::uint64_t last = 0;
      while (Item<Payload> p = r->next()) {
        EXPECT_GT(p->seq, last);
        last = p->seq;
      }
      EXPECT_EQ(last, kItems);
    });
  threads.emplace_back([&] {
    Stamped<Payload> s;
    std::uint64_t last_payload = 0;
    Nanos last_stamp = 0;
    while ((s = b.wait_newer(s.seq)).item) {
      EXPECT_GT(s.item->seq, last_payload);
      EXPECT_GE(s.stamp_ns, last_stamp);
      last_payload = s.item->seq;
      last_stamp = s.stamp_ns;
    }
    EXPECT_EQ(last_payload, kItems);
  });
  threads.emplace_back([&] {
    for (std::uint64_t i = 1; i <= kItems; ++i) b.push(Payload(i));
    b.close_producer();
  });
}

}  // namespace
}  // namespace vg::graph
