// vg-pointer: the laser's cursor as the X11 desktop pointer (docs/pointer.md). Subscribes to
// vg/cursor and vg/trigger, moves the pointer with XTest to the desktop pixel under the cursor
// (the projected screen mapped to --region) and presses / releases a button on the trigger
// edges of --trigger-device. Exit codes: 0 done, 2 bad command line, 4 X display unusable,
// 5 DDS error.
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "vg/cli/parse.hpp"

#include "vg/cli/interrupt.hpp"
#include "vg/dds/drain.hpp"
#include "vg/dds/participant.hpp"
#include "vg/dds/sample_subscriber.hpp"
#include "vg/pointer/cursor_follower.hpp"
#include "vg/pointer/xtest_pointer.hpp"

namespace {

struct Options {
  int domain{-1};
  double duration{0};
  std::string display;
  std::string region;
  vg::pointer::FollowOptions follow;
};

void add_options(CLI::App& app, Options& o) {
  app.footer(R"(Examples:
  vg-pointer                                  the first laser's cursor over the whole desktop
  vg-pointer --device laser --region 1920,0,1280,1024   the projector is the second monitor
  vg-pointer --trigger-device mouse6d --button 1         the 6-DOF mouse's trigger clicks
The laser device's trigger edges are vg-tracker's dwell and blink clicks: without
--trigger-device the cursor's device (the laser) clicks the button where the spot dwells or
blinks.
Uses CYCLONEDDS_URI (the project ships config/cyclonedds-loopback.xml).
Exit codes: 0 done, 2 bad command line, 4 X display unusable, 5 DDS error.)");
  app.add_option("--domain", o.domain, "DDS domain id (default VG_DOMAIN, VG_TEST_DOMAIN or 0)")
      ->check(CLI::Range(0, 232));
  app.add_option("--duration", o.duration, "exit after this many seconds (default: run)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--device", o.follow.device, "the cursor's device id (default: the first seen)");
  app.add_option("--trigger-device", o.follow.trigger_device,
                 "device whose trigger edges click (default: the cursor's device)");
  app.add_option("--button", o.follow.button, "X button pressed on a trigger (1 left, 3 right)")
      ->capture_default_str()
      ->check(CLI::Range(1, 9));
  app.add_option("--region", o.region,
                 "desktop region of the projected screen, X,Y,W,H (default: the whole screen)")
      ->check([](const std::string& v) {
        std::string error;
        return vg::pointer::parse_region(v, error) ? std::string() : error;
      });
  app.add_option("--display", o.display, "X display (default: $DISPLAY)");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vg-pointer: the laser's cursor as the X11 desktop pointer"};
  Options o;
  add_options(app, o);
  if (const auto code = vg::cli::parse_command_line(app, argc, argv)) return *code;

  const auto& stop = vg::cli::stop_on_interrupt();
  std::optional<vg::pointer::XTestPointer> pointer;
  try {
    pointer.emplace(o.display);
  } catch (const std::exception& e) {
    std::cerr << "vg-pointer: " << e.what() << '\n';
    return 4;
  }
  std::string error;
  o.follow.region =
      o.region.empty() ? pointer->desktop() : *vg::pointer::parse_region(o.region, error);
  const auto log = [](const std::string& line) { std::cerr << "vg-pointer: " << line << '\n'; };
  std::optional<vg::dds::Participant> participant;
  std::optional<vg::dds::SampleSubscriber> subscriber;
  try {
    participant.emplace(vg::dds::domain_or_env(o.domain));
    subscriber.emplace(*participant, std::vector<vg::dds::TopicKind>{vg::dds::TopicKind::Cursor,
                                                                     vg::dds::TopicKind::Trigger});
  } catch (const std::exception& e) {
    std::cerr << "vg-pointer: DDS: " << e.what() << '\n';
    return 5;
  }
  const auto& r = o.follow.region;
  std::cerr << "vg-pointer: domain " << participant->domain_id() << ", screen mapped to desktop "
            << r.x << "," << r.y << " " << r.width << "x" << r.height << ", button "
            << o.follow.button << " on trigger of '"
            << (o.follow.trigger_device.empty()
                    ? (o.follow.device.empty() ? "<cursor device>" : o.follow.device)
                    : o.follow.trigger_device)
            << "'\n";
  std::optional<vg::pointer::CursorFollower> follower;
  follower.emplace(*pointer, o.follow, log);
  vg::dds::drain_until(
      *subscriber, stop, o.duration, [&](const auto& sample) { follower->handle(sample); },
      [&](const auto& gone) {
        if (gone.topic == vg::dds::TopicKind::Trigger) follower->trigger_device_gone(gone.device);
      });
  const auto c = follower->counts();
  follower.reset();  // releases a held button
  std::cerr << "vg-pointer: " << c.moves << " moves, " << c.presses << " presses, " << c.releases
            << " releases; " << c.hidden << " hidden cursor samples, " << c.other_devices
            << " samples of other devices\n";
  return 0;
}
