// vg-ros2-bridge: subscribes to the Vision Graph topics and republishes them in ROS 2's shapes
// (docs/dds.md, "ROS 2"): rt/vg/<device>/pose as geometry_msgs/PoseStamped, trigger edges as
// std_msgs/Bool on rt/vg/<device>/trigger, the laser cursor as geometry_msgs/PointStamped on
// rt/vg/<device>/cursor. Exit codes: 0 done, 2 bad command line, 5 DDS error.
#include <iostream>
#include <optional>
#include <string>

#include "vg/cli/parse.hpp"

#include "vg/cli/interrupt.hpp"
#include "vg/dds/drain.hpp"
#include "vg/dds/participant.hpp"
#include "vg/dds/sample_subscriber.hpp"
#include "vg/ros2/bridge.hpp"
#include "vg/ros2/names.hpp"

namespace {

struct Options {
  int domain{-1};
  double duration{0};
  vg::ros2::BridgeOptions bridge;
  std::string clock{"monotonic"};
};

void add_options(CLI::App& app, Options& o) {
  app.footer(R"(Examples:
  vg-ros2-bridge                        until Ctrl-C, on VG_DOMAIN (or 0)
  vg-ros2-bridge --frame-id camera_link --cursor-frame-id screen
ROS 2 sees /vg/<device>/pose, /vg/<device>/trigger, /vg/<device>/cursor (reliable, keep last 10).
Uses CYCLONEDDS_URI (the project ships config/cyclonedds-loopback.xml).
Exit codes: 0 done, 2 bad command line, 5 DDS error.)");
  app.add_option("--domain", o.domain, "DDS domain id (default VG_DOMAIN, VG_TEST_DOMAIN or 0)")
      ->check(CLI::Range(0, 232));
  app.add_option("--duration", o.duration, "exit after this many seconds (default: run)")
      ->check(CLI::NonNegativeNumber);
  const auto frame = [](const std::string& v) {
    const auto why = vg::ros2::frame_id_error(v);
    return why ? "'" + v + "': " + *why : std::string();
  };
  app.add_option("--clock", o.clock,
                 "the trackers' --clock, the clock of the capture stamps: monotonic (default: "
                 "moved onto CLOCK_REALTIME here) or realtime (ROS time already)")
      ->check(CLI::IsMember({"monotonic", "realtime"}));
  app.add_option("--frame-id", o.bridge.frame_id, "frame id of the poses")
      ->capture_default_str()
      ->check(frame);
  app.add_option("--cursor-frame-id", o.bridge.cursor_frame_id,
                 "frame id of the cursor (screen pixels)")
      ->capture_default_str()
      ->check(frame);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vg-ros2-bridge: the Vision Graph topics in ROS 2's message shapes"};
  Options o;
  add_options(app, o);
  if (const auto code = vg::cli::parse_command_line(app, argc, argv)) return *code;

  o.bridge.stamps = *vg::parse_stamp_clock(o.clock);
  const auto& stop = vg::cli::stop_on_interrupt();
  const auto log = [](const std::string& line) { std::cerr << "vg-ros2-bridge: " << line << '\n'; };
  std::optional<vg::dds::Participant> participant;
  std::optional<vg::dds::SampleSubscriber> subscriber;
  std::optional<vg::ros2::Bridge> bridge;
  try {
    participant.emplace(vg::dds::domain_or_env(o.domain));
    using K = vg::dds::TopicKind;
    subscriber.emplace(*participant, std::vector<K>{K::Pose6, K::Pose4, K::Trigger, K::Cursor});
    bridge.emplace(*participant, o.bridge, log);
    std::cerr << "vg-ros2-bridge: domain " << participant->domain_id() << ", frame ids '"
              << o.bridge.frame_id << "' (poses), '" << o.bridge.cursor_frame_id
              << "' (cursor), capture stamps on " << o.clock << "\n";
    vg::dds::drain_until(
        *subscriber, stop, o.duration, [&](const auto& sample) { bridge->handle(sample); },
        [&](const auto& gone) { bridge->device_gone(gone.topic, gone.device); });
  } catch (const std::exception& e) {
    std::cerr << "vg-ros2-bridge: DDS: " << e.what() << '\n';
    return 5;
  }
  const auto& c = bridge->counts();
  std::cerr << "vg-ros2-bridge: published " << c.poses << " poses, " << c.triggers
            << " trigger edges, " << c.cursors
            << " cursors; not published: " << c.lost_not_published
            << " lost poses or hidden cursors, " << c.refused_device_samples
            << " samples of devices with no ROS 2 name\n";
  return 0;
}
