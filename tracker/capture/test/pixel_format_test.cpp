#include "vg/capture/pixel_format.hpp"

#include <gtest/gtest.h>

#include <linux/videodev2.h>
#include <sys/resource.h>
#include <algorithm>
#include <array>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace vg::capture {
namespace {

cv::Mat ramp(int w, int h) {
  cv::Mat img(h, w, CV_8UC1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(x * 3 + y);
  return img;
}

TEST(PixelFormat, FourccRoundTripAndText) {
  for (auto f : {PixelFormat::Grey, PixelFormat::Yuyv, PixelFormat::Mjpeg})
    EXPECT_EQ(pixel_format_from_fourcc(fourcc(f)), f);
  EXPECT_EQ(fourcc_text(V4L2_PIX_FMT_YUYV), "YUYV");
  EXPECT_EQ(fourcc_text(V4L2_PIX_FMT_MJPEG), "MJPG");
  EXPECT_FALSE(pixel_format_from_fourcc(V4L2_PIX_FMT_NV12));
  EXPECT_EQ(parse_pixel_format("MJPG"), PixelFormat::Mjpeg);
  EXPECT_EQ(parse_pixel_format("gray"), PixelFormat::Grey);
  EXPECT_FALSE(parse_pixel_format("rgb24"));
}

TEST(PixelFormat, YuyvKeepsLumaExactlyWithPaddedStride) {
  const int w = 16, h = 4, stride = 2 * w + 8;
  const cv::Mat expected = ramp(w, h);
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(stride * h), 0xEE);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      buf[static_cast<std::size_t>(y * stride + 2 * x)] = expected.at<std::uint8_t>(y, x);
      buf[static_cast<std::size_t>(y * stride + 2 * x + 1)] = 37;  // chroma
    }
  const cv::Mat grey = to_grey(PixelFormat::Yuyv, buf.data(), buf.size(), w, h, stride);
  ASSERT_EQ(grey.type(), CV_8UC1);
  EXPECT_EQ(cv::norm(grey, expected, cv::NORM_INF), 0.0);
}

TEST(PixelFormat, GreyCopiesOutOfTheDriverBuffer) {
  const cv::Mat expected = ramp(8, 3);
  std::vector<std::uint8_t> buf(expected.datastart, expected.dataend);
  const cv::Mat grey = to_grey(PixelFormat::Grey, buf.data(), buf.size(), 8, 3, 0);
  buf.assign(buf.size(), 0);  // the driver reuses its buffer
  EXPECT_EQ(cv::norm(grey, expected, cv::NORM_INF), 0.0);
}

TEST(PixelFormat, MjpegDecodesToGrey) {
  const cv::Mat expected = ramp(64, 48);
  std::vector<std::uint8_t> jpeg;
  cv::Mat colour;
  cv::cvtColor(expected, colour, cv::COLOR_GRAY2BGR);
  ASSERT_TRUE(cv::imencode(".jpg", colour, jpeg, {cv::IMWRITE_JPEG_QUALITY, 98}));
  const cv::Mat grey = to_grey(PixelFormat::Mjpeg, jpeg.data(), jpeg.size(), 64, 48, 0);
  ASSERT_EQ(grey.type(), CV_8UC1);
  ASSERT_EQ(grey.size(), expected.size());
  EXPECT_LT(cv::norm(grey, expected, cv::NORM_INF), 8.0);
}

TEST(PixelFormat, ShortOrCorruptBuffersGiveEmpty) {
  std::vector<std::uint8_t> buf(10, 0);
  EXPECT_TRUE(to_grey(PixelFormat::Yuyv, buf.data(), buf.size(), 16, 4, 0).empty());
  EXPECT_TRUE(to_grey(PixelFormat::Grey, buf.data(), buf.size(), 16, 4, 0).empty());
  EXPECT_TRUE(to_grey(PixelFormat::Mjpeg, buf.data(), buf.size(), 16, 4, 0).empty());
  EXPECT_TRUE(to_grey(PixelFormat::Grey, nullptr, 0, 16, 4, 0).empty());
}

// Baseline start of frame (FF C0): then its length, the precision, lines, samples per line.
constexpr std::array<std::uint8_t, 2> kSof0{0xFF, 0xC0};

TEST(PixelFormat, MjpegOfTheWrongSizeIsDropped) {
  std::vector<std::uint8_t> jpeg;
  ASSERT_TRUE(cv::imencode(".jpg", ramp(32, 32), jpeg));
  EXPECT_TRUE(to_grey(PixelFormat::Mjpeg, jpeg.data(), jpeg.size(), 64, 48, 0).empty());
}

long peak_rss_kb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

// A frame whose start of frame declares a huge size is not decoded: 20000 x 20000 would be 400 MB
// of grey that OpenCV allocates and fills (libjpeg pads the missing rows) before the size is
// compared; 60000 x 60000 is refused even when the driver claims that size too.
TEST(PixelFormat, MjpegDeclaringAHugeSizeIsDroppedBeforeDecoding) {
  std::vector<std::uint8_t> jpeg;
  ASSERT_TRUE(cv::imencode(".jpg", ramp(32, 32), jpeg));
  const auto sof = std::search(jpeg.begin(), jpeg.end(), kSof0.begin(), kSof0.end());
  ASSERT_NE(sof, jpeg.end());
  const auto at = static_cast<std::size_t>(sof - jpeg.begin());
  const auto declare = [&](std::uint16_t side) {
    for (std::size_t i : {at + 5, at + 7}) {  // lines, then samples per line
      jpeg[i] = static_cast<std::uint8_t>(side >> 8);
      jpeg[i + 1] = static_cast<std::uint8_t>(side);
    }
  };
  declare(20000);
  const long before = peak_rss_kb();
  EXPECT_TRUE(to_grey(PixelFormat::Mjpeg, jpeg.data(), jpeg.size(), 32, 32, 0).empty());
  EXPECT_LT(peak_rss_kb() - before, 64 * 1024);
  declare(60000);
  EXPECT_TRUE(to_grey(PixelFormat::Mjpeg, jpeg.data(), jpeg.size(), 60000, 60000, 0).empty());
}

}  // namespace
}  // namespace vg::capture
