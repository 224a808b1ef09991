// vg-echo: subscribes to every Vision Graph topic and prints one JSONL line per sample it
// receives (the record format of docs/design.md 6, with "received_ns" added), for the demo and
// for checking a tracker from another process. A writer whose QoS no reader of it can match
// (incompatible QoS) is named on stderr when found and in the closing summary. A device whose
// writers on a topic are gone (lease expired: the tracker died or its network went; or it left)
// is named on stderr when noticed, with the time, and again when its samples come back, so a
// tracker on another host can be watched from here. Exit codes: 0 done, 2 bad command line,
// 5 DDS domain cannot be created.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "vg/cli/interrupt.hpp"
#include "vg/cli/parse.hpp"
#include "vg/core/clock.hpp"
#include "vg/dds/participant.hpp"
#include "vg/dds/qos.hpp"
#include "vg/dds/sample_subscriber.hpp"
#include "vg/record/jsonl_codec.hpp"
#include "vg/record/validate.hpp"

namespace {

struct EchoOptions {
  int domain{-1};
  long long count{0};
  double duration{0};
  bool no_status{false};
};

void add_options(CLI::App& app, EchoOptions& o) {
  app.footer(R"(Examples:
  vg-echo                          all topics on VG_DOMAIN (or 0) until Ctrl-C
  vg-echo --domain 7 --count 100   stop after 100 samples
  vg-echo --duration 5 --no-status
Uses CYCLONEDDS_URI (the project ships config/cyclonedds-loopback.xml).
Exit codes: 0 done, 2 bad command line, 3 --count not reached before --duration, 5 DDS error.)");
  app.add_option("--domain", o.domain, "DDS domain id (default VG_DOMAIN, VG_TEST_DOMAIN or 0)")
      ->check(CLI::Range(0, 232));
  app.add_option("--count", o.count, "exit after this many samples")->check(CLI::NonNegativeNumber);
  app.add_option("--duration", o.duration, "exit after this many seconds")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--no-status", o.no_status, "do not subscribe to vg/status");
}

std::vector<vg::dds::TopicKind> topics(bool no_status) {
  using vg::dds::TopicKind;
  std::vector<TopicKind> kinds{TopicKind::Pose6,  TopicKind::Pose4,  TopicKind::Trigger,
                               TopicKind::Cursor, TopicKind::Screen, TopicKind::Observation6};
  if (!no_status) kinds.push_back(TopicKind::Status);
  return kinds;
}

// "pose6,pose4,...": the topics subscribed, without their "vg/" prefix.
std::string topic_list(const std::vector<vg::dds::TopicKind>& kinds) {
  std::string list;
  for (const auto kind : kinds) {
    const std::string_view name = vg::dds::topic_name(kind);
    if (!list.empty()) list += ',';
    list += name.substr(name.find('/') + 1);
  }
  return list;
}

// Incompatible QoS of the participant's readers: each event on stderr as found, each topic and
// policy once in the closing summary.
class QosMismatches {
 public:
  explicit QosMismatches(const vg::dds::Participant& participant) : participant_(participant) {}
  void report() {
    for (const auto& m : participant_.take_qos_mismatches()) {
      std::cerr << "vg-echo: DDS: " << vg::dds::describe(m) << '\n';
      const std::string what = m.topic + " " + m.policy;
      if (std::find(names_.begin(), names_.end(), what) == names_.end()) names_.push_back(what);
    }
  }
  const std::vector<std::string>& names() const { return names_; }  // "vg/pose6 Liveliness"

 private:
  const vg::dds::Participant& participant_;
  std::vector<std::string> names_;
};

// The samples Cyclone's receive thread took, each stamped when it arrived: taken in the
// DATA_AVAILABLE callback, so received_ns does not include waking the printing thread.
class Arrivals {
 public:
  explicit Arrivals(vg::dds::SampleSubscriber& subscriber) : subscriber_(subscriber) {
    subscriber_.on_data_available([this] { take(); });
  }
  struct Arrival {
    vg::record::Sample sample;
    vg::Nanos received_ns;
  };
  struct Departure {
    vg::dds::SampleSubscriber::DeviceGone gone;
    vg::Nanos noticed_ns;
  };
  struct Batch {
    std::vector<Arrival> arrivals;
    std::vector<Departure> departures;
  };
  // Waits up to `timeout` for samples; returns what arrived and left since the last call, in
  // order.
  Batch wait(std::chrono::milliseconds timeout) {
    std::unique_lock l(m_);
    cv_.wait_for(l, timeout,
                 [this] { return !pending_.arrivals.empty() || !pending_.departures.empty(); });
    return std::exchange(pending_, {});
  }

 private:
  void take() {
    std::lock_guard l(m_);
    const vg::Nanos received = vg::monotonic_now_ns();
    std::vector<vg::dds::SampleSubscriber::DeviceGone> gone;
    for (auto& s : subscriber_.take_all(gone))
      pending_.arrivals.push_back({std::move(s), received});
    for (auto& g : gone) pending_.departures.push_back({std::move(g), received});
    if (!pending_.arrivals.empty() || !pending_.departures.empty()) cv_.notify_one();
  }
  vg::dds::SampleSubscriber& subscriber_;
  std::mutex m_;
  std::condition_variable cv_;
  Batch pending_;
};

// Devices whose writers went away on a topic, named on stderr when noticed and when they are
// back ("vg-echo: vg/pose6 'left-hand': gone at 123 ns" ... "back at 456 ns", monotonic clock,
// the clock of received_ns).
class Presence {
 public:
  void left(const Arrivals::Departure& d) {
    const std::string topic(vg::dds::topic_name(d.gone.topic));
    if (!gone_.insert({topic, d.gone.device}).second) return;
    std::cerr << "vg-echo: " << topic << " '" << d.gone.device << "': gone at " << d.noticed_ns
              << " ns (no live writer)\n";
  }
  void arrived(const Arrivals::Arrival& a) {
    if (gone_.empty()) return;
    const std::string topic =
        std::string("vg/") + vg::record::topic_of(a.sample);  // as DDS names it
    const std::string& device =
        std::visit([](const auto& s) -> const std::string& { return s.header.device; }, a.sample);
    if (gone_.erase({topic, device}) == 0) return;
    std::cerr << "vg-echo: " << topic << " '" << device << "': back at " << a.received_ns
              << " ns\n";
  }

 private:
  std::set<std::pair<std::string, std::string>> gone_;
};

// Prints what arrives until a signal, --count or --duration; returns the samples printed.
long long echo(Arrivals& arrivals, QosMismatches& qos, const EchoOptions& o) {
  const vg::Nanos end =
      o.duration > 0 ? vg::monotonic_now_ns() + static_cast<vg::Nanos>(o.duration * 1e9) : 0;
  long long printed = 0;
  Presence presence;
  const auto& stop = vg::cli::stop_on_interrupt();
  while (!stop.load() && (o.count == 0 || printed < o.count)) {
    if (end && vg::monotonic_now_ns() >= end) break;
    auto got = arrivals.wait(std::chrono::milliseconds(100));
    qos.report();
    // In the order Cyclone's receive thread saw them: a departure follows the samples taken
    // with it (same stamp) and precedes later ones.
    auto next_departure = got.departures.begin();
    for (const auto& a : got.arrivals) {
      for (; next_departure != got.departures.end() && next_departure->noticed_ns < a.received_ns;
           ++next_departure)
        presence.left(*next_departure);
      presence.arrived(a);
      nlohmann::json j = vg::record::to_json_object(a.sample);
      j["received_ns"] = a.received_ns;
      std::fputs((j.dump() + "\n").c_str(), stdout);
      ++printed;
      if (o.count && printed >= o.count) break;
    }
    for (; next_departure != got.departures.end(); ++next_departure) presence.left(*next_departure);
    std::fflush(stdout);
  }
  qos.report();
  return printed;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vg-echo: print every Vision Graph DDS sample as one JSON line"};
  EchoOptions o;
  add_options(app, o);
  if (const auto code = vg::cli::parse_command_line(app, argc, argv)) return *code;

  vg::cli::stop_on_interrupt();  // before the participant: Ctrl-C during discovery counts
  std::optional<vg::dds::Participant> participant;
  std::optional<vg::dds::SampleSubscriber> subscriber;
  try {
    participant.emplace(vg::dds::domain_or_env(o.domain));
    subscriber.emplace(*participant, topics(o.no_status));
  } catch (const std::exception& e) {
    std::cerr << "vg-echo: DDS: " << e.what() << '\n';
    return 5;
  }
  std::cerr << "vg-echo: listening on domain " << participant->domain_id() << " ("
            << topic_list(topics(o.no_status)) << ")\n";
  QosMismatches qos(*participant);
  Arrivals arrivals(*subscriber);
  const long long printed = echo(arrivals, qos, o);
  std::cerr << "vg-echo: " << printed << " samples";
  if (subscriber->rejected()) std::cerr << ", " << subscriber->rejected() << " invalid dropped";
  if (const auto over = subscriber->refused_over_instance_limit()) {
    std::cerr << ", " << over << " of new devices refused (at most " << vg::dds::kMaxReaderInstances
              << " devices a topic)";
  }
  const auto& mismatched = qos.names();
  for (std::size_t i = 0; i < mismatched.size(); ++i)
    std::cerr << (i == 0 ? "; incompatible QoS (writers not matched): " : ", ") << mismatched[i];
  std::cerr << '\n';
  subscriber.reset();  // no more callbacks into `arrivals` from here
  return (o.count && printed < o.count) ? 3 : 0;
}
