// A Fast DDS reader of a ROS 2 topic of vg-ros2-bridge, to check the bridge against another
// vendor (docs/dds.md, "ROS 2"): rt/vg/<device>/pose, type geometry_msgs::msg::dds_::PoseStamped_,
// with the QoS of a ROS 2 subscription by default (reliable, volatile, keep last 10). The
// sample's bytes are taken as they arrive (a raw type of that name) and decoded with the type
// fastddsgen generated from idl/ros2/. Domain from VG_DOMAIN, else VG_TEST_DOMAIN, else 0;
// transport from FASTRTPS_DEFAULT_PROFILES_FILE (config/fastdds-loopback.xml). Stamps: T is
// CLOCK_MONOTONIC ns.
//   fastdds_ros2_probe DEVICE SECONDS   prints "start T", "writer T TOPIC TYPE" for each writer
//       discovered, "matched T" / "unmatched T", then per sample
//       "pose T SEC NANOSEC FRAME_ID px py pz qx qy qz qw HEX" (doubles with 17 digits, HEX the
//       serialised bytes, encapsulation first), then "count N"
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <thread>
#include <vector>

#include "geometry_msgs/msg/PoseStampedPubSubTypes.h"

using namespace eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::SerializedPayload_t;

namespace {

long long now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

// The serialised sample as it arrived: a type of PoseStamped's name that keeps the bytes.
class RawPoseStamped : public TopicDataType {
 public:
  RawPoseStamped() {
    setName("geometry_msgs::msg::dds_::PoseStamped_");
    m_typeSize = 4096;
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, SerializedPayload_t* payload) override {
    const auto& v = *static_cast<std::vector<unsigned char>*>(data);
    if (v.size() > payload->max_size) return false;
    std::memcpy(payload->data, v.data(), v.size());
    payload->length = static_cast<uint32_t>(v.size());
    return true;
  }
  bool deserialize(SerializedPayload_t* payload, void* data) override {
    auto& v = *static_cast<std::vector<unsigned char>*>(data);
    v.assign(payload->data, payload->data + payload->length);
    return true;
  }
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] {
      return static_cast<uint32_t>(static_cast<std::vector<unsigned char>*>(data)->size());
    };
  }
  void* createData() override { return new std::vector<unsigned char>(); }
  void deleteData(void* data) override { delete static_cast<std::vector<unsigned char>*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

void print_pose(const std::vector<unsigned char>& bytes) {
  SerializedPayload_t payload(static_cast<uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<uint32_t>(bytes.size());
  geometry_msgs::msg::dds_::PoseStamped_PubSubType decoder;
  geometry_msgs::msg::dds_::PoseStamped_ m;
  if (!decoder.deserialize(&payload, &m)) {
    std::printf("undecodable %lld\n", now_ns());
    return;
  }
  const auto& p = m.pose().position();
  const auto& q = m.pose().orientation();
  std::printf("pose %lld %d %u %s %.17g %.17g %.17g %.17g %.17g %.17g %.17g ", now_ns(),
              m.header().stamp().sec(), m.header().stamp().nanosec(), m.header().frame_id().c_str(),
              p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w());
  for (unsigned char c : bytes) std::printf("%02x", c);
  std::printf("\n");
}

class Listener : public DomainParticipantListener {
 public:
  std::atomic<long long> count{0};
  void on_subscription_matched(DataReader*, const SubscriptionMatchedStatus& st) override {
    std::printf("%s %lld\n", st.current_count_change > 0 ? "matched" : "unmatched", now_ns());
    std::fflush(stdout);
  }
  void on_publisher_discovery(DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    using S = eprosima::fastrtps::rtps::WriterDiscoveryInfo;
    if (info.status != S::DISCOVERED_WRITER) return;
    std::printf("writer %lld %s %s\n", now_ns(), info.info.topicName().c_str(),
                info.info.typeName().c_str());
    std::fflush(stdout);
  }
  void on_data_available(DataReader* reader) override {
    std::vector<unsigned char> bytes;
    SampleInfo info;
    while (reader->take_next_sample(&bytes, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      count.fetch_add(1);
      print_pose(bytes);
      std::fflush(stdout);
    }
  }
};

int run(const std::string& device, double seconds) {
  const char* d = std::getenv("VG_DOMAIN");
  if (!d) d = std::getenv("VG_TEST_DOMAIN");
  const int domain = d ? std::atoi(d) : 0;
  Listener listener;
  auto* factory = DomainParticipantFactory::get_instance();
  DomainParticipant* p =
      factory->create_participant(domain, PARTICIPANT_QOS_DEFAULT, &listener,
                                  StatusMask::all() >> StatusMask::data_on_readers());
  if (!p) return 1;
  TypeSupport type(new RawPoseStamped());
  type.register_type(p);
  const std::string name = "rt/vg/" + device + "/pose";
  Topic* topic = p->create_topic(name, type.get_type_name(), TOPIC_QOS_DEFAULT);
  std::printf("start %lld\n", now_ns());
  std::fflush(stdout);
  DataReaderQos qos = DATAREADER_QOS_DEFAULT;  // a ROS 2 subscription's default profile
  qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = VOLATILE_DURABILITY_QOS;
  qos.history().kind = KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 10;
  Subscriber* sub = p->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  sub->create_datareader(topic, qos, &listener);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::printf("count %lld\n", listener.count.load());
  std::fflush(stdout);
  p->delete_contained_entities();
  factory->delete_participant(p);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s DEVICE SECONDS\n", argv[0]);
    return 2;
  }
  return run(argv[1], std::atof(argv[2]));
}
