#pragma once
// Decides whether an incoming sample may drive the scene. The record contract (finite numbers,
// a tracking pose has all its fields, a lost one none: record::validate) is checked once, where
// a sample enters the process: the DDS reader (dds::SampleSubscriber drops what from_wire
// refuses) and the JSONL reader check it; check() checks it for a sample that came another way
// (handed over by code). On top of it the plugin's own plausibility limits (a hand within
// reach of the camera, a cursor near the screen): check_limits().
#include <optional>
#include <string>

#include "vg/record/samples.hpp"

namespace vg::input {

struct Limits {
  double max_position_m{10.0};    // farther from the camera than this is absurd
  double cursor_margin_px{2048};  // cursor this far outside the screen is absurd
  int screen_width_px{1024};
  int screen_height_px{768};
};

class SampleFilter {
 public:
  explicit SampleFilter(Limits limits = {}) : limits_(limits) {}
  // nullopt when the sample is acceptable, else what is wrong with it: the record contract,
  // then the limits.
  std::optional<std::string> check(const record::Sample& sample) const;
  // The limits alone, for a sample a record reader has validated.
  std::optional<std::string> check_limits(const record::Sample& sample) const;
  const Limits& limits() const { return limits_; }

 private:
  Limits limits_;
};

}  // namespace vg::input
