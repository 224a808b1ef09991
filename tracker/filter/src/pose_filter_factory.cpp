#include "vg/filter/pose_filter_factory.hpp"

#include <stdexcept>
#include <string>

#include "vg/filter/none_pose_filter.hpp"

namespace vg::filter {

std::vector<std::string_view> pose_filter_names() { return {"none", "oneeuro"}; }

std::string_view to_string(PoseFilterKind kind) noexcept {
  switch (kind) {
    case PoseFilterKind::None:
      return "none";
    case PoseFilterKind::OneEuro:
      return "oneeuro";
  }
  return "?";
}

PoseFilterKind parse_pose_filter_kind(std::string_view name) {
  if (name == "none") return PoseFilterKind::None;
  if (name == "oneeuro") return PoseFilterKind::OneEuro;
  throw std::invalid_argument("unknown filter '" + std::string(name) + "' (known: none, oneeuro)");
}

std::unique_ptr<PoseFilter> make_pose_filter(PoseFilterKind kind,
                                             const OneEuroPoseParams& one_euro) {
  switch (kind) {
    case PoseFilterKind::None:
      return std::make_unique<NonePoseFilter>();
    case PoseFilterKind::OneEuro:
      return std::make_unique<OneEuroPoseFilter>(one_euro);
  }
  throw std::invalid_argument("unknown filter kind " + std::to_string(static_cast<int>(kind)) +
                              " (known: none, oneeuro)");
}

std::unique_ptr<PoseFilter> make_pose_filter(std::string_view name,
                                             const OneEuroPoseParams& one_euro) {
  return make_pose_filter(parse_pose_filter_kind(name), one_euro);
}

}  // namespace vg::filter
