// A Fast DDS program built from idl/vg_topics.idl by fastddsgen, to check Vision Graph against
// another DDS vendor (docs/dds.md, "Other DDS vendors"). Domain from VG_DOMAIN, else
// VG_TEST_DOMAIN, else 0; the
// transport from FASTRTPS_DEFAULT_PROFILES_FILE (config/fastdds-loopback.xml). Stamps are
// CLOCK_MONOTONIC nanoseconds, the clock of the tracker's capture_ns.
//   fastdds_probe read SECONDS    a default-QoS reader of vg/pose6 (Fast DDS: best effort):
//                                 prints "start T", "matched T", "sample T FRAME CAPTURE_NS"
//                                 for the first 3 samples, "unmatched T" when the writer is gone
//                                 (its lease or its participant's ran out), "participant-gone T",
//                                 then "count N" at the end
//   fastdds_probe dump SECONDS    the same reader, printing every sample as "pose6 DEVICE FRAME
//                                CAPTURE_NS STATE x y z qw qx qy qz rx ry rz LEDS REPROJ"
//                                (doubles with 17 digits), then "count N"
//   fastdds_probe write SECONDS   a default-QoS writer (reliable, transient local, infinite
//                                 liveliness lease) of vg/pose6 device "fastdds", 50 Hz
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <thread>

#include "vg_topicsPubSubTypes.h"

using namespace eprosima::fastdds::dds;

namespace {

long long now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

void dump(const vg::msg::Pose6& s) {
  const auto& p = s.position_m();
  const auto& q = s.quaternion_wxyz();
  const auto& e = s.euler_deg();
  std::printf(
      "pose6 %s %lld %lld %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %u "
      "%.17g\n",
      s.device_id().c_str(), static_cast<long long>(s.frame()),
      static_cast<long long>(s.capture_ns()), static_cast<int>(s.state()), p[0], p[1], p[2], q[0],
      q[1], q[2], q[3], e[0], e[1], e[2], static_cast<unsigned>(s.leds_seen()), s.reproj_px());
}

class Listener : public DomainParticipantListener {
 public:
  bool dump_all{false};
  std::atomic<long long> count{0};
  void on_subscription_matched(DataReader*, const SubscriptionMatchedStatus& st) override {
    std::printf("%s %lld\n", st.current_count_change > 0 ? "matched" : "unmatched", now_ns());
    std::fflush(stdout);
  }
  void on_requested_incompatible_qos(DataReader*,
                                     const RequestedIncompatibleQosStatus& st) override {
    std::printf("incompatible %lld policy %u\n", now_ns(),
                static_cast<unsigned>(st.last_policy_id));
    std::fflush(stdout);
  }
  void on_participant_discovery(
      DomainParticipant*, eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using S = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    if (info.status == S::REMOVED_PARTICIPANT || info.status == S::DROPPED_PARTICIPANT) {
      std::printf("participant-gone %lld\n", now_ns());
      std::fflush(stdout);
    }
  }
  void on_liveliness_changed(DataReader*, const LivelinessChangedStatus& st) override {
    std::printf("%s %lld\n", st.alive_count_change > 0 ? "alive" : "not-alive", now_ns());
    std::fflush(stdout);
  }
  void on_data_available(DataReader* reader) override {
    vg::msg::Pose6 s;
    SampleInfo info;
    while (reader->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (dump_all) {
        count.fetch_add(1);
        dump(s);
        std::fflush(stdout);
      } else if (count.fetch_add(1) < 3) {
        std::printf("sample %lld %lld %lld %s\n", now_ns(), static_cast<long long>(s.frame()),
                    static_cast<long long>(s.capture_ns()), s.device_id().c_str());
        std::fflush(stdout);
      }
    }
  }
};

int run(const std::string& mode, double seconds) {
  const bool write = mode == "write";
  const char* d = std::getenv("VG_DOMAIN");
  if (!d) d = std::getenv("VG_TEST_DOMAIN");
  const int domain = d ? std::atoi(d) : 0;
  Listener listener;
  listener.dump_all = mode == "dump";
  auto* factory = DomainParticipantFactory::get_instance();
  // Without data_on_readers, which would take the place of the reader's on_data_available.
  DomainParticipant* p =
      factory->create_participant(domain, PARTICIPANT_QOS_DEFAULT, &listener,
                                  StatusMask::all() >> StatusMask::data_on_readers());
  if (!p) return 1;
  TypeSupport type(new vg::msg::Pose6PubSubType());
  type.register_type(p);
  Topic* topic = p->create_topic("vg/pose6", type.get_type_name(), TOPIC_QOS_DEFAULT);
  std::printf("start %lld\n", now_ns());
  std::fflush(stdout);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  if (write) {
    Publisher* pub = p->create_publisher(PUBLISHER_QOS_DEFAULT);
    DataWriter* w = pub->create_datawriter(topic, DATAWRITER_QOS_DEFAULT);
    vg::msg::Pose6 s;
    s.device_id("fastdds");
    s.state(vg::msg::TRACKING);
    s.position_m({0.01, -0.02, 0.5});
    s.quaternion_wxyz({1, 0, 0, 0});
    s.leds_seen(5);
    for (long long frame = 0; std::chrono::steady_clock::now() < end; ++frame) {
      s.frame(frame);
      s.capture_ns(now_ns());
      s.publish_ns(now_ns());
      w->write(&s);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  } else {
    Subscriber* sub = p->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
    sub->create_datareader(topic, DATAREADER_QOS_DEFAULT, &listener);
    while (std::chrono::steady_clock::now() < end)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::printf("count %lld\n", listener.count.load());
  }
  p->delete_contained_entities();
  factory->delete_participant(p);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  const double seconds = argc > 2 ? std::atof(argv[2]) : 5;
  if (mode != "read" && mode != "dump" && mode != "write") {
    std::fprintf(stderr, "usage: %s read|dump|write SECONDS\n", argv[0]);
    return 2;
  }
  return run(mode, seconds);
}
