#include "vg/graph/node_manager.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "vg/graph/graph.hpp"

namespace vg::graph {
namespace {

using namespace std::chrono_literals;

// Counts live instances, to check that nothing in flight leaks at shutdown.
struct Tracked {
  static inline std::atomic<int> live{0};
  int value{0};
  explicit Tracked(int v) : value(v) { ++live; }
  Tracked(const Tracked& o) : value(o.value) { ++live; }
  Tracked(Tracked&& o) noexcept : value(o.value) { ++live; }
  Tracked& operator=(const Tracked&) = default;
  ~Tracked() { --live; }
};

// Shared event log (start order, etc.).
struct Log {
  std::mutex m;
  std::vector<std::string> events;
  void add(std::string e) {
    std::lock_guard l(m);
    events.push_back(std::move(e));
  }
};

void busy_for(std::chrono::microseconds d) {
  const auto end = std::chrono::steady_clock::now() + d;
  while (std::chrono::steady_clock::now() < end) {
  }
}

class CountGrabber final : public Grabber<Tracked> {
 public:
  // count < 0: endless.
  CountGrabber(std::string name, int count, int first = 0, Log* log = nullptr,
               std::chrono::microseconds period = {})
      : Grabber(std::move(name)),
        count_(count),
        next_(first),
        first_(first),
        log_(log),
        period_(period) {}
  std::atomic<int> produced{0};

 protected:
  void on_start() override {
    if (log_) log_->add("start " + name());
  }
  std::optional<Tracked> grab() override {
    if (count_ >= 0 && next_ - first_ >= count_) return std::nullopt;
    if (period_.count()) std::this_thread::sleep_for(period_);
    ++produced;
    return Tracked(next_++);
  }

 private:
  int count_, next_, first_;
  Log* log_;
  std::chrono::microseconds period_;
};

class Scale final : public MapProcessor<Tracked, Tracked> {
 public:
  Scale(std::string name, int factor, Log* log = nullptr, std::chrono::microseconds work = {},
        int throw_at = -1)
      : MapProcessor(std::move(name)),
        factor_(factor),
        log_(log),
        work_(work),
        throw_at_(throw_at) {}

 protected:
  void on_start() override {
    if (log_) log_->add("start " + name());
  }
  std::optional<Tracked> transform(const Tracked& in) override {
    if (in.value == throw_at_) throw std::runtime_error("bad item " + std::to_string(in.value));
    if (work_.count()) busy_for(work_);
    if (factor_ == 0) return std::nullopt;
    return Tracked(in.value * factor_);
  }

 private:
  int factor_;
  Log* log_;
  std::chrono::microseconds work_;
  int throw_at_;
};

class Collect final : public Writer<Tracked> {
 public:
  explicit Collect(std::string name, Log* log = nullptr, std::chrono::microseconds delay = {})
      : Writer(std::move(name)), log_(log), delay_(delay) {}
  std::vector<int> values;  // read after the graph has been joined
  bool flushed{false};

 protected:
  void on_start() override {
    if (log_) log_->add("start " + name());
  }
  void write(const Tracked& t) override {
    if (delay_.count()) std::this_thread::sleep_for(delay_);
    values.push_back(t.value);
  }
  void flush() override { flushed = true; }

 private:
  Log* log_;
  std::chrono::microseconds delay_;
};

// The chain most tests run, made in this order: grab -> q1 -> scale -> q2 -> collect.
struct ScaleChainOptions {
  int count{-1};  // items the grabber makes (< 0: endless)
  std::string scale_name{"scale"};
  int factor{1};
  std::chrono::microseconds work{};
  int throw_at{-1};
  QueueOptions q1{};
  QueueOptions q2{};
  std::chrono::microseconds write_delay{};
};

template <class G>
struct ScaleChainFrom {
  G& g;
  QueueBuffer<Tracked>& q1;
  Scale& p;
  QueueBuffer<Tracked>& q2;
  Collect& w;
};
using ScaleChain = ScaleChainFrom<CountGrabber>;

// The chain behind a given source g: g -> q1 -> scale -> q2 -> collect.
template <class G>
ScaleChainFrom<G> make_scale_chain_from(NodeManager& m, G& g, const ScaleChainOptions& o) {
  auto& q1 = m.make<QueueBuffer<Tracked>>("q1", o.q1);
  auto& p = m.make<Scale>(o.scale_name, o.factor, nullptr, o.work, o.throw_at);
  auto& q2 = m.make<QueueBuffer<Tracked>>("q2", o.q2);
  auto& w = m.make<Collect>("collect", nullptr, o.write_delay);
  connect(g.output, q1);
  connect(q1, p.input);
  connect(p.output, q2);
  connect(q2, w.input);
  return {g, q1, p, q2, w};
}

ScaleChain make_scale_chain(NodeManager& m, const ScaleChainOptions& o) {
  return make_scale_chain_from(m, m.make<CountGrabber>("grab", o.count), o);
}

// The smallest graph: grab (count, period) -> a buffer B named `buffer` -> collect (delay).
template <class B>
struct DirectChain {
  CountGrabber& g;
  B& q;
  Collect& w;
};

template <class B, class... BufferOptions>
DirectChain<B> make_direct_chain(NodeManager& m, int count, std::chrono::microseconds period,
                                 std::chrono::microseconds write_delay, const std::string& buffer,
                                 BufferOptions... options) {
  auto& g = m.make<CountGrabber>("grab", count, 0, nullptr, period);
  auto& q = m.make<B>(buffer, options...);
  auto& w = m.make<Collect>("collect", nullptr, write_delay);
  connect(g.output, q);
  connect(q, w.input);
  return {g, q, w};
}

// Two inputs, two outputs: sums and differences of paired items.
class SumAndDifference final : public Processor {
 public:
  using Processor::Processor;
  InputPort<Tracked> a{*this};
  InputPort<Tracked> b{*this};
  OutputPort<Tracked> sum{*this};
  OutputPort<Tracked> difference{*this};

 protected:
  bool process() override {
    Item<Tracked> x = a.next();
    Item<Tracked> y = b.next();
    if (!x || !y) return false;
    return sum.push(Tracked(x->value + y->value)) && difference.push(Tracked(y->value - x->value));
  }
};

TEST(NodeManager, EndOfStreamPropagatesAndTheGraphFinishes) {
  NodeManager m;
  auto [g, q1, p, q2, w] = make_scale_chain(
      m, {.count = 1000, .factor = 3, .q1 = {.capacity = 4}, .q2 = {.capacity = 4}});

  const GraphResult r = m.run();
  EXPECT_EQ(r.outcome, GraphOutcome::Finished);
  EXPECT_TRUE(r.ok());
  ASSERT_EQ(w.values.size(), 1000u);  // blocking queues: nothing dropped
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(w.values[static_cast<std::size_t>(i)], 3 * i);
  EXPECT_TRUE(w.flushed);
  EXPECT_EQ(g.state(), NodeState::Finished);
  EXPECT_EQ(w.state(), NodeState::Finished);
  EXPECT_EQ(g.stats().iterations, 1000u);
  EXPECT_EQ(g.stats().items_out, 1000u);
  EXPECT_EQ(p.stats().items_in, 1000u);
  EXPECT_EQ(w.stats().items_in, 1000u);
  EXPECT_EQ(q1.stats().dropped, 0u);
}

TEST(NodeManager, StartsConsumersFirstWhateverTheRegistrationOrder) {
  Log log;
  NodeManager m;
  auto& g = m.make<CountGrabber>("grab", 10, 0, &log);
  auto& q1 = m.make<QueueBuffer<Tracked>>("q1");
  auto& w = m.make<Collect>("collect", &log);
  auto& q2 = m.make<QueueBuffer<Tracked>>("q2");
  auto& p = m.make<Scale>("scale", 1, &log);
  connect(g.output, q1);
  connect(q1, p.input);
  connect(p.output, q2);
  connect(q2, w.input);
  m.start();
  ASSERT_EQ(m.start_order().size(), 3u);
  EXPECT_EQ(m.start_order()[0], &w);
  EXPECT_EQ(m.start_order()[1], &p);
  EXPECT_EQ(m.start_order()[2], &g);
  EXPECT_EQ(m.wait().outcome, GraphOutcome::Finished);
  EXPECT_EQ(w.values.size(), 10u);
  // Each node's thread was launched in that order; their on_start() can interleave, but the
  // grabber, launched last, produced only into buffers that already had readers.
  EXPECT_EQ(log.events.size(), 3u);
}

TEST(NodeManager, StopsCleanlyWithFramesInFlightAndLeaksNothing) {
  {
    NodeManager m;
    auto& g = m.make<CountGrabber>("grab", -1);
    auto& quick = m.make<QuickBuffer<Tracked>>("quick");
    auto& p = m.make<Scale>("slow", 1, nullptr, 300us);
    auto& q = m.make<QueueBuffer<Tracked>>("queue", QueueOptions{.capacity = 2});
    auto& w = m.make<Collect>("slow-writer", nullptr, 2000us);
    connect(g.output, quick);
    connect(quick, p.input);
    connect(p.output, q);
    connect(q, w.input);
    m.start();
    std::this_thread::sleep_for(60ms);
    m.request_stop();
    const GraphResult r = m.wait();  // would hang if a blocked node were not woken
    EXPECT_EQ(r.outcome, GraphOutcome::Stopped);
    EXPECT_GT(g.produced.load(), 0);
    EXPECT_GT(quick.stats().dropped, 0u);  // the fast grabber overran the slow processor
    // The endless grabber was stopped; downstream nodes, stopped after it, may instead have
    // seen its end of stream first and finished.
    EXPECT_EQ(g.state(), NodeState::Stopped);
    for (const ActiveNode* n : m.start_order()) EXPECT_TRUE(n->done()) << n->name();
  }
  EXPECT_EQ(Tracked::live.load(), 0);
}

TEST(NodeManager, AnExceptionInANodeStopsTheGraphAndIsReported) {
  NodeManager m;
  auto [g, q1, p, q2, w] =
      make_scale_chain(m, {.scale_name = "fragile", .throw_at = 17, .q1 = {.capacity = 4}});
  const GraphResult r = m.run();
  EXPECT_EQ(r.outcome, GraphOutcome::Failed);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.failed_node, "fragile");
  EXPECT_NE(r.message.find("bad item 17"), std::string::npos) << r.message;
  EXPECT_THROW(r.rethrow_if_failed(), std::runtime_error);
  EXPECT_EQ(p.state(), NodeState::Failed);
  EXPECT_TRUE(g.done());
  EXPECT_TRUE(w.done());
  // The graph was stopped at once: downstream got at most the items before the failing one,
  // in order, and was still flushed.
  ASSERT_LE(w.values.size(), 17u);
  for (std::size_t i = 0; i < w.values.size(); ++i) EXPECT_EQ(w.values[i], static_cast<int>(i));
  EXPECT_TRUE(w.flushed);
}

TEST(NodeManager, SigintStopsTheGraph) {
  NodeManager m;
  auto [g, q, w] = make_direct_chain<QuickBuffer<Tracked>>(m, -1, 100us, {}, "quick");
  m.stop_on_signals();
  m.start();
  std::jthread killer([] {
    std::this_thread::sleep_for(30ms);
    std::raise(SIGINT);
  });
  const GraphResult r = m.wait();
  EXPECT_EQ(r.outcome, GraphOutcome::Stopped);
  EXPECT_EQ(r.signal, SIGINT);
  EXPECT_FALSE(w.values.empty());
}

// Takes a few items then ends (e.g. a tracker asked for N frames).
class TakeFirst final : public Processor {
 public:
  TakeFirst(std::string name, int n) : Processor(std::move(name)), n_(n) {}
  InputPort<Tracked> input{*this};
  int taken{0};

 protected:
  bool process() override {
    if (taken == n_) return false;
    if (!input.next()) return false;
    ++taken;
    return true;
  }

 private:
  int n_;
};

TEST(NodeManager, WhenTheLastConsumerEndsItsProducersEndToo) {
  for (bool quick : {false, true}) {
    NodeManager m;
    auto& g = m.make<CountGrabber>("endless", -1);
    Buffer<Tracked>& b = quick ? static_cast<Buffer<Tracked>&>(m.make<QuickBuffer<Tracked>>("b"))
                               : m.make<QueueBuffer<Tracked>>("b", QueueOptions{.capacity = 2});
    auto& p = m.make<TakeFirst>("take-10", 10);
    connect(g.output, b);
    connect(b, p.input);
    const GraphResult r = m.run();  // would never return if the grabber kept pushing
    EXPECT_EQ(r.outcome, GraphOutcome::Finished) << (quick ? "quick" : "queue");
    EXPECT_EQ(p.taken, 10);
    EXPECT_EQ(g.state(), NodeState::Finished);
  }
}

TEST(NodeManager, ProcessorWithTwoInputsAndTwoOutputs) {
  NodeManager m;
  auto& ga = m.make<CountGrabber>("a", 100, 0);
  auto& gb = m.make<CountGrabber>("b", 100, 1000);
  auto& qa = m.make<QueueBuffer<Tracked>>("qa");
  auto& qb = m.make<QueueBuffer<Tracked>>("qb");
  auto& p = m.make<SumAndDifference>("sum-diff");
  auto& qs = m.make<QueueBuffer<Tracked>>("qs");
  auto& qd = m.make<QueueBuffer<Tracked>>("qd");
  auto& ws = m.make<Collect>("sums");
  auto& wd = m.make<Collect>("differences");
  connect(ga.output, qa);
  connect(gb.output, qb);
  connect(qa, p.a);
  connect(qb, p.b);
  connect(p.sum, qs);
  connect(p.difference, qd);
  connect(qs, ws.input);
  connect(qd, wd.input);
  EXPECT_EQ(m.run().outcome, GraphOutcome::Finished);
  ASSERT_EQ(ws.values.size(), 100u);
  ASSERT_EQ(wd.values.size(), 100u);
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(ws.values[static_cast<std::size_t>(i)], 1000 + 2 * i);
    EXPECT_EQ(wd.values[static_cast<std::size_t>(i)], 1000);
  }
  EXPECT_EQ(p.stats().items_in, 200u);
  EXPECT_EQ(p.stats().items_out, 200u);
}

TEST(NodeManager, AnOutputFeedsSeveralBuffersWithTheSameItems) {
  NodeManager m;
  auto& g = m.make<CountGrabber>("grab", 200);
  auto& q1 = m.make<QueueBuffer<Tracked>>("q1", QueueOptions{.capacity = 3});
  auto& q2 = m.make<QueueBuffer<Tracked>>("q2", QueueOptions{.capacity = 3});
  auto& w1 = m.make<Collect>("w1");
  auto& w2 = m.make<Collect>("w2", nullptr, 50us);
  connect(g.output, q1);
  connect(g.output, q2);
  connect(q1, w1.input);
  connect(q2, w2.input);
  EXPECT_EQ(m.run().outcome, GraphOutcome::Finished);
  EXPECT_EQ(w1.values.size(), 200u);
  EXPECT_EQ(w1.values, w2.values);
}

TEST(NodeManager, HoldModeQueueFeedsTwoWritersEveryItem) {
  NodeManager m;
  auto& g = m.make<CountGrabber>("grab", 300);
  auto& q = m.make<QueueBuffer<Tracked>>(
      "broadcast", QueueOptions{.mode = QueueMode::HoldUntilAllTaken, .capacity = 4});
  auto& w1 = m.make<Collect>("w1");
  auto& w2 = m.make<Collect>("w2", nullptr, 20us);
  connect(g.output, q);
  connect(q, w1.input);
  connect(q, w2.input);
  EXPECT_EQ(m.run().outcome, GraphOutcome::Finished);
  EXPECT_EQ(w1.values.size(), 300u);
  EXPECT_EQ(w1.values, w2.values);
}

// Two grabbers in lock step through a Synchronizer (e.g. a stereo pair): neither ever gets
// more than one frame ahead of the other.
class StepGrabber final : public Grabber<Tracked> {
 public:
  StepGrabber(std::string name, std::atomic<int>& mine, const std::atomic<int>& other,
              std::atomic<bool>& violated)
      : Grabber(std::move(name)), mine_(mine), other_(other), violated_(violated) {}

 protected:
  std::optional<Tracked> grab() override {
    const int k = mine_.load();
    if (k == 500) return std::nullopt;
    if (other_.load() < k) violated_ = true;
    mine_.store(k + 1);
    return Tracked(k);
  }

 private:
  std::atomic<int>& mine_;
  const std::atomic<int>& other_;
  std::atomic<bool>& violated_;
};

TEST(NodeManager, SynchronizedGrabbersRunInLockStep) {
  std::atomic<int> na{0}, nb{0};
  std::atomic<bool> violated{false};
  NodeManager m;
  auto& sync = m.make<Synchronizer>("stereo");
  auto& ga = m.make<StepGrabber>("left", na, nb, violated);
  auto& gb = m.make<StepGrabber>("right", nb, na, violated);
  auto& qa = m.make<QueueBuffer<Tracked>>("qa");
  auto& qb = m.make<QueueBuffer<Tracked>>("qb");
  auto& wa = m.make<Collect>("wa");
  auto& wb = m.make<Collect>("wb");
  connect(ga.output, qa);
  connect(gb.output, qb);
  connect(qa, wa.input);
  connect(qb, wb.input);
  ga.sync_with(sync);
  gb.sync_with(sync);
  EXPECT_EQ(m.run().outcome, GraphOutcome::Finished);
  EXPECT_FALSE(violated.load());
  EXPECT_EQ(wa.values.size(), 500u);
  EXPECT_EQ(wb.values.size(), 500u);
  EXPECT_GE(sync.generation(), 500u);
}

TEST(NodeManager, TimersMeasureProcessingButNotWaiting) {
  NodeManager m;
  auto [g, q1, p, q2, w] = make_scale_chain(m, {.count = 40, .scale_name = "busy", .work = 2000us});
  EXPECT_EQ(m.run().outcome, GraphOutcome::Finished);
  const NodeStats ps = p.stats();
  const NodeStats ws = w.stats();
  EXPECT_EQ(ps.iterations, 40u);
  EXPECT_GE(ps.proc_min_ns, 2'000'000);
  EXPECT_LE(static_cast<double>(ps.proc_min_ns), ps.proc_mean_ns);
  EXPECT_LE(ps.proc_mean_ns, static_cast<double>(ps.proc_max_ns));
  EXPECT_GT(ps.rate_hz, 0.0);
  EXPECT_LT(ps.rate_hz, 501.0);  // at most one item per 2 ms
  EXPECT_GT(ps.recent_rate_hz, 0.0);
  // The writer waits ~2 ms for every item; that waiting is not its processing time.
  EXPECT_EQ(ws.iterations, 40u);
  EXPECT_LT(ws.proc_mean_ns, 0.25 * ps.proc_mean_ns);
  // Stats are readable for every node, passive ones included.
  const std::vector<NodeStats> all = m.stats();
  ASSERT_EQ(all.size(), 5u);
  EXPECT_EQ(all[1].name, "q1");
  EXPECT_EQ(all[1].items_in, 40u);
}

TEST(NodeManager, StatsAreReadableWhileTheGraphRuns) {
  NodeManager m;
  auto [g, q, w] = make_direct_chain<QuickBuffer<Tracked>>(m, -1, 50us, {}, "quick");
  m.start();
  std::uint64_t last = 0;
  for (int i = 0; i < 20; ++i) {
    for (const NodeStats& s : m.stats()) EXPECT_FALSE(s.name.empty());
    const std::uint64_t now = g.stats().iterations;
    EXPECT_GE(now, last);
    last = now;
    std::this_thread::sleep_for(1ms);
  }
  m.request_stop();
  EXPECT_EQ(m.wait().outcome, GraphOutcome::Stopped);
  EXPECT_GT(last, 0u);
}

TEST(NodeManager, MapProcessorCountsFilteredItemsAsDropped) {
  NodeManager m;
  auto [g, q1, p, q2, w] =
      make_scale_chain(m, {.count = 25, .scale_name = "filter-all", .factor = 0});
  EXPECT_EQ(m.run().outcome, GraphOutcome::Finished);
  EXPECT_EQ(p.stats().dropped, 25u);
  EXPECT_TRUE(w.values.empty());
}

TEST(NodeManager, MisuseIsAnError) {
  NodeManager m;
  auto [g, q, w] = make_direct_chain<QueueBuffer<Tracked>>(m, 1, {}, {}, "q");
  EXPECT_THROW(connect(q, w.input), std::logic_error);  // an input reads one buffer
  EXPECT_THROW(m.wait(), std::logic_error);
  m.start();
  EXPECT_THROW(m.start(), std::logic_error);
  EXPECT_THROW(m.make<QueueBuffer<Tracked>>("late"), std::logic_error);
  EXPECT_EQ(m.wait().outcome, GraphOutcome::Finished);
}

TEST(NodeManager, AnUnconnectedInputIsAnErrorAtStart) {
  NodeManager m;
  auto& g = m.make<CountGrabber>("grab", -1);
  m.make<Collect>("orphan-writer");
  EXPECT_FALSE(g.output.connected());
  try {
    m.start();
    FAIL() << "start() accepted an unconnected input";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("orphan-writer"), std::string::npos) << e.what();
  }
  EXPECT_EQ(g.state(), NodeState::Idle);  // nothing was started
}

TEST(NodeManager, DestroyingARunningGraphStopsIt) {
  {
    NodeManager m;
    make_direct_chain<QueueBuffer<Tracked>>(m, -1, {}, 500us, "q", QueueOptions{.capacity = 2});
    m.start();
    std::this_thread::sleep_for(10ms);
  }  // no wait(): the destructor stops and joins
  EXPECT_EQ(Tracked::live.load(), 0);
}

}  // namespace
}  // namespace vg::graph

namespace vg::graph {
namespace {

// Merges two streams as items arrive, whatever their rates (not in lock step).
class Merge final : public Processor {
 public:
  using Processor::Processor;
  InputPort<Tracked> a{*this};
  InputPort<Tracked> b{*this};
  OutputPort<Tracked> out{*this};
  int wakeups{0};

 protected:
  bool process() override {
    if (!wait_any(a, b)) return false;
    ++wakeups;
    bool ok = true;
    if (Item<Tracked> x = a.try_next()) ok = out.push(*x);
    if (Item<Tracked> y = b.try_next()) ok = out.push(*y) && ok;
    return ok;
  }
};

// Produces its items only once `gate` has passed `count` items out: with a merge that read its
// inputs in lock step this graph could never finish (the fast input would wait for this one).
class GatedGrabber final : public Grabber<Tracked> {
 public:
  GatedGrabber(std::string name, const Node& gate, std::uint64_t count)
      : Grabber(std::move(name)), gate_(gate), count_(count) {}

 protected:
  std::optional<Tracked> grab() override {
    while (gate_.stats().items_out < count_ && !stop_requested()) std::this_thread::sleep_for(1ms);
    if (next_ == 1010) return std::nullopt;
    return Tracked(next_++);
  }

 private:
  const Node& gate_;
  std::uint64_t count_;
  int next_{1000};
};

// a -> qa and b -> qb into the merge's two inputs, merge -> q -> the returned writer.
Collect& merge_into_collect(NodeManager& m, Grabber<Tracked>& a, Grabber<Tracked>& b, Merge& p,
                            QueueOptions inputs = {}) {
  auto& qa = m.make<QueueBuffer<Tracked>>("qa", inputs);
  auto& qb = m.make<QueueBuffer<Tracked>>("qb", inputs);
  auto& q = m.make<QueueBuffer<Tracked>>("q");
  auto& w = m.make<Collect>("collect");
  connect(a.output, qa);
  connect(b.output, qb);
  connect(qa, p.a);
  connect(qb, p.b);
  connect(p.out, q);
  connect(q, w.input);
  return w;
}

TEST(NodeManager, AProcessorServesSeveralInputsAsItemsArrive) {
  NodeManager m;
  auto& p = m.make<Merge>("merge");
  auto& fast = m.make<CountGrabber>("fast", 200, 0);
  auto& slow = m.make<GatedGrabber>("slow", p, 200);
  Collect& w = merge_into_collect(m, fast, slow, p, QueueOptions{.capacity = 2});
  m.start();
  const auto r = m.wait_for(10s);  // a lock-step merge would hang here
  ASSERT_TRUE(r.has_value()) << "merge waited on the idle input";
  EXPECT_EQ(r->outcome, GraphOutcome::Finished);  // ends when both inputs have ended
  ASSERT_EQ(w.values.size(), 210u);
  for (int i = 0; i < 200; ++i) EXPECT_EQ(w.values[static_cast<std::size_t>(i)], i);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(w.values[200 + static_cast<std::size_t>(i)], 1000 + i);
}

TEST(NodeManager, WaitAnyReturnsOnStop) {
  NodeManager m;
  auto& ga = m.make<CountGrabber>("idle-a", 0);  // ends at once
  auto& gb = m.make<CountGrabber>("slow-b", -1, 1000, nullptr, 50000us);
  auto& p = m.make<Merge>("merge");
  merge_into_collect(m, ga, gb, p);
  m.start();
  std::this_thread::sleep_for(20ms);
  const auto t0 = std::chrono::steady_clock::now();
  m.request_stop();
  EXPECT_EQ(m.wait().outcome, GraphOutcome::Stopped);
  // The merge was parked in wait_any; it returned on the stop, not on a 50 ms item.
  EXPECT_TRUE(p.done());
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 5s);
}

// A source that fails after `good` items (a camera that vanished, a corrupt file).
class FailingGrabber final : public Grabber<Tracked> {
 public:
  FailingGrabber(std::string name, int good) : Grabber(std::move(name)), good_(good) {}

 protected:
  std::optional<Tracked> grab() override {
    if (next_ == good_) throw std::runtime_error("source gone after " + std::to_string(good_));
    return Tracked(next_++);
  }

 private:
  int good_;
  int next_{0};
};

// A writer whose write() only returns when the node is asked to stop.
class StuckWriter final : public Writer<Tracked> {
 public:
  using Writer::Writer;

 protected:
  void write(const Tracked&) override {
    while (!stop_requested()) std::this_thread::sleep_for(1ms);
  }
};

// source -> a queue of `capacity` -> writer, in m.
template <class W, class G>
W& queue_into(NodeManager& m, G& source, std::size_t capacity, W& writer) {
  auto& q =
      m.make<QueueBuffer<Tracked>>(source.name() + "-queue", QueueOptions{.capacity = capacity});
  connect(source.output, q);
  connect(q, writer.input);
  return writer;
}

TEST(NodeManager, ASourceThatFailsLetsWhatItQueuedReachTheSinks) {
  // Before: the failure stopped every node at once and the slow writer got ~1 of the 5.
  NodeManager m;
  auto [g, q1, p, q2, w] =
      make_scale_chain_from(m, m.make<FailingGrabber>("camera", 5),
                            {.q1 = {.capacity = 16}, .q2 = {.capacity = 16}, .write_delay = 20ms});
  const GraphResult r = m.run();
  EXPECT_EQ(r.outcome, GraphOutcome::Failed);
  EXPECT_EQ(r.failed_node, "camera");
  EXPECT_NE(r.message.find("source gone after 5"), std::string::npos) << r.message;
  EXPECT_EQ(w.values, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_TRUE(w.flushed);
  // Downstream ended by end of stream, not by a stop.
  EXPECT_EQ(p.state(), NodeState::Finished);
  EXPECT_EQ(w.state(), NodeState::Finished);
}

TEST(NodeManager, ASourceFailureStopsTheOtherSourcesAndDrainsTheirItemsToo) {
  NodeManager m;
  Collect& wa = queue_into(m, m.make<FailingGrabber>("camera-a", 3), 8,
                           m.make<Collect>("writer-a", nullptr, 10000us));
  auto& good = m.make<CountGrabber>("camera-b", -1, 0, nullptr, 1000us);  // endless
  Collect& wb = queue_into(m, good, 1024, m.make<Collect>("writer-b"));
  const auto t0 = std::chrono::steady_clock::now();
  m.start();
  const auto r = m.wait_for(10s);
  ASSERT_TRUE(r) << "the graph did not stop: the other source was not stopped";
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 1500ms);  // well inside the drain timeout
  EXPECT_EQ(r->outcome, GraphOutcome::Failed);
  EXPECT_EQ(r->failed_node, "camera-a");
  EXPECT_EQ(wa.values, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(good.state(), NodeState::Stopped);
  // Every item the endless source made reached its writer, in order.
  ASSERT_EQ(wb.values.size(), static_cast<std::size_t>(good.produced.load()));
  for (std::size_t i = 0; i < wb.values.size(); ++i) EXPECT_EQ(wb.values[i], static_cast<int>(i));
  EXPECT_EQ(wb.state(), NodeState::Finished);
}

TEST(NodeManager, TheDrainAfterASourceFailureIsBounded) {
  NodeManager m;
  m.set_drain_timeout(200ms);
  StuckWriter& w =
      queue_into(m, m.make<FailingGrabber>("camera", 2), 8, m.make<StuckWriter>("stuck"));
  const auto t0 = std::chrono::steady_clock::now();
  m.start();
  const auto r = m.wait_for(10s);
  const auto took = std::chrono::steady_clock::now() - t0;
  ASSERT_TRUE(r) << "the drain is not bounded";
  EXPECT_EQ(r->outcome, GraphOutcome::Failed);
  EXPECT_GE(took, 200ms);
  EXPECT_LT(took, 2s);
  EXPECT_EQ(w.state(), NodeState::Stopped);
}

TEST(NodeManager, AFailingProcessingNodeStillStopsTheGraphAtOnce) {
  // The 5 items before the failing one are queued for a writer taking 200 ms each: a drain
  // would deliver all 5 in ~1 s; the stop at once leaves it with the one it is writing.
  NodeManager m;
  auto [g, q1, p, q2, w] = make_scale_chain(m, {.count = 10,
                                                .scale_name = "fragile",
                                                .throw_at = 5,
                                                .q1 = {.capacity = 16},
                                                .q2 = {.capacity = 16},
                                                .write_delay = 200ms});
  const GraphResult r = m.run();
  EXPECT_EQ(r.outcome, GraphOutcome::Failed);
  EXPECT_EQ(r.failed_node, "fragile");
  EXPECT_LT(w.values.size(), 5u);
  EXPECT_EQ(w.state(), NodeState::Stopped);
}

}  // namespace
}  // namespace vg::graph
