#include <cerrno>
#include <cstring>

#include "vg/capture/capture_error.hpp"

namespace vg::capture {

CaptureError errno_error(const std::string& device, const std::string& what, int err) {
  CaptureErrorKind kind = CaptureErrorKind::Io;
  switch (err) {
    case ENOENT:
      kind = CaptureErrorKind::NotFound;
      break;
    case ENODEV:
    case ENXIO:
    case EIO:
      kind = CaptureErrorKind::Disconnected;
      break;
    case EACCES:
    case EPERM:
      kind = CaptureErrorKind::PermissionDenied;
      break;
    default:
      break;
  }
  return CaptureError(kind, device + ": " + what + " failed: " + std::strerror(err));
}

}  // namespace vg::capture
