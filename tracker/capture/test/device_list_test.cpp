#include "vg/capture/device_list.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "fake_v4l2_device.hpp"

namespace vg::capture {
namespace {

TEST(DeviceList, FindsVideoNodesInNumericOrder) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("vg-devlist-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);  // a folder an earlier process of this PID left
  std::filesystem::create_directories(dir);
  for (const char* name : {"video10", "video2", "video0", "videoX", "media0", "video"})
    std::ofstream(dir / name) << "";
  const auto paths = video_device_paths(dir.string());
  std::filesystem::remove_all(dir);
  ASSERT_EQ(paths.size(), 3u);
  EXPECT_EQ(std::filesystem::path(paths[0]).filename(), "video0");
  EXPECT_EQ(std::filesystem::path(paths[1]).filename(), "video2");
  EXPECT_EQ(std::filesystem::path(paths[2]).filename(), "video10");
}

TEST(DeviceList, MissingDirectoryGivesNothing) {
  EXPECT_TRUE(video_device_paths("/nonexistent-vg-dir").empty());
  EXPECT_NE(format_device_list({}).find("no video devices"), std::string::npos);
}

TEST(DeviceList, DescribesCapabilitiesAndFormats) {
  testing::FakeV4l2Device dev(testing::FakeDeviceSpec{});
  const auto list = describe_devices(dev, {"/dev/video0", "/dev/video1"});
  ASSERT_EQ(list.size(), 2u);
  EXPECT_TRUE(list[0].opened);
  EXPECT_TRUE(list[0].capture);
  EXPECT_EQ(list[0].card, "Fake UVC Camera");
  ASSERT_EQ(list[0].formats.size(), 2u);
  EXPECT_FALSE(list[1].opened);
  const std::string text = format_device_list(list);
  EXPECT_NE(text.find("/dev/video0  Fake UVC Camera (fakecam, fake:0)  capture  YUYV MJPG"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("/dev/video1  cannot open: No such file or directory"), std::string::npos)
      << text;
  EXPECT_EQ(dev.open_descriptors(), 0);
}

}  // namespace
}  // namespace vg::capture
