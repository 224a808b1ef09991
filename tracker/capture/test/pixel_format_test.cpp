#include "vg/capture/pixel_format.hpp"

#include <gtest/gtest.h>
#include <linux/videodev2.h>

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

TEST(PixelFormat, MjpegOfTheWrongSizeIsDropped) {
  std::vector<std::uint8_t> jpeg;
  ASSERT_TRUE(cv::imencode(".jpg", ramp(32, 32), jpeg));
  EXPECT_TRUE(to_grey(PixelFormat::Mjpeg, jpeg.data(), jpeg.size(), 64, 48, 0).empty());
}

}  // namespace
}  // namespace vg::capture
