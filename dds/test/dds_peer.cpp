// A helper process for the two-process tests, in the mode the test asks for. Domain from
// VG_TEST_DOMAIN, config from CYCLONEDDS_URI (both inherited from the test).
//   vg_dds_test_peer echo        answer every pose6 "ping" with the same sample as "pong"
//   vg_dds_test_peer publish D   publish tracking pose6 samples of device D every 20 ms
//   vg_dds_test_peer publish-no-lease D   the same from a writer that offers an infinite
//                                liveliness lease (another vendor's default)
//   vg_dds_test_peer screen-volatile D   a screen writer offering volatile durability (which
//                                the project's transient-local screen readers cannot match),
//                                writing every 100 ms
//   vg_dds_test_peer read-reliable   a pose6 reader requesting reliability, which the
//                                project's best-effort pose writers do not offer
//   vg_dds_test_peer screen D    publish one screen calibration of device D, print
//                                "published", then stay alive
//   vg_dds_test_peer flood-ids N  once a pose6 reader matched, publish one tracking pose6
//                                sample for each of N distinct device ids (flood-0, flood-1,
//                                ...), print "flooded", then stay alive with the writer (and so
//                                its instances) registered
// Every mode ends by itself after 30 s so that a crashed test leaves no process behind.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <thread>

#include "vg/core/clock.hpp"
#include "vg/dds/convert.hpp"
#include "vg/dds/reader.hpp"
#include "vg/dds/sample_publisher.hpp"
#include "vg/dds/writer.hpp"

namespace {

using namespace std::chrono_literals;
using namespace vg::dds;
constexpr auto kMaxLife = 30s;

int echo(const Participant& p) {
  Reader<vg_msg_Pose6> pings(p);
  Writer<vg_msg_Pose6> pongs(p);
  const auto end = std::chrono::steady_clock::now() + kMaxLife;
  while (std::chrono::steady_clock::now() < end) {
    if (!pings.wait_for_data(100ms)) continue;
    for (vg_msg_Pose6 s : pings.take_all()) {
      if (std::strcmp(s.device_id, "ping") != 0) continue;  // our own pongs come back too
      if (s.frame < 0) return 0;
      std::strcpy(s.device_id, "pong");
      pongs.write(s);
    }
  }
  return 0;
}

int publish_no_lease(const Participant& p, const std::string& device) {
  QosProfile qos = profile_for(TopicKind::Pose6);
  qos.liveliness_lease.reset();
  Writer<vg_msg_Pose6> writer(p, qos);
  vg::record::Pose6Sample s;
  s.header.device = device;
  s.state = vg::record::TrackingState::Tracking;
  s.position_m = std::array<double, 3>{0, 0, 0.5};
  s.quaternion_wxyz = std::array<double, 4>{1, 0, 0, 0};
  s.euler_deg = std::array<double, 3>{0, 0, 0};
  s.leds = 5;
  const auto end = std::chrono::steady_clock::now() + kMaxLife;
  for (std::int64_t frame = 0; std::chrono::steady_clock::now() < end; ++frame) {
    s.header.frame = frame;
    s.header.capture_ns = vg::monotonic_now_ns();
    writer.write(to_wire(s));
    std::this_thread::sleep_for(20ms);
  }
  return 0;
}

int publish(const Participant& p, const std::string& device) {
  SamplePublisher pub(p);
  vg::record::Pose6Sample s;
  s.header.device = device;
  s.state = vg::record::TrackingState::Tracking;
  s.quaternion_wxyz = std::array<double, 4>{1, 0, 0, 0};
  s.euler_deg = std::array<double, 3>{0, 0, 0};
  s.leds = 5;
  const auto end = std::chrono::steady_clock::now() + kMaxLife;
  for (std::int64_t frame = 0; std::chrono::steady_clock::now() < end; ++frame) {
    s.header.frame = frame;
    s.header.capture_ns = vg::monotonic_now_ns();
    s.position_m = std::array<double, 3>{0.001 * static_cast<double>(frame % 100), 0, 0.5};
    pub.publish(s);
    std::this_thread::sleep_for(20ms);
  }
  return 0;
}

int flood_ids(const Participant& p, long count) {
  SamplePublisher pub(p);
  vg::record::Pose6Sample s;
  s.state = vg::record::TrackingState::Tracking;
  s.position_m = std::array<double, 3>{0, 0, 0.5};
  s.quaternion_wxyz = std::array<double, 4>{1, 0, 0, 0};
  s.euler_deg = std::array<double, 3>{0, 0, 0};
  s.leds = 5;
  if (!pub.wait_for_readers(TopicKind::Pose6, 1, 10s)) return 1;
  for (long i = 0; i < count; ++i) {
    s.header.device = "flood-" + std::to_string(i);
    s.header.frame = i;
    s.header.capture_ns = vg::monotonic_now_ns();
    pub.publish(s);
    // Best effort: paced so that loopback's socket buffers do not drop most of the flood.
    if (i % 500 == 499) std::this_thread::sleep_for(2ms);
  }
  std::printf("flooded\n");
  std::fflush(stdout);
  std::this_thread::sleep_for(kMaxLife);
  return 0;
}

int screen_volatile(const Participant& p, const std::string& device) {
  QosProfile qos = profile_for(TopicKind::Screen);
  qos.durability = QosProfile::Durability::Volatile;
  Writer<vg_msg_Screen> writer(p, qos);
  vg_msg_Screen s{};
  std::strncpy(s.device_id, device.c_str(), sizeof s.device_id - 1);
  const auto end = std::chrono::steady_clock::now() + kMaxLife;
  while (std::chrono::steady_clock::now() < end) {
    writer.write(s);
    std::this_thread::sleep_for(100ms);
  }
  return 0;
}

int read_reliable(const Participant& p) {
  QosProfile qos = reader_profile_for(TopicKind::Pose6);
  qos.reliability = QosProfile::Reliability::Reliable;
  Reader<vg_msg_Pose6> reader(p, qos);
  std::this_thread::sleep_for(kMaxLife);
  return 0;
}

int screen(const Participant& p, const std::string& device) {
  SamplePublisher pub(p);
  vg::record::ScreenSample s;
  s.header = {device, 9, vg::monotonic_now_ns(), 0};
  s.corners_px = {{{10, 20}, {600, 22}, {610, 470}, {12, 460}}};
  s.homography = {1.7, 0.01, -17, 0.02, 1.6, -32, 1e-5, 2e-5, 1};
  s.camera_width = 640;
  s.camera_height = 480;
  pub.publish(s);
  std::printf("published\n");
  std::fflush(stdout);
  std::this_thread::sleep_for(kMaxLife);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string mode = argc > 1 ? argv[1] : "";
    const std::string device = argc > 2 ? argv[2] : "peer";
    Participant p(domain_from_env());
    if (mode == "echo") return echo(p);
    if (mode == "publish") return publish(p, device);
    if (mode == "publish-no-lease") return publish_no_lease(p, device);
    if (mode == "screen") return screen(p, device);
    if (mode == "screen-volatile") return screen_volatile(p, device);
    if (mode == "read-reliable") return read_reliable(p);
    if (mode == "flood-ids") return flood_ids(p, std::stol(device));
    std::fprintf(stderr,
                 "usage: %s echo | publish DEVICE | publish-no-lease DEVICE | screen DEVICE | "
                 "screen-volatile DEVICE | read-reliable | flood-ids N\n",
                 argv[0]);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vg_dds_test_peer: %s\n", e.what());
    return 1;
  }
}
