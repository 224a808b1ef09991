#include "vg/io/image_header.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <vector>

namespace vg::io {
namespace {

using namespace std::string_view_literals;

// The header's bytes, read on demand; every getter gives none past the end of the image.
class HeaderBytes {
 public:
  explicit HeaderBytes(const ImageBytes& bytes) : bytes_(bytes) {}

  std::optional<std::string> at(std::uint64_t offset, std::size_t count) const {
    std::string s = bytes_(offset, count);
    if (s.size() < count) return std::nullopt;
    return s;
  }
  std::optional<std::uint64_t> big(std::uint64_t offset, std::size_t count) const {
    return number(offset, count, true);
  }
  std::optional<std::uint64_t> little(std::uint64_t offset, std::size_t count) const {
    return number(offset, count, false);
  }
  std::optional<std::uint64_t> number(std::uint64_t offset, std::size_t count,
                                      bool big_endian) const {
    const auto s = at(offset, count);
    if (!s) return std::nullopt;
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < count; ++i) {
      const auto byte = static_cast<std::uint8_t>((*s)[big_endian ? i : count - 1 - i]);
      v = (v << 8) | byte;
    }
    return v;
  }

 private:
  const ImageBytes& bytes_;
};

std::optional<ImageSize> both(std::optional<std::uint64_t> width,
                              std::optional<std::uint64_t> height) {
  if (!width || !height) return std::nullopt;
  return ImageSize{*width, *height};
}

std::optional<ImageSize> png_size(const HeaderBytes& b) {
  if (b.at(12, 4) != "IHDR") return std::nullopt;
  return both(b.big(16, 4), b.big(20, 4));
}

// Marker segments up to the first start of frame (ITU T.81 B.1.1); its lines and samples per
// line follow the segment length and the sample precision. At most 4096 reads, fill bytes
// included: a file of nothing but 0xFF is no reason to read it byte by byte to its end.
std::optional<ImageSize> jpeg_size(const HeaderBytes& b) {
  std::uint64_t pos = 2;
  for (int step = 0; step < 4096; ++step) {
    auto byte = b.big(pos, 1);
    if (byte != 0xFF) return std::nullopt;
    while (byte == 0xFF && ++step < 4096) byte = b.big(++pos, 1);  // fill bytes
    if (byte == 0xFF) return std::nullopt;
    if (!byte) return std::nullopt;
    const std::uint64_t marker = *byte;
    ++pos;
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD8)) continue;  // no length
    if (marker == 0xD9 || marker == 0xDA) return std::nullopt;  // end or scan before a frame
    const auto length = b.big(pos, 2);
    if (!length || *length < 2) return std::nullopt;
    const bool start_of_frame =
        marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (start_of_frame) return both(b.big(pos + 5, 2), b.big(pos + 3, 2));
    pos += *length;
  }
  return std::nullopt;
}

// As OpenCV's BMP decoder: a BITMAPCOREHEADER (12 bytes) has 16-bit sides, one of 36 bytes or
// more 32-bit signed ones, a negative height meaning top-down rows.
std::optional<ImageSize> bmp_size(const HeaderBytes& b) {
  const auto info_size = b.little(14, 4);
  if (info_size == 12) return both(b.little(18, 2), b.little(20, 2));
  if (!info_size || *info_size < 36) return std::nullopt;
  const auto width = b.little(18, 4);
  const auto height = b.little(22, 4);
  if (!width || !height) return std::nullopt;
  const auto signed_width = static_cast<std::int32_t>(static_cast<std::uint32_t>(*width));
  const auto signed_height = static_cast<std::int64_t>(static_cast<std::int32_t>(*height));
  if (signed_width < 0) return std::nullopt;
  return ImageSize{static_cast<std::uint64_t>(signed_width),
                   static_cast<std::uint64_t>(signed_height < 0 ? -signed_height : signed_height)};
}

// Netpbm header tokens after the magic number, '#' comments skipped.
std::vector<std::string_view> pnm_tokens(std::string_view head, std::size_t wanted) {
  std::vector<std::string_view> tokens;
  const auto space = [](char c) { return c == ' ' || (c >= '\t' && c <= '\r'); };
  std::size_t i = 2;
  while (i < head.size() && tokens.size() < wanted) {
    if (space(head[i])) {
      ++i;
    } else if (head[i] == '#') {
      while (i < head.size() && head[i] != '\n' && head[i] != '\r') ++i;
    } else {
      const std::size_t start = i;
      while (i < head.size() && !space(head[i]) && head[i] != '#') ++i;
      // A token cut by the end of the bytes read may be longer: not a whole token.
      if (i == head.size()) break;
      tokens.push_back(head.substr(start, i - start));
    }
  }
  return tokens;
}

// Decimal digits only; saturates, so a 30-digit side reads as too large, not as its remainder.
std::optional<std::uint64_t> decimal(std::string_view token) {
  if (token.empty()) return std::nullopt;
  std::uint64_t v = 0;
  for (const char c : token) {
    if (c < '0' || c > '9') return std::nullopt;
    const auto digit = static_cast<std::uint64_t>(c - '0');
    constexpr auto kMax = std::numeric_limits<std::uint64_t>::max();
    v = v > (kMax - digit) / 10 ? kMax : v * 10 + digit;
  }
  return v;
}

// The header is small: the first 64 KiB hold it whole unless its comments are longer.
std::optional<ImageSize> netpbm_size(const ImageBytes& bytes) {
  const std::string head = bytes(0, 64 * 1024);
  if (head.size() < 2) return std::nullopt;
  if (head[1] != '7') {
    const auto tokens = pnm_tokens(head, 2);
    if (tokens.size() < 2) return std::nullopt;
    return both(decimal(tokens[0]), decimal(tokens[1]));
  }
  // PAM: "WIDTH w", "HEIGHT h" lines, in any order, before ENDHDR.
  const auto tokens = pnm_tokens(head, 64);
  std::optional<std::uint64_t> width;
  std::optional<std::uint64_t> height;
  for (std::size_t i = 0; i + 1 < tokens.size() && tokens[i] != "ENDHDR"; ++i) {
    if (tokens[i] == "WIDTH") width = decimal(tokens[i + 1]);
    if (tokens[i] == "HEIGHT") height = decimal(tokens[i + 1]);
  }
  return both(width, height);
}

// The first image file directory's ImageWidth (256) and ImageLength (257), SHORT or LONG.
std::optional<ImageSize> tiff_size(const HeaderBytes& b, bool big_endian) {
  const auto ifd = b.number(4, 4, big_endian);
  if (!ifd) return std::nullopt;
  const auto count = b.number(*ifd, 2, big_endian);
  if (!count) return std::nullopt;
  std::optional<std::uint64_t> width;
  std::optional<std::uint64_t> height;
  for (std::uint64_t i = 0; i < *count; ++i) {
    const std::uint64_t entry = *ifd + 2 + 12 * i;
    const auto tag = b.number(entry, 2, big_endian);
    const auto type = b.number(entry + 2, 2, big_endian);
    if (!tag || !type) return std::nullopt;
    if (*tag != 256 && *tag != 257) continue;
    std::optional<std::uint64_t> value;
    if (*type == 3) value = b.number(entry + 8, 2, big_endian);
    if (*type == 4) value = b.number(entry + 8, 4, big_endian);
    if (!value) return std::nullopt;
    (*tag == 256 ? width : height) = value;
    if (width && height) break;
  }
  return both(width, height);
}

// The codestream's SIZ marker (ITU T.800 A.5.1): the reference grid less its image offset.
std::optional<ImageSize> j2k_size(const HeaderBytes& b, std::uint64_t start) {
  if (b.at(start, 4) != "\xff\x4f\xff\x51"sv) return std::nullopt;
  const auto x = b.big(start + 8, 4);
  const auto y = b.big(start + 12, 4);
  const auto x0 = b.big(start + 16, 4);
  const auto y0 = b.big(start + 20, 4);
  if (!x || !y || !x0 || !y0) return std::nullopt;
  return ImageSize{*x > *x0 ? *x - *x0 : 0, *y > *y0 ? *y - *y0 : 0};
}

// JP2 boxes (ITU T.800 I.4) up to the contiguous codestream box.
std::optional<ImageSize> jp2_size(const HeaderBytes& b) {
  std::uint64_t pos = 0;
  for (int step = 0; step < 1024; ++step) {
    const auto length = b.big(pos, 4);
    const auto type = b.at(pos + 4, 4);
    if (!length || !type) return std::nullopt;
    std::uint64_t header = 8;
    std::uint64_t box = *length;
    if (box == 1) {
      const auto extended = b.big(pos + 8, 8);
      if (!extended) return std::nullopt;
      header = 16;
      box = *extended;
    }
    if (*type == "jp2c") return j2k_size(b, pos + header);
    if (box < header || box > std::numeric_limits<std::uint64_t>::max() - pos)
      return std::nullopt;  // 0 (to the end) before the codestream, or too short
    pos += box;
  }
  return std::nullopt;
}

std::optional<ImageSize> webp_size(const HeaderBytes& b) {
  const auto chunk = b.at(12, 4);
  if (chunk == "VP8 ") {
    if (b.at(23, 3) != "\x9d\x01\x2a"sv) return std::nullopt;
    const auto width = b.little(26, 2);
    const auto height = b.little(28, 2);
    if (!width || !height) return std::nullopt;
    return ImageSize{*width & 0x3FFF, *height & 0x3FFF};
  }
  if (chunk == "VP8L") {
    const auto bits = b.little(21, 4);
    if (b.big(20, 1) != 0x2F || !bits) return std::nullopt;
    return ImageSize{(*bits & 0x3FFF) + 1, ((*bits >> 14) & 0x3FFF) + 1};
  }
  if (chunk == "VP8X") {
    const auto width = b.little(24, 3);
    const auto height = b.little(27, 3);
    if (!width || !height) return std::nullopt;
    return ImageSize{*width + 1, *height + 1};
  }
  return std::nullopt;
}

bool starts_with(std::string_view head, std::string_view magic) {
  return head.substr(0, magic.size()) == magic;
}

}  // namespace

std::optional<ImageHeader> read_image_header(const ImageBytes& bytes) {
  const std::string head = bytes(0, 16);
  const HeaderBytes b(bytes);
  if (starts_with(head, "\x89PNG\r\n\x1a\n"sv)) return ImageHeader{"PNG", png_size(b)};
  if (starts_with(head, "\xff\xd8\xff"sv)) return ImageHeader{"JPEG", jpeg_size(b)};
  if (starts_with(head, "BM")) return ImageHeader{"BMP", bmp_size(b)};
  if (starts_with(head, "II*\0"sv)) return ImageHeader{"TIFF", tiff_size(b, false)};
  if (starts_with(head, "MM\0*"sv)) return ImageHeader{"TIFF", tiff_size(b, true)};
  if (starts_with(head, "\0\0\0\x0cjP  \r\n\x87\n"sv)) return ImageHeader{"JPEG 2000", jp2_size(b)};
  if (starts_with(head, "\xff\x4f\xff\x51"sv)) return ImageHeader{"JPEG 2000", j2k_size(b, 0)};
  if (head.size() >= 2 && head[0] == 'P' && head[1] >= '1' && head[1] <= '7')
    return ImageHeader{"PNM", netpbm_size(bytes)};
  if (head.size() >= 12 && starts_with(head, "RIFF") && head.substr(8, 4) == "WEBP")
    return ImageHeader{"WebP", webp_size(b)};
  return std::nullopt;
}

std::optional<ImageHeader> read_image_header(std::span<const std::uint8_t> bytes) {
  return read_image_header([bytes](std::uint64_t offset, std::size_t count) {
    if (offset >= bytes.size()) return std::string{};
    const auto n = std::min<std::uint64_t>(count, bytes.size() - offset);
    return std::string(reinterpret_cast<const char*>(bytes.data() + offset),
                       static_cast<std::size_t>(n));
  });
}

std::optional<std::string> undecodable_size_reason(const ImageHeader& header) {
  const std::string format(header.format);
  if (!header.size) return "the " + format + " header gives no image size: cut short or malformed";
  const auto [width, height] = *header.size;
  const std::string declared = "the " + format + " header declares " + std::to_string(width) +
                               " x " + std::to_string(height) + " pixels";
  if (width == 0 || height == 0) return declared;
  if (width > kMaxImagePixels || height > kMaxImagePixels || width * height > kMaxImagePixels)
    return declared + ", more than the limit of " + std::to_string(kMaxImagePixels) +
           " (2^25; docs/reliability.md)";
  return std::nullopt;
}

}  // namespace vg::io
