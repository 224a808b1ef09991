#include "vg/pointer/xtest_pointer.hpp"

#include <X11/Xlib.h>
#include <X11/extensions/XTest.h>

namespace vg::pointer {

struct XTestPointer::Impl {
  Display* display{nullptr};
  int screen{0};
};

XTestPointer::XTestPointer(const std::string& display) : impl_(std::make_unique<Impl>()) {
  const std::string name =
      display.empty() ? (XDisplayName(nullptr) ? XDisplayName(nullptr) : "") : display;
  impl_->display = XOpenDisplay(display.empty() ? nullptr : display.c_str());
  if (!impl_->display) {
    throw std::runtime_error("cannot open X display '" + name + "' (is DISPLAY set?)");
  }
  int event = 0, error = 0, major = 0, minor = 0;
  if (!XTestQueryExtension(impl_->display, &event, &error, &major, &minor)) {
    XCloseDisplay(impl_->display);
    throw std::runtime_error("X display '" + name + "' has no XTest extension");
  }
  impl_->screen = DefaultScreen(impl_->display);
}

XTestPointer::~XTestPointer() {
  if (impl_->display) XCloseDisplay(impl_->display);
}

void XTestPointer::move_to(int x, int y) {
  XTestFakeMotionEvent(impl_->display, impl_->screen, x, y, CurrentTime);
  XFlush(impl_->display);
}

void XTestPointer::button(int number, bool pressed) {
  XTestFakeButtonEvent(impl_->display, static_cast<unsigned>(number), pressed ? True : False,
                       CurrentTime);
  XFlush(impl_->display);
}

Region XTestPointer::desktop() const {
  return {0, 0, DisplayWidth(impl_->display, impl_->screen),
          DisplayHeight(impl_->display, impl_->screen)};
}

}  // namespace vg::pointer
