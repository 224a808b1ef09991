#include "vg/capture/device_list.hpp"

#include <fcntl.h>
#include <linux/videodev2.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <system_error>

#include "vg/capture/pixel_format.hpp"

namespace vg::capture {

std::vector<std::string> video_device_paths(const std::string& dir) {
  std::vector<std::pair<long, std::string>> found;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("video", 0) != 0 || name.size() == 5) continue;
    const std::string digits = name.substr(5);
    if (!std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c); }))
      continue;
    found.emplace_back(std::stol(digits), entry.path().string());
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> paths;
  for (auto& [n, p] : found) paths.push_back(p);
  return paths;
}

std::vector<DeviceDescription> describe_devices(DeviceIo& io,
                                                const std::vector<std::string>& paths) {
  std::vector<DeviceDescription> out;
  for (const auto& path : paths) {
    DeviceDescription d;
    d.path = path;
    const int fd = io.open(path, O_RDWR | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
      d.error = std::strerror(errno);
      out.push_back(d);
      continue;
    }
    d.opened = true;
    v4l2_capability cap{};
    if (io.ioctl(fd, VIDIOC_QUERYCAP, &cap) == -1) {
      d.error = std::string("VIDIOC_QUERYCAP: ") + std::strerror(errno);
    } else {
      d.card = reinterpret_cast<const char*>(cap.card);
      d.driver = reinterpret_cast<const char*>(cap.driver);
      d.bus = reinterpret_cast<const char*>(cap.bus_info);
      const std::uint32_t caps =
          (cap.capabilities & V4L2_CAP_DEVICE_CAPS) ? cap.device_caps : cap.capabilities;
      d.capture = (caps & V4L2_CAP_VIDEO_CAPTURE) && (caps & V4L2_CAP_STREAMING);
      for (std::uint32_t i = 0; d.capture; ++i) {
        v4l2_fmtdesc desc{};
        desc.index = i;
        desc.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
        if (io.ioctl(fd, VIDIOC_ENUM_FMT, &desc) == -1) break;
        d.formats.push_back(desc.pixelformat);
      }
    }
    io.close(fd);
    out.push_back(d);
  }
  return out;
}

std::string format_device_list(const std::vector<DeviceDescription>& devices) {
  std::ostringstream out;
  if (devices.empty()) out << "no video devices (/dev/video*) found\n";
  for (const auto& d : devices) {
    out << d.path << "  ";
    if (!d.error.empty() && d.card.empty()) {
      out << "cannot open: " << d.error << '\n';
      continue;
    }
    out << d.card << " (" << d.driver << ", " << d.bus << ")  "
        << (d.capture ? "capture" : "no capture (metadata or output node)");
    if (!d.formats.empty()) {
      out << " ";
      for (auto f : d.formats) {
        out << ' ' << fourcc_text(f);
        if (!pixel_format_from_fourcc(f)) out << "(unused)";
      }
    }
    out << '\n';
  }
  return out.str();
}

}  // namespace vg::capture
