#pragma once
// The pose filters a device can run, as a kind: chosen once (the command line parses its name
// with parse_pose_filter_kind) and handed to the device, which makes its filter from it.
#include <memory>
#include <string_view>
#include <vector>

#include "vg/filter/one_euro_pose_filter.hpp"
#include "vg/filter/pose_filter.hpp"

namespace vg::filter {

enum class PoseFilterKind { None, OneEuro };

std::vector<std::string_view> pose_filter_names();
// "none", "oneeuro" (the name parse_pose_filter_kind reads).
std::string_view to_string(PoseFilterKind kind) noexcept;
// Throws std::invalid_argument naming the known filters when `name` is not one of them.
PoseFilterKind parse_pose_filter_kind(std::string_view name);

// Throws std::invalid_argument for a value that is not one of the kinds.
std::unique_ptr<PoseFilter> make_pose_filter(PoseFilterKind kind,
                                             const OneEuroPoseParams& one_euro = {});
// The filter of that name (parse_pose_filter_kind, then the above).
std::unique_ptr<PoseFilter> make_pose_filter(std::string_view name,
                                             const OneEuroPoseParams& one_euro = {});

}  // namespace vg::filter
