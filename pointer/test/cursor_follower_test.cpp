// The following logic with a PointerDevice that records what it is told (the X11 one is
// checked under Xvfb by vg_pointer_xvfb_test).
#include "vg/pointer/cursor_follower.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace vg::pointer {
namespace {

struct Recorder : PointerDevice {
  std::vector<std::string> calls;
  void move_to(int x, int y) override {
    calls.push_back("move " + std::to_string(x) + " " + std::to_string(y));
  }
  void button(int n, bool pressed) override {
    calls.push_back(std::string(pressed ? "press " : "release ") + std::to_string(n));
  }
};

record::CursorSample cursor(const std::string& device, double nx, double ny, bool visible = true) {
  record::CursorSample s;
  s.header.device = device;
  s.visible = visible;
  if (visible) {
    s.normalised = std::array<double, 2>{nx, ny};
    s.screen_px = std::array<double, 2>{nx * 1024, ny * 768};
  }
  return s;
}

record::TriggerSample trigger(const std::string& device, bool pressed) {
  record::TriggerSample s;
  s.header.device = device;
  s.pressed = pressed;
  return s;
}

TEST(CursorFollower, FollowsTheFirstDeviceAndIgnoresOthersAndHiddenCursors) {
  Recorder rec;
  std::vector<std::string> log;
  CursorFollower f(rec, {"", "", 1, {0, 0, 1000, 500}}, [&](const auto& l) { log.push_back(l); });
  f.handle(cursor("laser", 0.5, 0.5));
  f.handle(cursor("other", 0.1, 0.1));
  f.handle(cursor("laser", 0.5, 0.5, false));
  f.handle(cursor("laser", 0.5, 0.5));  // same pixel: no second move
  f.handle(cursor("laser", 0.25, 0.75));
  EXPECT_EQ(rec.calls, (std::vector<std::string>{"move 500 250", "move 250 375"}));
  EXPECT_EQ(f.counts().moves, 2u);
  EXPECT_EQ(f.counts().hidden, 1u);
  EXPECT_EQ(f.counts().other_devices, 1u);
  EXPECT_EQ(log, std::vector<std::string>{"following the cursor of 'laser'"});
}

TEST(CursorFollower, TriggerEdgesOfTheTriggerDeviceClick) {
  Recorder rec;
  CursorFollower f(rec, {"laser", "mouse6d", 3, {0, 0, 100, 100}}, [](const auto&) {});
  f.handle(cursor("laser", 0.5, 0.5));
  f.handle(trigger("laser", true));  // not the trigger device
  f.handle(trigger("mouse6d", true));
  f.handle(trigger("mouse6d", true));  // the same edge twice: once
  f.handle(trigger("mouse6d", false));
  EXPECT_EQ(rec.calls, (std::vector<std::string>{"move 50 50", "press 3", "release 3"}));
  EXPECT_EQ(f.counts().presses, 1u);
  EXPECT_EQ(f.counts().releases, 1u);
}

TEST(CursorFollower, WithoutATriggerDeviceTheCursorsDeviceClicks) {
  Recorder rec;
  CursorFollower f(rec, {"laser", "", 1, {0, 0, 100, 100}}, [](const auto&) {});
  f.handle(trigger("laser", true));
  f.handle(trigger("laser", false));
  EXPECT_EQ(rec.calls, (std::vector<std::string>{"press 1", "release 1"}));
}

TEST(CursorFollower, AHeldButtonIsReleasedWhenItsTriggerGoesOrTheFollowerEnds) {
  Recorder rec;
  std::vector<std::string> log;
  {
    CursorFollower f(rec, {"laser", "mouse6d", 1, {0, 0, 100, 100}},
                     [&](const auto& l) { log.push_back(l); });
    f.handle(trigger("mouse6d", true));
    f.trigger_device_gone("laser");  // not the trigger device: nothing
    f.trigger_device_gone("mouse6d");
    EXPECT_EQ(log.back(), "trigger of 'mouse6d' gone while pressed: button 1 released");
    f.handle(trigger("mouse6d", true));
  }
  EXPECT_EQ(rec.calls, (std::vector<std::string>{"press 1", "release 1", "press 1", "release 1"}));
}

}  // namespace
}  // namespace vg::pointer
