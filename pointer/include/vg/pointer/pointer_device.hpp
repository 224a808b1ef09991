#pragma once
// Where vg-pointer sends the pointer: an interface, so that the cursor-following logic knows
// no X11.
namespace vg::pointer {

class PointerDevice {
 public:
  virtual ~PointerDevice() = default;
  // Moves the pointer to an absolute desktop pixel.
  virtual void move_to(int x, int y) = 0;
  // Presses or releases a button (1 = left, 2 = middle, 3 = right).
  virtual void button(int number, bool pressed) = 0;
};

}  // namespace vg::pointer
