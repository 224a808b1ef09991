#pragma once
// --list-devices: the /dev/video* nodes and what each can do.
#include <cstdint>
#include <string>
#include <vector>

#include "vg/capture/device_io.hpp"

namespace vg::capture {

struct DeviceDescription {
  std::string path;
  bool opened{false};
  std::string error;  // why it could not be opened or queried
  std::string card;
  std::string driver;
  std::string bus;
  bool capture{false};                 // V4L2_CAP_VIDEO_CAPTURE and streaming
  std::vector<std::uint32_t> formats;  // fourccs
};

// /dev/video0, /dev/video1, ... in numeric order (only names video<N>).
std::vector<std::string> video_device_paths(const std::string& dir = "/dev");

std::vector<DeviceDescription> describe_devices(DeviceIo& io,
                                                const std::vector<std::string>& paths);

// One line per device: "/dev/video0  UVC Camera (uvcvideo, usb-...)  capture  YUYV MJPG".
std::string format_device_list(const std::vector<DeviceDescription>& devices);

}  // namespace vg::capture
