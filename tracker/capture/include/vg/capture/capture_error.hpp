#pragma once
// Capture failures, sorted by what the caller can do about them.
#include <stdexcept>
#include <string>

namespace vg::capture {

enum class CaptureErrorKind {
  NotFound,       // no such device file (may appear later: retry)
  Disconnected,   // the device went away while open (ENODEV / EIO: retry)
  NotSupported,   // not a streaming video capture device
  FormatRefused,  // none of the requested pixel formats / sizes is accepted
  PermissionDenied,
  Io,  // any other system-call failure
};

class CaptureError : public std::runtime_error {
 public:
  CaptureError(CaptureErrorKind kind, const std::string& message)
      : std::runtime_error(message), kind_(kind) {}
  CaptureErrorKind kind() const noexcept { return kind_; }
  // The device may come back: the reconnecting source retries these.
  bool recoverable() const noexcept {
    return kind_ == CaptureErrorKind::NotFound || kind_ == CaptureErrorKind::Disconnected;
  }

 private:
  CaptureErrorKind kind_;
};

// Builds a CaptureError from errno after `what` failed on `device`.
CaptureError errno_error(const std::string& device, const std::string& what, int err);

}  // namespace vg::capture
