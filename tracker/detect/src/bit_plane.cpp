#include "bit_plane.hpp"

#include <algorithm>

namespace vg::detect::detail {
#if defined(VG_DETECT_X86)
namespace {

bool plane_supported() {
  static const bool ok =
      __builtin_cpu_supports("avx512bw") != 0 && __builtin_cpu_supports("avx512cd") != 0 &&
      __builtin_cpu_supports("avx512vpopcntdq") != 0 && __builtin_cpu_supports("bmi2") != 0;
  return ok;
}

}  // namespace
#endif

bool BitPlane::label(const cv::Mat& image, const cv::Rect& area, int threshold, int grow,
                     bool junctions, ScanIsa isa) {
  count_ = 0;
#if defined(VG_DETECT_X86)
  if (isa != ScanIsa::avx512 || !plane_supported() || threshold < 0 || threshold > 254) {
    return false;
  }
  const int strips = (area.width + 63) / 64 + 1;
  const std::size_t words =
      static_cast<std::size_t>(area.height + kPlaneSpareRows) * static_cast<std::size_t>(strips);
  if (bits_.size() < words) bits_.resize(words, 0);
  if (rows_.size() < static_cast<std::size_t>(area.height)) rows_.resize(area.height);
  if (out_.empty()) out_.resize(1024);
  for (;;) {
    const PlaneJob job{image.ptr<std::uint8_t>(area.y) + area.x,
                       image.step[0],
                       area.width,
                       area.height,
                       image.cols - area.x,
                       area.x,
                       area.y,
                       static_cast<std::uint8_t>(threshold + 1),
                       grow,
                       junctions,
                       bits_.data(),
                       strips,
                       rows_.data(),
                       out_.data(),
                       static_cast<int>(std::min<std::size_t>(out_.size(), INT32_MAX))};
    const int n = label_bit_plane_avx512(job);
    if (n >= 0) {
      count_ = static_cast<std::size_t>(n);
      return true;
    }
    if (n != kNoRoom) return false;
    // More components than room: at most one per pixel; grow (kept for later frames), again.
    const std::size_t most = static_cast<std::size_t>(area.width) * area.height;
    if (out_.size() >= most) return false;
    out_.resize(std::min(2 * out_.size(), most));
  }
#else
  (void)image, (void)area, (void)threshold, (void)grow, (void)junctions, (void)isa;
  return false;
#endif
}

}  // namespace vg::detect::detail
