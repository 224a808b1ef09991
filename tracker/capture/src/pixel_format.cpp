#include <linux/videodev2.h>

#include <algorithm>
#include <cctype>
#include <span>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vg/capture/pixel_format.hpp"
#include "vg/io/image_header.hpp"

namespace vg::capture {

std::uint32_t fourcc(PixelFormat format) {
  switch (format) {
    case PixelFormat::Grey:
      return V4L2_PIX_FMT_GREY;
    case PixelFormat::Yuyv:
      return V4L2_PIX_FMT_YUYV;
    case PixelFormat::Mjpeg:
      return V4L2_PIX_FMT_MJPEG;
  }
  return 0;
}

std::optional<PixelFormat> pixel_format_from_fourcc(std::uint32_t code) {
  switch (code) {
    case V4L2_PIX_FMT_GREY:
      return PixelFormat::Grey;
    case V4L2_PIX_FMT_YUYV:
      return PixelFormat::Yuyv;
    case V4L2_PIX_FMT_MJPEG:
    case V4L2_PIX_FMT_JPEG:
      return PixelFormat::Mjpeg;
    default:
      return std::nullopt;
  }
}

std::string fourcc_text(std::uint32_t code) {
  std::string s(4, ' ');
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((code >> (8 * i)) & 0xff);
    s[static_cast<std::size_t>(i)] = std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

std::string to_string(PixelFormat format) {
  switch (format) {
    case PixelFormat::Grey:
      return "grey";
    case PixelFormat::Yuyv:
      return "yuyv";
    case PixelFormat::Mjpeg:
      return "mjpeg";
  }
  return "?";
}

std::optional<PixelFormat> parse_pixel_format(const std::string& text) {
  std::string t = text;
  std::transform(t.begin(), t.end(), t.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (t == "grey" || t == "gray" || t == "y8") return PixelFormat::Grey;
  if (t == "yuyv" || t == "yuy2") return PixelFormat::Yuyv;
  if (t == "mjpeg" || t == "mjpg" || t == "jpeg") return PixelFormat::Mjpeg;
  return std::nullopt;
}

cv::Mat to_grey(PixelFormat format, const std::uint8_t* data, std::size_t bytes, int width,
                int height, int stride) {
  if (data == nullptr || width <= 0 || height <= 0) return {};
  const auto w = static_cast<std::size_t>(width);
  const auto h = static_cast<std::size_t>(height);
  switch (format) {
    case PixelFormat::Grey: {
      const std::size_t step = stride > 0 ? static_cast<std::size_t>(stride) : w;
      if (step < w || bytes < step * (h - 1) + w) return {};
      // The driver's buffer is re-queued right after: copy out of it.
      cv::Mat view(height, width, CV_8UC1, const_cast<std::uint8_t*>(data), step);
      return view.clone();
    }
    case PixelFormat::Yuyv: {
      const std::size_t step = stride > 0 ? static_cast<std::size_t>(stride) : 2 * w;
      if (step < 2 * w || bytes < step * (h - 1) + 2 * w) return {};
      cv::Mat view(height, width, CV_8UC2, const_cast<std::uint8_t*>(data), step);
      cv::Mat grey;
      cv::cvtColor(view, grey, cv::COLOR_YUV2GRAY_YUYV);
      return grey;
    }
    case PixelFormat::Mjpeg: {
      // The frame's own header must give the negotiated size, and that size stay within the
      // decode limit: OpenCV allocates the image the header declares before it reads a row.
      if (bytes == 0 || w * h > io::kMaxImagePixels) return {};
      const auto header = io::read_image_header(std::span(data, bytes));
      if (!header || header->format != "JPEG" || header->size != io::ImageSize{w, h}) return {};
      const cv::Mat encoded(1, static_cast<int>(bytes), CV_8UC1, const_cast<std::uint8_t*>(data));
      cv::Mat grey;
      try {
        grey = cv::imdecode(encoded, cv::IMREAD_GRAYSCALE);
      } catch (const cv::Exception&) {
        return {};
      }
      if (grey.empty() || grey.cols != width || grey.rows != height) return {};
      return grey;
    }
  }
  return {};
}

}  // namespace vg::capture
