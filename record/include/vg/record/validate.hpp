#pragma once
// Checks that a sample is publishable: finite numbers, values in a physical range, and the
// state/field contract of docs/design.md 6 (a tracking pose has all its fields, a lost one none).
// Shared by the JSONL codec and the DDS conversion so both reject the same things.
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "vg/record/samples.hpp"

namespace vg::record {

// What is wrong with a sample: `field` names the offending key (JSONL spelling).
class InvalidSample : public std::runtime_error {
 public:
  InvalidSample(std::string field, std::string reason)
      : std::runtime_error(field + ": " + reason),
        field_(std::move(field)),
        reason_(std::move(reason)) {}
  const std::string& field() const noexcept { return field_; }
  const std::string& reason() const noexcept { return reason_; }

 private:
  std::string field_;
  std::string reason_;
};

// Largest device id the DDS key (string<64>) carries.
inline constexpr std::size_t kMaxDeviceIdLength = 64;
// Positions beyond this many metres from the camera are not a tracked hand.
inline constexpr double kMaxPositionM = 100.0;
// A unit quaternion within this tolerance of norm 1.
inline constexpr double kQuaternionNormTolerance = 1e-3;

// The LEDs one observation carries at most (ObservedLed points[16] in the IDL).
inline constexpr std::size_t kMaxObservedLeds = 16;
// The `leds` count of pose6 / pose4 samples: 0..kMaxLedsSeen (a tracker seeing more, with a
// detector cap above it, says kMaxLedsSeen).
inline constexpr int kMaxLedsSeen = 64;
// An observed point's coordinates (x/z, y/z) within this bound: 89.9 degrees off axis.
inline constexpr double kMaxNormalisedPoint = 1e3;
// An LED of a device within this many metres of its origin (the device file's own bound).
inline constexpr double kMaxModelM = 10.0;

// Throws InvalidSample on the first problem found.
void validate(const Sample& sample);
void validate(const Pose6Sample& s);
void validate(const Pose4Sample& s);
void validate(const TriggerSample& s);
void validate(const CursorSample& s);
void validate(const ScreenSample& s);
void validate(const StatusSample& s);
void validate(const Observation6Sample& s);

// "tracking" / "lost" / "initialising" (the JSONL spelling), and back (nullopt if unknown).
using vg::to_string;
using vg::tracking_state_from_string;

// The topic of a sample without the "vg/" prefix: "pose6", "pose4", "trigger", ...
const char* topic_of(const Sample& sample) noexcept;

}  // namespace vg::record
