#pragma once
// The size an image file declares in its header, read before any decoder sees the file: OpenCV's
// decoders allocate the whole image from the header's width and height before they read a row,
// so a 54-byte BMP declaring 1798 x 262145 pixels costs 1.4 GB (found by vg_image_fuzz).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace vg::io {

// The largest image read_grey8 and the MJPEG decoder hand to OpenCV: 2^25 pixels (33.5 Mpx; 8K
// UHD, 7680 x 4320, fits). Its 16-bit RGBA decode is 256 MB, and the grey copy 32 MB more.
inline constexpr std::uint64_t kMaxImagePixels = std::uint64_t{1} << 25;

struct ImageSize {
  std::uint64_t width = 0;
  std::uint64_t height = 0;
  bool operator==(const ImageSize&) const = default;
};

// One of the formats a camera or an image tool writes, recognised by its first bytes (as
// cv::imread picks its decoder, not by the file's name), and the size its header declares:
// none when the header is cut short or malformed. For JPEG 2000 the size is the codestream's
// (SIZ marker), which the decoder allocates, not the JP2 box's. A size of 0 is returned as is.
struct ImageHeader {
  std::string_view format;  // "PNG", "JPEG", "JPEG 2000", "BMP", "PNM", "TIFF", "WebP"
  std::optional<ImageSize> size;
};

// Reads up to `count` bytes from `offset` of the image; fewer (or none) past its end.
using ImageBytes = std::function<std::string(std::uint64_t offset, std::size_t count)>;

// No header when the bytes are none of those formats. Reads only the header's bytes: the first
// 64 KiB for PNM, the segments, boxes or IFD entries up to the size for JPEG, JPEG 2000, TIFF.
std::optional<ImageHeader> read_image_header(const ImageBytes& bytes);
std::optional<ImageHeader> read_image_header(std::span<const std::uint8_t> bytes);

// "cannot decode (...)" reason for an image read_grey8 or the MJPEG path must not decode: no
// size in the header, a zero side, or more than kMaxImagePixels. None when it may be decoded.
std::optional<std::string> undecodable_size_reason(const ImageHeader& header);

}  // namespace vg::io
