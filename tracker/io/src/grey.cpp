#include "vg/io/grey.hpp"

#include <cstdint>
#include <fstream>
#include <limits>
#include <optional>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vg/io/image_header.hpp"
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

cv::Mat read_grey8(const std::string& path) {
  std::optional<ImageHeader> header;
  {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw SourceError("cannot decode (cannot open the file)");
    header = read_image_header([&file](std::uint64_t offset, std::size_t count) {
      std::string bytes(count, '\0');
      if (offset > static_cast<std::uint64_t>(std::numeric_limits<std::streamoff>::max()))
        return std::string{};
      file.clear();
      file.seekg(static_cast<std::streamoff>(offset));
      file.read(bytes.data(), static_cast<std::streamsize>(count));
      bytes.resize(static_cast<std::size_t>(file.gcount()));
      return bytes;
    });
  }
  // OpenCV's DICOM (GDCM), OpenEXR, Radiance, Sun raster and GDAL decoders are left out: no
  // camera writes them, and GDCM aborts the process on a truncated file.
  if (!header)
    throw SourceError("cannot decode (not a PNG, JPEG, JPEG 2000, BMP, PNM, TIFF or WebP image)");
  if (const auto why = undecodable_size_reason(*header))
    throw SourceError("cannot decode (" + *why + ")");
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
