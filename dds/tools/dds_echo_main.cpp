// vg-dds-echo: subscribes to Vision Graph topics and prints every sample it receives as one
// JSONL line (DESIGN.md 6) on stdout; liveliness and QoS problems go to stderr.
//   vg-dds-echo [--domain N] [--topics pose6,pose4,trigger,cursor,screen,status]
//               [--count N] [--timeout S] [--config FILE.xml]
// Without --config and without CYCLONEDDS_URI it uses the project's loopback configuration.
// Exit: 0 after --count samples, at --timeout or on SIGINT/SIGTERM; 1 on a DDS error (e.g. a
// configuration that fails to load); 2 on bad arguments; 3 when --count was not reached
// before --timeout.
// GCC 12 reports a false -Wnull-dereference inside CLI11's inlined string code; CLI11 comes
// first so that the standard headers it pulls in are inside the pragma too.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <CLI/CLI.hpp>
#pragma GCC diagnostic pop

#include <pthread.h>
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "vg/dds/error.hpp"
#include "vg/dds/participant.hpp"
#include "vg/dds/sample_subscriber.hpp"
#include "vg/record/jsonl_codec.hpp"

namespace {

using namespace vg::dds;

const std::map<std::string, TopicKind>& topic_names() {
  static const std::map<std::string, TopicKind> names{
      {"pose6", TopicKind::Pose6},   {"pose4", TopicKind::Pose4},
      {"trigger", TopicKind::Trigger}, {"cursor", TopicKind::Cursor},
      {"screen", TopicKind::Screen}, {"status", TopicKind::Status}};
  return names;
}

// "pose6,trigger" -> kinds; throws std::invalid_argument naming an unknown topic.
std::vector<TopicKind> parse_topics(const std::string& list) {
  std::vector<TopicKind> kinds;
  std::size_t begin = 0;
  while (begin <= list.size()) {
    const std::size_t end = std::min(list.find(',', begin), list.size());
    const std::string name = list.substr(begin, end - begin);
    const auto it = topic_names().find(name);
    if (it == topic_names().end()) {
      throw std::invalid_argument("unknown topic \"" + name +
                                  "\" (pose6, pose4, trigger, cursor, screen, status)");
    }
    kinds.push_back(it->second);
    begin = end + 1;
  }
  return kinds;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Print the Vision Graph samples received over DDS as JSONL"};
  std::optional<int> domain;
  std::string topics = "pose6,pose4,trigger,cursor,screen,status";
  std::uint64_t count = 0;
  double timeout_s = 0;
  std::string config;
  app.add_option("--domain", domain, "DDS domain id (default: VG_DOMAIN, else 0)")
      ->check(CLI::Range(0, 232));
  app.add_option("--topics", topics, "comma-separated topics to print");
  app.add_option("--count", count, "exit after this many samples (0: no limit)");
  app.add_option("--timeout", timeout_s, "exit after this many seconds (0: no limit)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--config", config, "Cyclone DDS XML configuration file")->check(CLI::ExistingFile);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help is 0; any bad argument is 2
  }

  std::vector<TopicKind> kinds;
  try {
    kinds = parse_topics(topics);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "vg-dds-echo: --topics: %s\n", e.what());
    return 2;
  }

  // Signals are taken by a thread of ours with sigwait, never by DDS threads.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  try {
    if (config.empty() && !std::getenv("CYCLONEDDS_URI")) {
      ::setenv("CYCLONEDDS_URI", "file://" VG_DDS_CONFIG, 1);
    }
    const dds_domainid_t id =
        domain ? static_cast<dds_domainid_t>(*domain) : domain_from_env(0);
    Participant p = config.empty() ? Participant(id) : Participant::with_config_file(id, config);

    ReaderEvents events;
    events.on_liveliness_changed = [](const LivelinessChanged& st) {
      std::fprintf(stderr, "vg-dds-echo: writers alive %u (%+d), not alive %u (%+d)\n",
                   st.alive_count, st.alive_count_change, st.not_alive_count,
                   st.not_alive_count_change);
    };
    events.on_requested_incompatible_qos = [](const IncompatibleQos& st) {
      std::fprintf(stderr, "vg-dds-echo: a writer with incompatible QoS (%s) was ignored\n",
                   st.last_policy.c_str());
    };
    SampleSubscriber sub(p, kinds, events);

    std::atomic<bool> stop{false};
    std::thread signal_waiter([&] {
      int sig = 0;
      sigwait(&stop_signals, &sig);
      stop.store(true);
      sub.wake();
    });

    const auto start = std::chrono::steady_clock::now();
    const auto deadline =
        start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                    std::chrono::duration<double>(timeout_s > 0 ? timeout_s : 1e9));
    std::uint64_t printed = 0;
    std::fprintf(stderr, "vg-dds-echo: domain %d, waiting for samples\n", static_cast<int>(id));
    while (!stop.load() && (count == 0 || printed < count) &&
           std::chrono::steady_clock::now() < deadline) {
      sub.wait(std::chrono::milliseconds(100));
      for (const auto& s : sub.take_all()) {
        std::printf("%s\n", vg::record::to_jsonl(s).c_str());
        ++printed;
        if (count && printed >= count) break;
      }
      std::fflush(stdout);
    }
    if (sub.rejected() > 0) {
      std::fprintf(stderr, "vg-dds-echo: %llu invalid samples dropped\n",
                   static_cast<unsigned long long>(sub.rejected()));
    }
    // Release the signal thread.
    if (!stop.load()) pthread_kill(signal_waiter.native_handle(), SIGTERM);
    signal_waiter.join();
    return (count && printed < count) ? 3 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vg-dds-echo: %s\n", e.what());
    return 1;
  }
}
