#pragma once
// The X11 pointer, driven through the XTest extension (the events look like the real mouse's
// to every client).
#include <memory>
#include <stdexcept>
#include <string>

#include "vg/pointer/pointer_device.hpp"
#include "vg/pointer/region.hpp"

namespace vg::pointer {

class XTestPointer : public PointerDevice {
 public:
  // Opens `display` (empty: $DISPLAY). Throws std::runtime_error naming the display when it
  // cannot be opened or has no XTest extension.
  explicit XTestPointer(const std::string& display);
  ~XTestPointer() override;
  XTestPointer(const XTestPointer&) = delete;
  XTestPointer& operator=(const XTestPointer&) = delete;

  void move_to(int x, int y) override;
  void button(int number, bool pressed) override;
  // The whole default screen: 0, 0, its width and height.
  Region desktop() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vg::pointer
