#pragma once
// The desktop region the projected screen maps to, and the desktop pixel of a cursor. No X11,
// no DDS: plain arithmetic.
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace vg::pointer {

struct Region {
  int x{0}, y{0};           // top-left desktop pixel
  int width{0}, height{0};  // in desktop pixels, > 0
};

// "X,Y,W,H" (integers, W and H > 0, X and Y >= 0). nullopt and `error` set when malformed.
std::optional<Region> parse_region(std::string_view text, std::string& error);

struct DesktopPixel {
  int x{0}, y{0};
};

// The desktop pixel under a cursor at `normalised` (0..1 across the projected screen, (0,0) its
// top-left corner): region.x + floor(nx * width), clamped to the region, likewise for y.
DesktopPixel desktop_pixel(const Region& region, const std::array<double, 2>& normalised) noexcept;

}  // namespace vg::pointer
