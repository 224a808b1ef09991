#include <linux/videodev2.h>

#include <cerrno>
#include <cstring>
#include <sstream>

#include "vg/capture/camera_controls.hpp"

namespace vg::capture {
namespace {

ControlResult set_control(DeviceIo& io, int fd, const char* name, std::uint32_t id, int value) {
  ControlResult result{name, id, value, ControlResult::Outcome::Set, {}};
  v4l2_queryctrl query{};
  query.id = id;
  if (io.ioctl(fd, VIDIOC_QUERYCTRL, &query) == -1 || (query.flags & V4L2_CTRL_FLAG_DISABLED)) {
    result.outcome = ControlResult::Outcome::Unsupported;
    return result;
  }
  v4l2_control control{};
  control.id = id;
  control.value = value;
  if (io.ioctl(fd, VIDIOC_S_CTRL, &control) == -1) {
    result.outcome = ControlResult::Outcome::Failed;
    result.detail = std::strerror(errno);
  }
  return result;
}

}  // namespace

std::vector<ControlResult> apply_manual_controls(DeviceIo& io, int fd,
                                                 const CaptureSettings& settings) {
  std::vector<ControlResult> results;
  if (!settings.manual_controls) return results;
  // The automatic modes first: a manual value is ignored (or refused) while its auto is on.
  results.push_back(
      set_control(io, fd, "exposure_auto", V4L2_CID_EXPOSURE_AUTO, V4L2_EXPOSURE_MANUAL));
  // Keeps the frame rate fixed in low light instead of stretching the exposure.
  results.push_back(
      set_control(io, fd, "exposure_auto_priority", V4L2_CID_EXPOSURE_AUTO_PRIORITY, 0));
  results.push_back(set_control(io, fd, "autogain", V4L2_CID_AUTOGAIN, 0));
  results.push_back(set_control(io, fd, "white_balance_auto", V4L2_CID_AUTO_WHITE_BALANCE, 0));
  if (settings.exposure)
    results.push_back(
        set_control(io, fd, "exposure", V4L2_CID_EXPOSURE_ABSOLUTE, *settings.exposure));
  if (settings.gain) results.push_back(set_control(io, fd, "gain", V4L2_CID_GAIN, *settings.gain));
  if (settings.white_balance_k)
    results.push_back(set_control(io, fd, "white_balance_temperature",
                                  V4L2_CID_WHITE_BALANCE_TEMPERATURE, *settings.white_balance_k));
  return results;
}

std::string describe(const std::vector<ControlResult>& results) {
  std::ostringstream out;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto& r = results[i];
    if (i) out << ", ";
    out << r.name << '=' << r.value;
    switch (r.outcome) {
      case ControlResult::Outcome::Set:
        out << " ok";
        break;
      case ControlResult::Outcome::Unsupported:
        out << " unsupported";
        break;
      case ControlResult::Outcome::Failed:
        out << " failed (" << r.detail << ')';
        break;
    }
  }
  return out.str();
}

}  // namespace vg::capture
