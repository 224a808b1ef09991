// The latency tail of the whole path, per hop: a vg-tracker process (one 6-DOF mouse on the
// built-in synthetic camera, paced at 60 Hz) publishes its poses; this program receives them on
// Cyclone's receive thread (DATA_AVAILABLE listener) and stamps their arrival. Per sample:
//   capture -> published   the tracker: hand-over to the device thread, processing, hand-over
//                          to DDS (publish_ns is stamped just before the write)
//   published -> received  one DDS hop to another process on loopback
//   capture -> received    the sum
// Both processes read the same CLOCK_MONOTONIC. With several --tracker binaries (e.g. before
// and after a change) the runs alternate, so every build sees the same machine load; the
// figures are printed per binary, pooled over its rounds.
//   vg_latency_tail --tracker build/tracker/app/vg-tracker [--tracker OTHER] --seconds 10
//                   --rounds 3 [--domain 77]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "vg/cli/cli11.hpp"

#include "child_process.hpp"
#include "vg/core/clock.hpp"
#include "vg/dds/participant.hpp"
#include "vg/dds/sample_subscriber.hpp"

namespace {

struct Hops {
  std::vector<double> to_published, to_received_from_published, to_received;
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

// One tracker run: the poses that arrived, after the first second (discovery, warm-up).
Hops run_once(const std::string& tracker, int domain, double seconds) {
  vg::dds::Participant participant(domain);
  vg::dds::SampleSubscriber subscriber(participant, {vg::dds::TopicKind::Pose6});
  std::mutex m;
  Hops hops;
  vg::Nanos first_capture = 0;
  subscriber.on_data_available([&] {
    std::lock_guard l(m);
    const vg::Nanos received = vg::monotonic_now_ns();
    for (const auto& s : subscriber.take_all()) {
      const auto& h = std::get<vg::record::Pose6Sample>(s).header;
      if (!first_capture) first_capture = h.capture_ns;
      if (h.capture_ns - first_capture < 1'000'000'000) continue;
      hops.to_published.push_back(1e-3 * static_cast<double>(h.publish_ns - h.capture_ns));
      hops.to_received_from_published.push_back(1e-3 *
                                                static_cast<double>(received - h.publish_ns));
      hops.to_received.push_back(1e-3 * static_cast<double>(received - h.capture_ns));
    }
  });
  const std::string duration = std::to_string(seconds + 1.0);
  vg::dds::test::ChildProcess child({tracker, "--mode", "mouse6d", "--source",
                                     "synthetic:mouse6d-lissajous?fps=60&loop=1", "--domain",
                                     std::to_string(domain), "--duration", duration, "--quiet"});
  const int status = child.wait();
  if (status != 0)
    std::fprintf(stderr, "vg_latency_tail: %s exited with %d\n", tracker.c_str(), status);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  std::lock_guard l(m);
  return hops;
}

void append(Hops& to, const Hops& from) {
  const auto add = [](std::vector<double>& a, const std::vector<double>& b) {
    a.insert(a.end(), b.begin(), b.end());
  };
  add(to.to_published, from.to_published);
  add(to.to_received_from_published, from.to_received_from_published);
  add(to.to_received, from.to_received);
}

void print_row(const char* hop, const std::vector<double>& v) {
  std::printf("  %-22s n %6zu  median %8.1f us  p90 %8.1f  p99 %8.1f  max %8.1f\n", hop, v.size(),
              percentile(v, 0.5), percentile(v, 0.9), percentile(v, 0.99), percentile(v, 1.0));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vg_latency_tail: capture -> published -> received by another process, per hop"};
  std::vector<std::string> trackers;
  double seconds = 10;
  int rounds = 3;
  int domain = 77;
  app.add_option("--tracker", trackers, "vg-tracker binary (repeat to compare builds)")->required();
  app.add_option("--seconds", seconds, "tracked seconds per run (after 1 s of warm-up)")
      ->check(CLI::Range(1.0, 600.0));
  app.add_option("--rounds", rounds, "runs per binary, alternating")->check(CLI::Range(1, 100));
  app.add_option("--domain", domain, "DDS domain")->check(CLI::Range(0, 232));
  CLI11_PARSE(app, argc, argv);
  if (!std::getenv("CYCLONEDDS_URI")) {
    std::fprintf(stderr, "vg_latency_tail: set CYCLONEDDS_URI (config/cyclonedds-loopback.xml)\n");
    return 2;
  }
  std::vector<Hops> pooled(trackers.size());
  for (int r = 0; r < rounds; ++r) {
    for (std::size_t i = 0; i < trackers.size(); ++i) {
      const std::string& t = trackers[i];
      const Hops h = run_once(t, domain, seconds);
      std::printf("round %d %s: %zu poses, capture -> received median %.1f us, p99 %.1f us\n",
                  r + 1, t.c_str(), h.to_received.size(), percentile(h.to_received, 0.5),
                  percentile(h.to_received, 0.99));
      std::fflush(stdout);
      append(pooled[i], h);
    }
  }
  for (std::size_t i = 0; i < trackers.size(); ++i) {
    const Hops& h = pooled[i];
    std::printf("%s (%d rounds of %.0f s, 60 Hz, one 6-DOF mouse):\n", trackers[i].c_str(), rounds,
                seconds);
    print_row("capture -> published", h.to_published);
    print_row("published -> received", h.to_received_from_published);
    print_row("capture -> received", h.to_received);
  }
  return 0;
}
