// Per-frame latency of the Vision Graph (grabber -> buffer -> trivial processor -> buffer ->
// writer, three threads) against, in the same run:
//   direct call   grab(), process(), write() called in a row on one thread (no handoff);
//   condvar       the same three threads joined by two std::mutex + std::condition_variable
//                 single-slot handoffs (the least a hand-written threaded pipeline does).
// Latency of one frame = writer's clock - grabber's stamp. Frames are paced one at a time (the
// grabber waits until the writer has the previous frame), so a latency is a handoff, not time
// spent queued behind earlier frames. A second table gives unpaced throughput.
//
//   vg_graph_bench [--frames N]   (default 20000)
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>

#include "vg/core/clock.hpp"
#include "vg/core/frame.hpp"
#include "vg/graph/graph.hpp"

namespace {

using namespace vg;
using namespace vg::graph;

// The work of the trivial stages, identical in every variant.
struct Stages {
  cv::Mat image = cv::Mat(480, 640, CV_8UC1, cv::Scalar(7));
  Frame grab(std::int64_t i) const {
    Frame f;
    f.image = image;  // shares the pixels, as a camera buffer would be shared
    f.index = i;
    f.capture_ns = monotonic_now_ns();
    return f;
  }
  static Frame process(const Frame& in) {
    Frame out = in;
    out.index = in.index + static_cast<std::int64_t>(in.image.data[0] & 1);  // touch the pixels
    return out;
  }
};

struct Figures {
  std::string name;
  std::vector<double> latency_us;
  double seconds{0};
  std::int64_t frames{0};
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(k, v.size() - 1)];
}

// Hands frame i out only once the writer reported frame i-1 (pacing) when paced.
struct Pacer {
  bool paced{true};
  std::atomic<std::int64_t> written{0};
  void wait_turn(std::int64_t i) {
    if (!paced) return;
    for (std::int64_t w = written.load(); w < i; w = written.load()) written.wait(w);
  }
  void done() {
    written.fetch_add(1);
    if (paced) written.notify_all();
  }
};

// ---- direct call chain --------------------------------------------------------------------
Figures run_direct(std::int64_t n) {
  Figures fig{"direct call chain (1 thread)", {}, 0, n};
  fig.latency_us.reserve(static_cast<std::size_t>(n));
  Stages s;
  std::int64_t sink = 0;
  const Nanos t0 = monotonic_now_ns();
  for (std::int64_t i = 0; i < n; ++i) {
    const Frame f = Stages::process(s.grab(i));
    sink += f.index;
    fig.latency_us.push_back(static_cast<double>(monotonic_now_ns() - f.capture_ns) / 1e3);
  }
  fig.seconds = static_cast<double>(monotonic_now_ns() - t0) / 1e9;
  if (sink == -1) std::puts("");
  return fig;
}

// ---- mutex + condvar handoff --------------------------------------------------------------
class Slot {
 public:
  void put(Frame f) {
    std::unique_lock l(m_);
    room_.wait(l, [&] { return !value_; });
    value_ = std::move(f);
    l.unlock();
    ready_.notify_one();
  }
  void close() {
    std::lock_guard l(m_);
    closed_ = true;
    ready_.notify_all();
  }
  std::optional<Frame> take() {
    std::unique_lock l(m_);
    ready_.wait(l, [&] { return value_ || closed_; });
    std::optional<Frame> out = std::move(value_);
    value_.reset();
    l.unlock();
    room_.notify_one();
    return out;
  }

 private:
  std::mutex m_;
  std::condition_variable ready_, room_;
  std::optional<Frame> value_;
  bool closed_{false};
};

Figures run_condvar(std::int64_t n, bool paced) {
  Figures fig{"mutex+condvar handoff (3 threads)", {}, 0, n};
  fig.latency_us.reserve(static_cast<std::size_t>(n));
  Stages s;
  Slot a, b;
  Pacer pacer;
  pacer.paced = paced;
  const Nanos t0 = monotonic_now_ns();
  {
    std::jthread writer([&] {
      while (std::optional<Frame> f = b.take()) {
        fig.latency_us.push_back(static_cast<double>(monotonic_now_ns() - f->capture_ns) / 1e3);
        pacer.done();
      }
    });
    std::jthread processor([&] {
      while (std::optional<Frame> f = a.take()) b.put(Stages::process(*f));
      b.close();
    });
    std::jthread grabber([&] {
      for (std::int64_t i = 0; i < n; ++i) {
        pacer.wait_turn(i);
        a.put(s.grab(i));
      }
      a.close();
    });
  }
  fig.seconds = static_cast<double>(monotonic_now_ns() - t0) / 1e9;
  return fig;
}

// ---- the Vision Graph -----------------------------------------------------------------------
class BenchGrabber final : public Grabber<Frame> {
 public:
  BenchGrabber(std::int64_t n, Pacer& pacer) : Grabber("grabber"), n_(n), pacer_(pacer) {}

 protected:
  std::optional<Frame> grab() override {
    if (i_ == n_) return std::nullopt;
    pacer_.wait_turn(i_);
    return stages_.grab(i_++);
  }

 private:
  Stages stages_;
  std::int64_t n_;
  std::int64_t i_{0};
  Pacer& pacer_;
};

class BenchProcessor final : public MapProcessor<Frame, Frame> {
 public:
  BenchProcessor() : MapProcessor("processor") {}

 protected:
  std::optional<Frame> transform(const Frame& in) override { return Stages::process(in); }
};

class BenchWriter final : public Writer<Frame> {
 public:
  BenchWriter(std::vector<double>& out, Pacer& pacer)
      : Writer("writer"), out_(out), pacer_(pacer) {}

 protected:
  void write(const Frame& f) override {
    out_.push_back(static_cast<double>(monotonic_now_ns() - f.capture_ns) / 1e3);
    pacer_.done();
  }

 private:
  std::vector<double>& out_;
  Pacer& pacer_;
};

template <class MakeBuffer>
Figures run_graph(const char* name, std::int64_t n, bool paced, MakeBuffer make_buffer) {
  Figures fig{name, {}, 0, n};
  fig.latency_us.reserve(static_cast<std::size_t>(n));
  Pacer pacer;
  pacer.paced = paced;
  NodeManager m;
  auto& g = m.make<BenchGrabber>(n, pacer);
  Buffer<Frame>& b1 = make_buffer(m, "b1");
  auto& p = m.make<BenchProcessor>();
  Buffer<Frame>& b2 = make_buffer(m, "b2");
  auto& w = m.make<BenchWriter>(fig.latency_us, pacer);
  connect(g.output, b1);
  connect(b1, p.input);
  connect(p.output, b2);
  connect(b2, w.input);
  const Nanos t0 = monotonic_now_ns();
  const GraphResult r = m.run();
  fig.seconds = static_cast<double>(monotonic_now_ns() - t0) / 1e9;
  if (!r.ok()) std::fprintf(stderr, "graph failed: %s\n", r.message.c_str());
  fig.frames = static_cast<std::int64_t>(fig.latency_us.size());
  return fig;
}

Buffer<Frame>& make_queue(NodeManager& m, const char* name) {
  return m.make<QueueBuffer<Frame>>(name, QueueOptions{.capacity = 4});
}
Buffer<Frame>& make_quick(NodeManager& m, const char* name) {
  return m.make<QuickBuffer<Frame>>(name);
}

void print_latency(const Figures& f, double baseline_median) {
  const double med = percentile(f.latency_us, 0.5);
  std::printf("%-36s %8.2f %8.2f %8.2f %9.2f %7.2fx\n", f.name.c_str(), med,
              percentile(f.latency_us, 0.99), percentile(f.latency_us, 0.999),
              *std::max_element(f.latency_us.begin(), f.latency_us.end()),
              baseline_median > 0 ? med / baseline_median : 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  std::int64_t n = 20000;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--frames") == 0 && i + 1 < argc) {
      n = std::atoll(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: %s [--frames N]\n", argv[0]);
      return 2;
    }
  }
  if (n < 100) {
    std::fprintf(stderr, "--frames must be >= 100\n");
    return 2;
  }
  std::printf("Vision Graph overhead per frame, %lld frames per variant, %u hardware threads\n",
              static_cast<long long>(n), std::thread::hardware_concurrency());
  std::printf("grabber -> buffer -> trivial processor -> buffer -> writer\n\n");

  run_condvar(n / 10, true);  // warm up threads, caches, the allocator
  const Figures direct = run_direct(n);
  const Figures condvar = run_condvar(n, true);
  const Figures queue = run_graph("graph, QueueBuffer x2 (3 threads)", n, true, make_queue);
  const Figures quick = run_graph("graph, QuickBuffer x2 (3 threads)", n, true, make_quick);

  std::printf(
      "paced latency (us)                     median      p99    p99.9       max  vs condvar\n");
  const double base = percentile(condvar.latency_us, 0.5);
  for (const Figures* f : {&direct, &condvar, &queue, &quick}) print_latency(*f, base);

  std::printf("\nunpaced throughput (blocking queues, every frame delivered)\n");
  const Figures condvar_t = run_condvar(n, false);
  const Figures queue_t = run_graph("graph, QueueBuffer x2 (3 threads)", n, false, make_queue);
  for (const Figures* f : {&direct, &condvar_t, &queue_t})
    std::printf("%-36s %9.0f frames/s  %7.2f us/frame\n", f->name.c_str(),
                static_cast<double>(f->frames) / f->seconds,
                f->seconds * 1e6 / static_cast<double>(f->frames));
  const double quick_median = percentile(quick.latency_us, 0.5);
  const double queue_median = percentile(queue.latency_us, 0.5);
  std::printf(
      "\ntarget: graph median < 20 us: QueueBuffer %s (%.2f us), QuickBuffer %s (%.2f us)\n",
      queue_median < 20 ? "met" : "MISSED", queue_median, quick_median < 20 ? "met" : "MISSED",
      quick_median);
  return 0;
}
