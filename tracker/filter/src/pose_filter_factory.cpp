#include "vg/filter/pose_filter_factory.hpp"

#include <stdexcept>
#include <string>

#include "vg/filter/none_pose_filter.hpp"

namespace vg::filter {

std::vector<std::string_view> pose_filter_names() { return {"none", "oneeuro"}; }

std::unique_ptr<PoseFilter> make_pose_filter(std::string_view name,
                                             const OneEuroPoseParams& one_euro) {
  if (name == "none") return std::make_unique<NonePoseFilter>();
  if (name == "oneeuro") return std::make_unique<OneEuroPoseFilter>(one_euro);
  throw std::invalid_argument("unknown filter '" + std::string(name) + "' (known: none, oneeuro)");
}

}  // namespace vg::filter
