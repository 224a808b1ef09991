#include "vg/pointer/region.hpp"

#include <charconv>
#include <cmath>
#include <vector>

namespace vg::pointer {
namespace {

int clamp_index(double v, int size) noexcept {
  if (!(v >= 0)) return 0;  // also NaN
  if (v >= size) return size - 1;
  return static_cast<int>(std::floor(v));
}

}  // namespace

std::optional<Region> parse_region(std::string_view text, std::string& error) {
  std::vector<long> v;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string_view part = text.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    long n = 0;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), n);
    if (part.empty() || ec != std::errc() || end != part.data() + part.size()) {
      error = "'" + std::string(text) + "': expected X,Y,W,H (four integers)";
      return std::nullopt;
    }
    v.push_back(n);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (v.size() != 4) {
    error = "'" + std::string(text) + "': expected X,Y,W,H (four integers)";
    return std::nullopt;
  }
  if (v[0] < 0 || v[1] < 0 || v[2] <= 0 || v[3] <= 0 || v[0] > 65535 || v[1] > 65535 ||
      v[2] > 65535 || v[3] > 65535) {
    error = "'" + std::string(text) + "': X, Y must be 0..65535 and W, H 1..65535";
    return std::nullopt;
  }
  return Region{static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2]),
                static_cast<int>(v[3])};
}

DesktopPixel desktop_pixel(const Region& region, const std::array<double, 2>& normalised) noexcept {
  return {region.x + clamp_index(normalised[0] * region.width, region.width),
          region.y + clamp_index(normalised[1] * region.height, region.height)};
}

}  // namespace vg::pointer
