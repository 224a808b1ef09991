// vg-pointer on a real X server (run under xvfb-run, screen 1280x1024): the test publishes a
// scripted laser path on loopback DDS (vg/cursor), reads the pointer back with XQueryPointer
// after each sample and requires it within one desktop pixel of the cursor's position in the
// mapped region; then trigger edges click, and a window of this test counts the ButtonPress and
// ButtonRelease events it gets.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "child_process.hpp"
#include "test_domain.hpp"
#include "vg/dds/convert.hpp"
#include "vg/dds/writer.hpp"

// Last: Xlib defines macros (None, Bool, Status) that other headers use as names.
#include <X11/Xlib.h>

namespace {

using Clock = std::chrono::steady_clock;

struct XPos {
  int x{-1}, y{-1};
};

XPos pointer_position(Display* d) {
  Window root_ret, child;
  int rx = 0, ry = 0, wx = 0, wy = 0;
  unsigned mask = 0;
  XQueryPointer(d, DefaultRootWindow(d), &root_ret, &child, &rx, &ry, &wx, &wy, &mask);
  return {rx, ry};
}

// A window over the whole screen that counts the button events it receives.
class ClickWindow {
 public:
  explicit ClickWindow(Display* d) : d_(d) {
    XSetWindowAttributes a{};
    a.override_redirect = True;
    a.event_mask = ButtonPressMask | ButtonReleaseMask | StructureNotifyMask;
    w_ = XCreateWindow(d, DefaultRootWindow(d), 0, 0, static_cast<unsigned>(DisplayWidth(d, 0)),
                       static_cast<unsigned>(DisplayHeight(d, 0)), 0, CopyFromParent, InputOutput,
                       CopyFromParent, CWOverrideRedirect | CWEventMask, &a);
    XMapRaised(d, w_);
    for (XEvent e; XNextEvent(d, &e) == 0;)
      if (e.type == MapNotify) break;
  }
  ~ClickWindow() { XDestroyWindow(d_, w_); }
  // Handles the events queued within `seconds`; true once `presses` and `releases` are reached.
  bool pump_until(int presses, int releases, double seconds) {
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < end) {
      while (XPending(d_)) {
        XEvent e;
        XNextEvent(d_, &e);
        if (e.type == ButtonPress) {
          ++presses_;
          last_button_ = static_cast<int>(e.xbutton.button);
          last_ = {e.xbutton.x_root, e.xbutton.y_root};
        }
        if (e.type == ButtonRelease) ++releases_;
      }
      if (presses_ >= presses && releases_ >= releases) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return presses_ >= presses && releases_ >= releases;
  }
  int presses() const { return presses_; }
  int releases() const { return releases_; }
  int last_button() const { return last_button_; }
  XPos last_press() const { return last_; }

 private:
  Display* d_;
  Window w_{};
  int presses_{0}, releases_{0}, last_button_{0};
  XPos last_;
};

vg_msg_Cursor cursor_sample(long long frame, double nx, double ny) {
  vg::record::CursorSample s;
  s.header = {"laser", frame, frame * 16'666'667LL, frame * 16'666'667LL};
  s.visible = true;
  s.screen_px = std::array<double, 2>{nx * 1024, ny * 768};
  s.normalised = std::array<double, 2>{nx, ny};
  return vg::dds::to_wire(s);
}

vg_msg_Trigger trigger_sample(long long frame, bool pressed) {
  vg::record::TriggerSample s;
  s.header = {"clicker", frame, frame * 16'666'667LL, frame * 16'666'667LL};
  s.pressed = pressed;
  return vg::dds::to_wire(s);
}

TEST(VgPointer, FollowsAScriptedLaserPathWithinOneDesktopPixelAndClicksReachAWindow) {
  Display* d = XOpenDisplay(nullptr);
  ASSERT_NE(d, nullptr) << "no X display: run under xvfb-run";
  ClickWindow window(d);
  const int rx = 100, ry = 50, rw = 1024, rh = 768;  // the region given to vg-pointer
  const std::string domain = std::to_string(vg::dds::test::test_domain());
  vg::dds::test::ChildProcess pointer({VG_POINTER_EXE, "--domain", domain, "--device", "laser",
                                       "--trigger-device", "clicker", "--region", "100,50,1024,768",
                                       "--duration", "60"});
  const vg::dds::Participant p(vg::dds::test::test_domain());
  vg::dds::Writer<vg_msg_Cursor> cursors(p);
  vg::dds::Writer<vg_msg_Trigger> triggers(p);
  ASSERT_TRUE(cursors.wait_for_readers(1, std::chrono::seconds(10)));
  ASSERT_TRUE(triggers.wait_for_readers(1, std::chrono::seconds(10)));

  // A Lissajous path over the screen, then two points off its edges (clamped to the region).
  constexpr int kPoints = 40;
  double worst = 0;
  int followed = 0;
  for (int k = 0; k <= kPoints + 1; ++k) {
    const double t = 2 * M_PI * k / kPoints;
    double nx = 0.5 + 0.45 * std::sin(t), ny = 0.5 + 0.45 * std::sin(2 * t + 0.3);
    if (k == kPoints) nx = 1.02, ny = -0.01;
    if (k == kPoints + 1) nx = -0.05, ny = 1.3;
    const double want_x = std::clamp(rx + nx * rw, double(rx), double(rx + rw - 1));
    const double want_y = std::clamp(ry + ny * rh, double(ry), double(ry + rh - 1));
    const auto end = Clock::now() + std::chrono::seconds(3);
    XPos got;
    bool ok = false;
    while (!ok && Clock::now() < end) {  // best-effort topic: resent until it shows
      cursors.write(cursor_sample(k, nx, ny));
      for (int i = 0; i < 20 && !ok; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        got = pointer_position(d);
        ok = std::abs(got.x - want_x) <= 1.0 && std::abs(got.y - want_y) <= 1.0;
      }
    }
    ASSERT_TRUE(ok) << "point " << k << ": pointer at " << got.x << "," << got.y << ", cursor at "
                    << want_x << "," << want_y;
    worst = std::max({worst, std::abs(got.x - want_x), std::abs(got.y - want_y)});
    ++followed;
  }
  const XPos at = pointer_position(d);
  triggers.write(trigger_sample(100, true));
  triggers.write(trigger_sample(101, false));
  ASSERT_TRUE(window.pump_until(1, 1, 5))
      << "presses " << window.presses() << ", releases " << window.releases();
  window.pump_until(2, 2, 0.3);  // nothing more may come
  EXPECT_EQ(window.presses(), 1);
  EXPECT_EQ(window.releases(), 1);
  EXPECT_EQ(window.last_button(), 1);
  EXPECT_EQ(window.last_press().x, at.x);
  EXPECT_EQ(window.last_press().y, at.y);
  pointer.kill(SIGINT);
  EXPECT_EQ(pointer.wait(), 0);
  std::printf(
      "vg-pointer under Xvfb: %d laser samples followed (2 off the screen, clamped), worst %.2f "
      "desktop px from the cursor; one trigger click: %d ButtonPress, %d ButtonRelease in the "
      "test window at %d,%d\n",
      followed, worst, window.presses(), window.releases(), at.x, at.y);
  XCloseDisplay(d);
}

}  // namespace
