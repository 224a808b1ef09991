#pragma once
// A device processor cannot work with what it was given: a camera file for another image
// size, an unreadable device file, a camera model OpenCV refuses. The message names it.
#include <stdexcept>

namespace vg::device {

class DeviceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vg::device
