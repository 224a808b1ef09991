// The size an image header declares, read before any decoder sees the file, and read_grey8's
// refusal of a size over kMaxImagePixels: on files OpenCV writes, and on headers built here.
#include "vg/io/image_header.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "temp_dir.hpp"
#include "vg/io/grey.hpp"
#include "vg/io/source_error.hpp"

namespace vg::io {
namespace {

using namespace std::string_literals;

std::string contents(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::optional<ImageHeader> header_of(const std::string& bytes) {
  return read_image_header(
      std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
}

std::string big32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
          static_cast<char>(v)};
}

// What read_grey8 says of these bytes as a file ("" when it decodes them).
std::string refusal(const std::string& bytes) {
  test::TempDir dir;
  const std::string path = dir.file("frame.img");
  std::ofstream(path, std::ios::binary) << bytes;
  try {
    read_grey8(path);
  } catch (const SourceError& e) {
    return e.what();
  }
  return "";
}

// Each format OpenCV writes, at 65 x 37 so that a swapped width and height would show.
TEST(ImageHeader, GivesTheSizeOfEachCameraFormatAsOpenCvWritesIt) {
  test::TempDir dir;
  cv::Mat grey(37, 65, CV_8UC1, cv::Scalar(90));
  cv::Mat colour;
  cv::cvtColor(grey, colour, cv::COLOR_GRAY2BGR);
  struct Case {
    std::string file;
    std::string format;
    cv::Mat image;
    std::vector<int> params;
  };
  const std::vector<Case> cases{
      {"a.png", "PNG", grey, {}},
      {"a.jpg", "JPEG", colour, {}},
      {"a.bmp", "BMP", colour, {}},
      {"a.pgm", "PNM", grey, {}},
      {"a.ppm", "PNM", colour, {}},
      {"a.pbm", "PNM", grey, {}},
      {"a.pam", "PNM", colour, {}},
      {"a.tif", "TIFF", grey, {}},
      {"lossy.webp", "WebP", colour, {cv::IMWRITE_WEBP_QUALITY, 80}},
      {"lossless.webp", "WebP", colour, {cv::IMWRITE_WEBP_QUALITY, 101}},
      {"a.jp2", "JPEG 2000", grey, {}},
  };
  for (const auto& c : cases) {
    const std::string path = dir.file(c.file);
    ASSERT_TRUE(cv::imwrite(path, c.image, c.params)) << c.file;
    const auto header = header_of(contents(path));
    ASSERT_TRUE(header) << c.file;
    EXPECT_EQ(header->format, c.format) << c.file;
    EXPECT_EQ(header->size, (ImageSize{65, 37})) << c.file;
    EXPECT_EQ(undecodable_size_reason(*header), std::nullopt) << c.file;
    EXPECT_EQ(read_grey8(path).size(), grey.size()) << c.file;
  }
}

// vg_image_fuzz's input of 54 bytes (tracker/io/fuzz/seeds/bmp-huge-header.bmp): OpenCV
// allocated its 1.4 GB before it found the file cut short.
TEST(ImageHeader, TheFuzzersBmpOfOneAndAHalfGigabytesIsRefusedBeforeDecoding) {
  const std::string bmp(
      "\x42\x4d\x86\x00\x00\x00\x00\x00\x00\x00\x36\x00\x00\x00\x28\x00"
      "\x00\x00\x06\x07\x00\x00\x01\x00\x04\x00\x00\x00\x18\x00\x00\x00"
      "\x00\x00\x00\x00\x00\x00\x00\x00\x00\x18\x00\x00\x00\x00\x00\x00"
      "\x00\x00\x00\x00\x0a\x00",
      54);
  ASSERT_EQ(bmp.size(), 54u);
  EXPECT_EQ(refusal(bmp),
            "cannot decode (the BMP header declares 1798 x 262145 pixels, more than the limit of "
            "33554432 (2^25; docs/reliability.md))");
}

// A header of each format declaring more than the limit, on a file of a few bytes.
TEST(ImageHeader, EachFormatsHugeHeaderIsRefusedBeforeDecoding) {
  const std::string sig_png = "\x89PNG\r\n\x1a\n"s;
  const std::string jp2_signature = "\0\0\0\x0cjP  \r\n\x87\n"s;
  const std::string siz_huge = "\xff\x4f\xff\x51\0\x29\0\0"s + big32(100000) + big32(100000) +
                               big32(0) + big32(0) + std::string(20, '\0');
  const std::string ihdr_small =
      big32(30) + "jp2h" + big32(22) + "ihdr" + big32(16) + big32(16) + "\0\x01\x07\x07\0\0"s;
  const std::vector<std::pair<std::string, std::string>> huge{
      {"PNG", sig_png + big32(13) + "IHDR" + big32(65536) + big32(65536) + "\x08\0\0\0\0"s},
      // An APP0 segment, then a baseline start of frame of 65500 x 65500.
      {"JPEG", "\xff\xd8\xff\xe0\0\x10JFIF\0\x01\x01\0\0\x01\0\x01\0\0"s +
                   "\xff\xc0\0\x0b\x08\xff\xdc\xff\xdc\x01\x01\x11\0"s},
      {"PNM", "P5\n# a comment 1 1\n40000 40000\n255\n"},
      {"PNM", "P5 8193 4097 255\n"},  // each side small, the product over by 4097 + 8192 + 1
      {"PNM", "P7\nWIDTH 40000\nHEIGHT 40000\nDEPTH 1\nMAXVAL 255\nTUPLTYPE GRAYSCALE\nENDHDR\n"},
      {"TIFF", "MM\0*"s + big32(8) + "\0\x02"s + "\x01\x00\0\x04\0\0\0\x01"s + big32(100000) +
                   "\x01\x01\0\x04\0\0\0\x01"s + big32(100000) + big32(0)},
      {"JPEG 2000", siz_huge},
      // The JP2 box says 16 x 16; the codestream, which the decoder allocates, 100000 x 100000.
      {"JPEG 2000", jp2_signature + big32(20) + "ftypjp2 " + big32(0) + "jp2 " + ihdr_small +
                        big32(8 + static_cast<std::uint32_t>(siz_huge.size())) + "jp2c" + siz_huge},
      {"WebP", "RIFF\x12\0\0\0WEBPVP8X\x0a\0\0\0\0\0\0\0\xff\x3f\0\xff\x3f\0"s},
  };
  for (const auto& [format, bytes] : huge) {
    const auto header = header_of(bytes);
    ASSERT_TRUE(header) << format;
    EXPECT_EQ(header->format, format);
    const std::string why = refusal(bytes);
    EXPECT_NE(why.find("the " + format + " header declares"), std::string::npos) << why;
    EXPECT_NE(why.find("more than the limit of 33554432"), std::string::npos) << why;
  }
  // At the limit the header passes; this file then fails in the decoder, cut short.
  const std::string at_limit = "P5 8192 4096 255\n";
  EXPECT_EQ(header_of(at_limit)->size, (ImageSize{8192, 4096}));
  EXPECT_EQ(refusal(at_limit), "cannot decode");
}

TEST(ImageHeader, AHeaderWithoutASizeOrWithAZeroSideIsRefused) {
  const std::vector<std::pair<std::string, std::string>> sizeless{
      {"BMP", "BM\0\0\0\0\0\0\0\0\x36\0\0\0"s},  // cut before its info header
      {"BMP", "BM"s + std::string(12, '\0') + "\x14\0\0\0"s + std::string(20, '\0')},  // 20
      {"PNG", "\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\0"s},          // cut in the width
      {"JPEG", "\xff\xd8\xff\xda\0\x08"s},                      // a scan before any frame
      {"JPEG", "\xff\xd8"s + std::string(1 << 20, '\xff')},     // a megabyte of fill bytes only
      {"TIFF", "II*\0\xff\xff\0\0"s},                           // its directory past the end
      {"PNM", "P5\n64"},                                        // no height
      {"JPEG 2000", "\0\0\0\x0cjP  \r\n\x87\n\0\0\0\0ftyp"s},   // a box to the end first
      {"WebP", "RIFF\x12\0\0\0WEBPVP8 \0\0\0\0\0\0\0\0\0\0"s},  // no key-frame start code
  };
  for (const auto& [format, bytes] : sizeless) {
    const auto header = header_of(bytes);
    ASSERT_TRUE(header) << format;
    EXPECT_EQ(header->format, format);
    EXPECT_EQ(header->size, std::nullopt) << format;
    EXPECT_EQ(refusal(bytes), "cannot decode (the " + format +
                                  " header gives no image size: cut short or malformed)");
  }
  EXPECT_EQ(refusal("P5 0 10 255\n"), "cannot decode (the PNM header declares 0 x 10 pixels)");
  EXPECT_EQ(header_of("GIF89a"), std::nullopt);
  EXPECT_EQ(header_of(""), std::nullopt);
}

}  // namespace
}  // namespace vg::io
