// Helper process for the signal test: runs an endless graph with stop_on_signals(), prints
// "running" once frames flow, and on exit prints how the graph ended. Exit 0 only when it was
// stopped by a signal.
#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>

#include "vg/graph/graph.hpp"

namespace {

using namespace vg::graph;

class Ticks final : public Grabber<long> {
 public:
  Ticks() : Grabber("ticks") {}

 protected:
  std::optional<long> grab() override {
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    return n_++;
  }

 private:
  long n_{0};
};

class Sink final : public Writer<long> {
 public:
  Sink() : Writer("sink") {}
  std::atomic<long> seen{0};

 protected:
  void write(const long&) override { ++seen; }
};

}  // namespace

int main() {
  NodeManager m;
  auto& g = m.make<Ticks>();
  auto& q = m.make<QueueBuffer<long>>("q", QueueOptions{.capacity = 4});
  auto& w = m.make<Sink>();
  connect(g.output, q);
  connect(q, w.input);
  m.stop_on_signals();
  m.start();
  while (w.seen.load() < 10) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::printf("running\n");
  std::fflush(stdout);
  const GraphResult r = m.wait();
  std::printf("%s signal=%d items=%ld\n", to_string(r.outcome), r.signal, w.seen.load());
  return r.outcome == GraphOutcome::Stopped && r.signal != 0 ? 0 : 1;
}
