#include "vg/dds/error.hpp"

#include <string>

namespace vg::dds {

DdsError::DdsError(const std::string& what, dds_return_t code)
    : std::runtime_error(what), code_(code) {}

dds_return_t check(dds_return_t rc, std::string_view what) {
  if (rc < 0) {
    throw DdsError(std::string(what) + ": " + dds_strretcode(rc), rc);
  }
  return rc;
}

}  // namespace vg::dds
