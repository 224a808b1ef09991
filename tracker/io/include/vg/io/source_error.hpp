#pragma once
// Every failure to open or read a frame source: the message names the source (and the frame).
#include <stdexcept>
#include <string>

namespace vg::io {

class SourceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vg::io
