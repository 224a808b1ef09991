#pragma once
// Errors of the Cyclone DDS C API as exceptions carrying dds_strretcode's text.
#include <stdexcept>
#include <string>
#include <string_view>

#include <dds/dds.h>

namespace vg::dds {

class DdsError : public std::runtime_error {
 public:
  DdsError(const std::string& what, dds_return_t code);
  dds_return_t code() const noexcept { return code_; }

 private:
  dds_return_t code_;
};

// A DDS configuration (CYCLONEDDS_URI or an explicit file) that cannot be read or loaded.
class ConfigError : public DdsError {
 public:
  using DdsError::DdsError;
};

// Returns rc when it is not an error (entity handles are positive), else throws
// DdsError("<what>: <dds_strretcode(rc)>").
dds_return_t check(dds_return_t rc, std::string_view what);

}  // namespace vg::dds
