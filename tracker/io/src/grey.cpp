#include "vg/io/grey.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <string>
#include <string_view>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vg/io/source_error.hpp"

namespace vg::io {

cv::Mat to_grey8(const cv::Mat& image) {
  if (image.empty()) throw SourceError("empty image");
  cv::Mat eight;
  switch (image.depth()) {
    case CV_8U:
      eight = image;
      break;
    case CV_16U:
      image.convertTo(eight, CV_8U, 1.0 / 256.0);
      break;
    default:
      throw SourceError("unsupported pixel depth " + std::to_string(image.depth()) +
                        " (8 or 16-bit images only)");
  }
  cv::Mat grey;
  switch (eight.channels()) {
    case 1:
      grey = eight;
      break;
    case 3:
      cv::cvtColor(eight, grey, cv::COLOR_BGR2GRAY);
      break;
    case 4:
      cv::cvtColor(eight, grey, cv::COLOR_BGRA2GRAY);
      break;
    default:
      throw SourceError("unsupported channel count " + std::to_string(eight.channels()));
  }
  return grey.isContinuous() ? grey : grey.clone();
}

namespace {

bool starts_with(std::string_view head, std::string_view magic) {
  return head.substr(0, magic.size()) == magic;
}

// The formats a camera or an image tool writes, by their first bytes (cv::imread picks its
// decoder the same way, not by the file's name).
bool is_camera_image_format(std::string_view head) {
  using namespace std::string_view_literals;
  constexpr std::array kMagic{"\x89PNG\r\n\x1a\n"sv,
                              "\xff\xd8\xff"sv,
                              "BM"sv,
                              "II*\0"sv,
                              "MM\0*"sv,  // TIFF, both byte orders
                              "\0\0\0\x0cjP  \r\n\x87\n"sv,
                              "\xff\x4f\xff\x51"sv};  // JPEG 2000
  if (std::any_of(kMagic.begin(), kMagic.end(), [&](auto m) { return starts_with(head, m); }))
    return true;
  if (head.size() >= 2 && head[0] == 'P' && head[1] >= '1' && head[1] <= '7') return true;  // PNM
  return head.size() >= 12 && starts_with(head, "RIFF") && head.substr(8, 4) == "WEBP";
}

}  // namespace

cv::Mat read_grey8(const std::string& path) {
  std::string head(16, '\0');
  {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw SourceError("cannot decode (cannot open the file)");
    file.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(file.gcount()));
  }
  // OpenCV's DICOM (GDCM), OpenEXR, Radiance, Sun raster and GDAL decoders are left out: no
  // camera writes them, and GDCM aborts the process on a truncated file.
  if (!is_camera_image_format(head))
    throw SourceError("cannot decode (not a PNG, JPEG, JPEG 2000, BMP, PNM, TIFF or WebP image)");
  cv::Mat raw;
  try {
    raw = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    // imread checks a header's size outside its own try (a PNM header of 8 x 21111111 pixels).
    throw SourceError("cannot decode (" + e.err + ")");
  }
  if (raw.empty()) throw SourceError("cannot decode");
  return to_grey8(raw);
}

}  // namespace vg::io
