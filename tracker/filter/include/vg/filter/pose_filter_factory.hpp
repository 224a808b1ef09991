#pragma once
// Filters by name, for the command line: "none" or "oneeuro".
#include <memory>
#include <string_view>
#include <vector>

#include "vg/filter/one_euro_pose_filter.hpp"
#include "vg/filter/pose_filter.hpp"

namespace vg::filter {

std::vector<std::string_view> pose_filter_names();

// Throws std::invalid_argument naming the known filters when `name` is not one of them.
std::unique_ptr<PoseFilter> make_pose_filter(std::string_view name,
                                             const OneEuroPoseParams& one_euro = {});

}  // namespace vg::filter
