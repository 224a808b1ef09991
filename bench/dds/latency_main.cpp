// One-way latency of a 6-DOF pose sample to a subscriber in another process, through our DDS
// layer (Writer/Reader with the pose6 QoS profile), next to ddsperf's ping/pong measured in
// the same run on the same loopback configuration. One-way = half the round trip, as ddsperf
// computes it. Prints medians, p99 and the ratio ours / ddsperf (target: <= 1.5).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <optional>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "child_process.hpp"
#include "vg/core/clock.hpp"
#include "vg/dds/convert.hpp"
#include "vg/dds/reader.hpp"
#include "vg/dds/writer.hpp"

namespace {

using namespace std::chrono_literals;
using namespace vg::dds;
constexpr const char* kEchoTopic = "vg_bench/pose6_echo";

struct Figures {
  double median_us{0};
  double p99_us{0};
  std::size_t count{0};
  std::size_t lost{0};
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

vg_msg_Pose6 sample_pose() {
  vg::record::Pose6Sample s;
  s.header = {"mouse6d", 0, vg::monotonic_now_ns(), 0};
  s.state = vg::record::TrackingState::Tracking;
  s.position_m = std::array<double, 3>{0.01, -0.02, 0.3};
  s.quaternion_wxyz = std::array<double, 4>{1, 0, 0, 0};
  s.euler_deg = std::array<double, 3>{0, 0, 0};
  s.leds = 5;
  s.reproj_px = 0.1;
  return to_wire(s);
}

// The peer: answers every pose on vg/pose6 on the echo topic, until frame -1 or 5 min.
// listener: answers from Cyclone's receive thread; waitset: from this thread.
int run_pong(bool listener) {
  Participant p(domain_from_env());
  Reader<vg_msg_Pose6> in(p);
  Writer<vg_msg_Pose6> out(p, kEchoTopic);
  std::atomic<bool> stop{false};
  const auto answer = [&] {
    for (const vg_msg_Pose6& s : in.take_all()) {
      if (s.frame < 0)
        stop.store(true);
      else
        out.write(s);
    }
  };
  if (listener) in.on_data_available(answer);
  const auto end = std::chrono::steady_clock::now() + 300s;
  while (!stop.load() && std::chrono::steady_clock::now() < end) {
    if (listener) {
      std::this_thread::sleep_for(20ms);
    } else if (in.wait_for_data(200ms)) {
      answer();
    }
  }
  return 0;
}

Figures summarise(const std::vector<double>& one_way_us, std::size_t lost) {
  return {percentile(one_way_us, 0.5), percentile(one_way_us, 0.99), one_way_us.size(), lost};
}

void wait_for_match(const Writer<vg_msg_Pose6>& ping, const Reader<vg_msg_Pose6>& echo) {
  if (!ping.wait_for_readers(1, 20s)) throw std::runtime_error("the pong process never matched");
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (echo.subscription_matched().current_count < 1) {
    if (std::chrono::steady_clock::now() > deadline) {
      throw std::runtime_error("the pong process's echo writer never matched");
    }
    std::this_thread::sleep_for(5ms);
  }
}

// Waitset mode: this thread writes a ping, blocks in the reader's waitset for the pong.
Figures ping_waitset(Writer<vg_msg_Pose6>& ping, Reader<vg_msg_Pose6>& echo, int samples,
                     int warmup) {
  std::vector<double> one_way_us;
  one_way_us.reserve(static_cast<std::size_t>(samples));
  std::size_t lost = 0;
  vg_msg_Pose6 s = sample_pose();
  for (int i = 0; i < warmup + samples; ++i) {
    s.frame = i;
    const vg::Nanos t0 = vg::monotonic_now_ns();
    s.publish_ns = t0;
    ping.write(s);
    bool answered = false;
    while (!answered) {
      if (!echo.wait_for_data(1s)) break;  // best effort: a lost sample is counted
      const auto back = echo.take_latest();
      answered = back && back->frame == i;
    }
    const vg::Nanos t1 = vg::monotonic_now_ns();
    if (i < warmup) continue;
    if (!answered) {
      ++lost;
      continue;
    }
    one_way_us.push_back(static_cast<double>(t1 - t0) / 2e3);
  }
  return summarise(one_way_us, lost);
}

// Listener mode (as ddsperf's default): the pong's arrival callback, on Cyclone's receive
// thread, records the round trip and sends the next ping. This thread only starts the chain
// and resends a ping lost on the best-effort topic.
Figures ping_listener(Writer<vg_msg_Pose6>& ping, Reader<vg_msg_Pose6>& echo, int samples,
                      int warmup) {
  const int total = warmup + samples;
  std::vector<double> one_way_us;
  one_way_us.reserve(static_cast<std::size_t>(samples));
  std::size_t lost = 0;
  std::mutex m;
  std::condition_variable done_cv;
  int current = 0;  // guarded by m
  vg::Nanos t0 = 0;
  vg_msg_Pose6 s = sample_pose();
  const auto send = [&](int frame) {  // with m held
    s.frame = frame;
    t0 = vg::monotonic_now_ns();
    s.publish_ns = t0;
    ping.write(s);
  };
  echo.on_data_available([&] {
    const auto back = echo.take_latest();
    const vg::Nanos t1 = vg::monotonic_now_ns();
    std::lock_guard l(m);
    if (!back || back->frame != current || current >= total) return;
    if (current >= warmup) one_way_us.push_back(static_cast<double>(t1 - t0) / 2e3);
    if (++current < total)
      send(current);
    else
      done_cv.notify_all();
  });
  std::unique_lock l(m);
  send(0);
  while (current < total) {
    const int before = current;
    if (!done_cv.wait_for(l, 1s, [&] { return current >= total; }) && current == before) {
      ++lost;  // nothing came back for a second: resend
      send(current);
    }
  }
  return summarise(one_way_us, lost);
}

Figures run_ours(const std::string& self, bool listener, int samples, int warmup) {
  vg::dds::test::ChildProcess pong({self, "--pong", listener ? "--listener" : "--waitset"});
  Participant p(domain_from_env());
  Writer<vg_msg_Pose6> ping(p);
  Reader<vg_msg_Pose6> echo(p, kEchoTopic);
  wait_for_match(ping, echo);
  const Figures f = listener ? ping_listener(ping, echo, samples, warmup)
                             : ping_waitset(ping, echo, samples, warmup);
  vg_msg_Pose6 stop = sample_pose();
  stop.frame = -1;
  ping.write(stop);
  pong.wait();
  return f;
}

// ddsperf prints one line per second: "... mean Xus min Xus 50% Xus 90% Xus 99% Xus max ...
// cnt N". We take the median of the per-second medians and of the per-second p99s, dropping
// the first second (discovery and warm-up).
Figures run_ddsperf(int domain, int seconds) {
  const std::string d = std::to_string(domain);
  vg::dds::test::ChildProcess pong(
      {"/usr/bin/ddsperf", "-i", d, "-D", std::to_string(seconds + 3), "-u", "pong"});
  vg::dds::test::ChildProcess ping(
      {"/usr/bin/ddsperf", "-i", d, "-D", std::to_string(seconds + 1), "-u", "ping"});
  const std::regex line(R"(50% ([0-9.]+)us 90% [0-9.]+us 99% ([0-9.]+)us .* cnt ([0-9]+))");
  std::vector<double> medians, p99s;
  std::size_t count = 0;
  bool first = true;
  while (auto text = ping.read_line()) {
    std::smatch m;
    if (!std::regex_search(*text, m, line)) continue;
    if (first) {
      first = false;
      continue;
    }
    medians.push_back(std::stod(m[1]));
    p99s.push_back(std::stod(m[2]));
    count += std::stoul(m[3]);
  }
  ping.wait();
  pong.kill(SIGTERM);
  pong.wait();
  if (medians.empty()) throw std::runtime_error("ddsperf printed no latency figures");
  return {percentile(medians, 0.5), percentile(p99s, 0.5), count, 0};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"One-way latency of a pose sample to another process: vg_dds vs ddsperf"};
  int samples = 10000;
  int warmup = 500;
  int ddsperf_seconds = 10;
  int rounds = 1;
  bool pong = false;
  bool pong_listener = false;
  bool no_ddsperf = false;
  bool with_waitset = true;
  app.add_option("--samples", samples, "timed ping-pongs per round and mode")
      ->check(CLI::Range(10, 10000000));
  app.add_option("--warmup", warmup, "untimed ping-pongs first")->check(CLI::NonNegativeNumber);
  app.add_option("--ddsperf-seconds", ddsperf_seconds, "ddsperf run length per round")
      ->check(CLI::Range(2, 600));
  app.add_option("--rounds", rounds, "alternate ddsperf and ours this many times")
      ->check(CLI::Range(1, 20));
  app.add_flag("--no-ddsperf", no_ddsperf, "measure our layer only");
  app.add_flag("!--no-waitset", with_waitset, "skip our waitset-mode measurement");
  app.add_flag("--pong", pong, "internal: run as the echoing peer");
  app.add_flag("--listener,!--waitset", pong_listener, "internal: how the peer answers");
  CLI11_PARSE(app, argc, argv);

  try {
    if (!std::getenv("CYCLONEDDS_URI")) {
      ::setenv("CYCLONEDDS_URI", "file://" VG_DDS_CONFIG, 1);  // loopback only (docs/design.md 3)
    }
    if (!std::getenv("VG_DOMAIN")) ::setenv("VG_DOMAIN", "90", 1);
    if (pong) return run_pong(pong_listener);

    const int domain = domain_from_env();
    std::printf("CYCLONEDDS_URI=%s, our domain %d, ddsperf domain %d\n",
                std::getenv("CYCLONEDDS_URI"), domain, domain + 1);
    // The per-round medians and p99s of one way of measuring.
    struct Series {
      std::vector<double> med, p99;
      void add(const Figures& f) {
        med.push_back(f.median_us);
        p99.push_back(f.p99_us);
      }
    };
    Series lis, ws, perf;
    const auto ours = [&](int round, bool listener) {
      const Figures f = run_ours(argv[0], listener, samples, warmup);
      std::printf(
          "round %d vg_dds pose6 %s (%zu B): median %.2f us, p99 %.2f us, %zu samples, %zu %s\n",
          round, listener ? "listener" : "waitset ", sizeof(vg_msg_Pose6), f.median_us, f.p99_us,
          f.count, f.lost, listener ? "resent" : "lost");
      (listener ? lis : ws).add(f);
    };
    for (int r = 0; r < rounds; ++r) {
      if (!no_ddsperf) {
        const Figures f = run_ddsperf(domain + 1, ddsperf_seconds);
        std::printf(
            "round %d ddsperf -u ping/pong (listener, KS 12 B): median %.2f us, p99 %.2f us, "
            "%zu round trips\n",
            r + 1, f.median_us, f.p99_us, f.count);
        perf.add(f);
      }
      ours(r + 1, true);
      if (with_waitset) ours(r + 1, false);
    }
    const double lm = percentile(lis.med, 0.5);
    std::printf("\none-way latency to another process, median over %d round(s):\n", rounds);
    std::printf("  vg_dds listener  median %8.2f us  p99 %8.2f us\n", lm, percentile(lis.p99, 0.5));
    if (with_waitset) {
      std::printf("  vg_dds waitset   median %8.2f us  p99 %8.2f us\n", percentile(ws.med, 0.5),
                  percentile(ws.p99, 0.5));
    }
    if (!no_ddsperf) {
      const double pm = percentile(perf.med, 0.5);
      std::printf("  ddsperf          median %8.2f us  p99 %8.2f us\n", pm,
                  percentile(perf.p99, 0.5));
      std::printf("  ratio vg_dds listener / ddsperf (median) %.2f  (target <= 1.50: %s)\n",
                  lm / pm, lm / pm <= 1.5 ? "met" : "NOT met");
      if (with_waitset) {
        std::printf("  ratio vg_dds waitset  / ddsperf (median) %.2f\n",
                    percentile(ws.med, 0.5) / pm);
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vg_dds_latency: %s\n", e.what());
    return 1;
  }
}
