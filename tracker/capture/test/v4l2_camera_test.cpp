#include "vg/capture/v4l2_camera.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "fake_v4l2_device.hpp"

namespace vg::capture {
namespace {

using testing::FakeDeviceSpec;
using testing::FakeV4l2Device;

std::optional<Frame> grab_one(V4l2Camera& cam) {
  for (int i = 0; i < 5; ++i)
    if (auto f = cam.grab()) return f;
  return std::nullopt;
}

TEST(V4l2Camera, NegotiatesTheFirstOfferedPreferenceAndSizeAndRate) {
  auto dev = std::make_shared<FakeV4l2Device>(FakeDeviceSpec{});  // offers YUYV, MJPG
  CaptureSettings s;
  s.width = 320;
  s.height = 240;
  s.fps = 45;  // the fake does 15/30/60: gets 30
  V4l2Camera cam(dev, s);
  cam.open();
  EXPECT_TRUE(dev->streaming());
  EXPECT_EQ(cam.format().format, PixelFormat::Yuyv);  // GREY asked first, not offered
  EXPECT_EQ(cam.format().width, 320);
  EXPECT_EQ(cam.format().height, 240);
  EXPECT_DOUBLE_EQ(cam.format().fps, 30.0);
  EXPECT_EQ(cam.format().card, "Fake UVC Camera");
  EXPECT_EQ(dev->mapped_buffers(), 4u);
  cam.close();
  EXPECT_EQ(dev->mapped_buffers(), 0u);
  EXPECT_EQ(dev->open_descriptors(), 0);
}

TEST(V4l2Camera, TakesTheDriversClampedSize) {
  FakeDeviceSpec spec;
  spec.max_width = 640;
  spec.max_height = 480;
  auto dev = std::make_shared<FakeV4l2Device>(spec);
  CaptureSettings s;
  s.width = 1920;
  s.height = 1080;
  V4l2Camera cam(dev, s);
  cam.open();
  EXPECT_EQ(cam.format().width, 640);
  EXPECT_EQ(cam.format().height, 480);
  auto f = grab_one(cam);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->image.cols, 640);
  EXPECT_EQ(f->image.rows, 480);
}

TEST(V4l2Camera, DeviceRefusingTheFormatIsAClearError) {
  FakeDeviceSpec spec;
  spec.offered = {V4L2_PIX_FMT_YUYV, V4L2_PIX_FMT_MJPEG};
  spec.refused = {V4L2_PIX_FMT_MJPEG};  // listed, but S_FMT answers YUYV
  auto dev = std::make_shared<FakeV4l2Device>(spec);
  CaptureSettings s;
  s.formats = {PixelFormat::Mjpeg, PixelFormat::Grey};
  V4l2Camera cam(dev, s);
  try {
    cam.open();
    FAIL() << "open should have thrown";
  } catch (const CaptureError& e) {
    EXPECT_EQ(e.kind(), CaptureErrorKind::FormatRefused);
    const std::string msg = e.what();
    EXPECT_NE(msg.find("/dev/video0"), std::string::npos) << msg;
    EXPECT_NE(msg.find("refuses the pixel format"), std::string::npos) << msg;
    EXPECT_NE(msg.find("MJPG: driver chose YUYV"), std::string::npos) << msg;
    EXPECT_NE(msg.find("offers YUYV MJPG"), std::string::npos) << msg;
    EXPECT_FALSE(e.recoverable());
  }
  EXPECT_FALSE(cam.is_open());
  EXPECT_EQ(dev->open_descriptors(), 0);  // nothing left open after the failure
}

TEST(V4l2Camera, NotACaptureDeviceIsRefused) {
  FakeDeviceSpec spec;
  spec.device_caps = V4L2_CAP_META_CAPTURE | V4L2_CAP_STREAMING;  // a UVC metadata node
  auto dev = std::make_shared<FakeV4l2Device>(spec);
  V4l2Camera cam(dev, CaptureSettings{});
  try {
    cam.open();
    FAIL();
  } catch (const CaptureError& e) {
    EXPECT_EQ(e.kind(), CaptureErrorKind::NotSupported);
    EXPECT_NE(std::string(e.what()).find("not a video capture device"), std::string::npos);
  }
}

TEST(V4l2Camera, MissingDeviceIsNotFound) {
  auto dev = std::make_shared<FakeV4l2Device>(FakeDeviceSpec{});
  CaptureSettings s;
  s.device = "/dev/video7";
  V4l2Camera cam(dev, s);
  try {
    cam.open();
    FAIL();
  } catch (const CaptureError& e) {
    EXPECT_EQ(e.kind(), CaptureErrorKind::NotFound);
    EXPECT_NE(std::string(e.what()).find("/dev/video7: open failed"), std::string::npos);
  }
}

class FormatConversion : public ::testing::TestWithParam<std::uint32_t> {};

TEST_P(FormatConversion, FramesComeOutGreyWithDriverStampsAndIndices) {
  FakeDeviceSpec spec;
  spec.offered = {GetParam()};
  auto dev = std::make_shared<FakeV4l2Device>(spec);
  V4l2Camera cam(dev, CaptureSettings{});
  cam.open();
  ASSERT_EQ(dev->current_fourcc(), GetParam());
  for (std::int64_t n = 0; n < 6; ++n) {
    auto f = grab_one(cam);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->index, n);
    EXPECT_EQ(f->image.type(), CV_8UC1);
    // Driver stamps are microsecond resolution.
    EXPECT_EQ(f->capture_ns, dev->stamp_ns(n) / 1000 * 1000);
    const double tolerance = GetParam() == V4L2_PIX_FMT_MJPEG ? 12.0 : 0.0;
    EXPECT_LE(cv::norm(f->image, dev->scene(n), cv::NORM_INF), tolerance);
    EXPECT_EQ(f->source, "v4l2:/dev/video0");
  }
  EXPECT_EQ(cam.counters().frames, 6u);
  EXPECT_EQ(cam.counters().host_stamped, 0u);
}

INSTANTIATE_TEST_SUITE_P(Formats, FormatConversion,
                         ::testing::Values(V4L2_PIX_FMT_GREY, V4L2_PIX_FMT_YUYV,
                                           V4L2_PIX_FMT_MJPEG),
                         [](const ::testing::TestParamInfo<std::uint32_t>& param_info) {
                           return fourcc_text(param_info.param);
                         });

TEST(V4l2Camera, NonMonotonicDriverStampsAreReplacedByHostTime) {
  FakeDeviceSpec spec;
  spec.timestamp_flags = V4L2_BUF_FLAG_TIMESTAMP_COPY;
  auto dev = std::make_shared<FakeV4l2Device>(spec);
  V4l2Camera cam(dev, CaptureSettings{});
  cam.open();
  const Nanos before = monotonic_now_ns();
  auto f = grab_one(cam);
  const Nanos after = monotonic_now_ns();
  ASSERT_TRUE(f);
  EXPECT_GE(f->capture_ns, before);
  EXPECT_LE(f->capture_ns, after);
  EXPECT_EQ(cam.counters().host_stamped, 1u);
}

TEST(V4l2Camera, CorruptBufferIsDroppedAndTheBufferRequeued) {
  auto dev = std::make_shared<FakeV4l2Device>(FakeDeviceSpec{});
  V4l2Camera cam(dev, CaptureSettings{});
  cam.open();
  dev->mark_next_frame_corrupt();
  EXPECT_FALSE(cam.grab());
  EXPECT_EQ(cam.counters().corrupt, 1u);
  // All buffers keep cycling: many more frames than buffers still arrive.
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(grab_one(cam));
  EXPECT_EQ(cam.counters().frames, 20u);
}

TEST(V4l2Camera, AutoAdjustmentsOffAndManualValuesSet) {
  FakeDeviceSpec spec;  // has no AUTOGAIN, no EXPOSURE_AUTO_PRIORITY
  auto dev = std::make_shared<FakeV4l2Device>(spec);
  CaptureSettings s;
  s.exposure = 80;
  s.gain = 12;
  s.white_balance_k = 4500;
  V4l2Camera cam(dev, s);
  cam.open();
  const auto& v = dev->control_values();
  EXPECT_EQ(v.at(V4L2_CID_EXPOSURE_AUTO), V4L2_EXPOSURE_MANUAL);
  EXPECT_EQ(v.at(V4L2_CID_AUTO_WHITE_BALANCE), 0);
  EXPECT_EQ(v.at(V4L2_CID_EXPOSURE_ABSOLUTE), 80);
  EXPECT_EQ(v.at(V4L2_CID_GAIN), 12);
  EXPECT_EQ(v.at(V4L2_CID_WHITE_BALANCE_TEMPERATURE), 4500);
  EXPECT_FALSE(v.count(V4L2_CID_AUTOGAIN));
  int unsupported = 0;
  for (const auto& c : cam.controls())
    if (c.outcome == ControlResult::Outcome::Unsupported) ++unsupported;
  EXPECT_EQ(unsupported, 2);  // autogain, exposure_auto_priority: reported, not fatal
  EXPECT_NE(describe(cam.controls()).find("autogain=0 unsupported"), std::string::npos);
}

TEST(V4l2Camera, ControlsLeftAloneWhenAsked) {
  auto dev = std::make_shared<FakeV4l2Device>(FakeDeviceSpec{});
  CaptureSettings s;
  s.manual_controls = false;
  V4l2Camera cam(dev, s);
  cam.open();
  EXPECT_TRUE(dev->control_values().empty());
}

TEST(V4l2Camera, UnplugWhileStreamingThrowsDisconnected) {
  auto dev = std::make_shared<FakeV4l2Device>(FakeDeviceSpec{});
  V4l2Camera cam(dev, CaptureSettings{});
  cam.open();
  ASSERT_TRUE(grab_one(cam));
  dev->unplug();
  try {
    cam.grab();
    FAIL();
  } catch (const CaptureError& e) {
    EXPECT_EQ(e.kind(), CaptureErrorKind::Disconnected);
    EXPECT_TRUE(e.recoverable());
  }
  cam.close();  // must not throw with every call failing
  EXPECT_EQ(dev->open_descriptors(), 0);
}

}  // namespace
}  // namespace vg::capture
