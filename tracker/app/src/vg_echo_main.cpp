// vg-echo: subscribes to every Vision Graph topic and prints one JSONL line per sample it
// receives (the record format of docs/design.md 6, with "received_ns" added), for the demo and
// for checking a tracker from another process. A writer whose QoS no reader of it can match
// (incompatible QoS) is named on stderr when found and in the closing summary. Exit codes: 0 done,
// 2 bad command line, 5 DDS domain cannot be created.
#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli11.hpp"
#include "vg/core/clock.hpp"
#include "vg/dds/participant.hpp"
#include "vg/dds/sample_subscriber.hpp"
#include "vg/record/jsonl_codec.hpp"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

std::string topic_list() { return "pose6,pose4,trigger,cursor,screen,status"; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vg-echo: print every Vision Graph DDS sample as one JSON line"};
  app.footer(R"(Examples:
  vg-echo                          all topics on VG_DOMAIN (or 0) until Ctrl-C
  vg-echo --domain 7 --count 100   stop after 100 samples
  vg-echo --duration 5 --no-status
Uses CYCLONEDDS_URI (the project ships config/cyclonedds-loopback.xml).
Exit codes: 0 done, 2 bad command line, 3 --count not reached before --duration, 5 DDS error.)");
  int domain = -1;
  long long count = 0;
  double duration = 0;
  bool no_status = false;
  app.add_option("--domain", domain, "DDS domain id (default VG_DOMAIN or 0)")
      ->check(CLI::Range(0, 232));
  app.add_option("--count", count, "exit after this many samples")->check(CLI::NonNegativeNumber);
  app.add_option("--duration", duration, "exit after this many seconds")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--no-status", no_status, "do not subscribe to vg/status");
  CLI11_PARSE(app, argc, argv);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  using vg::dds::TopicKind;
  std::optional<vg::dds::Participant> participant;
  std::optional<vg::dds::SampleSubscriber> subscriber;
  try {
    participant.emplace(
        static_cast<dds_domainid_t>(domain >= 0 ? domain : vg::dds::domain_from_env(0)));
    if (no_status)
      subscriber.emplace(*participant, std::initializer_list<TopicKind>{
                                           TopicKind::Pose6, TopicKind::Pose4, TopicKind::Trigger,
                                           TopicKind::Cursor, TopicKind::Screen});
    else
      subscriber.emplace(*participant,
                         std::initializer_list<TopicKind>{TopicKind::Pose6, TopicKind::Pose4,
                                                          TopicKind::Trigger, TopicKind::Cursor,
                                                          TopicKind::Screen, TopicKind::Status});
  } catch (const std::exception& e) {
    std::cerr << "vg-echo: DDS: " << e.what() << '\n';
    return 5;
  }
  std::cerr << "vg-echo: listening on domain " << participant->domain_id() << " (" << topic_list()
            << ")\n";
  const vg::Nanos end =
      duration > 0 ? vg::monotonic_now_ns() + static_cast<vg::Nanos>(duration * 1e9) : 0;
  long long printed = 0;
  std::vector<std::string> mismatched;  // "vg/pose6 Liveliness", once each
  const auto report_mismatches = [&] {
    for (const auto& m : participant->take_qos_mismatches()) {
      std::cerr << "vg-echo: DDS: " << vg::dds::describe(m) << '\n';
      const std::string what = m.topic + " " + m.policy;
      if (std::find(mismatched.begin(), mismatched.end(), what) == mismatched.end())
        mismatched.push_back(what);
    }
  };
  while (!g_stop.load() && (count == 0 || printed < count)) {
    if (end && vg::monotonic_now_ns() >= end) break;
    subscriber->wait(std::chrono::milliseconds(100));
    report_mismatches();
    const vg::Nanos received = vg::monotonic_now_ns();
    for (const auto& sample : subscriber->take_all()) {
      nlohmann::json j = vg::record::to_json_object(sample);
      j["received_ns"] = received;
      std::fputs((j.dump() + "\n").c_str(), stdout);
      ++printed;
      if (count && printed >= count) break;
    }
    std::fflush(stdout);
  }
  report_mismatches();
  std::cerr << "vg-echo: " << printed << " samples";
  if (subscriber->rejected()) std::cerr << ", " << subscriber->rejected() << " invalid dropped";
  for (std::size_t i = 0; i < mismatched.size(); ++i)
    std::cerr << (i == 0 ? "; incompatible QoS (writers not matched): " : ", ") << mismatched[i];
  std::cerr << '\n';
  return (count && printed < count) ? 3 : 0;
}
