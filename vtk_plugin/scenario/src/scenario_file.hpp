#pragma once
// The interaction scenario format (docs/vtk.md): a scene, a timeline of input samples in the
// JSONL record format of docs/design.md 6 (inline, repeated, or a whole recorded file), pauses,
// injected wire-level bad samples, and checks on the scene state or a screenshot.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "vg/record/samples.hpp"

namespace vg::scenario {

struct SampleStep {
  record::Sample sample;
};

// A sample the DDS layer refuses to send (NaN position): written as a raw wire struct so the
// receiving side's validation is what is exercised.
struct InjectNanStep {
  std::string device;
  std::int64_t frame{0};
};

// The runner's DDS writers go away (as when the tracker process ends) and, later, come back.
struct DisconnectStep {};
struct ReconnectStep {};

struct WaitStep {
  double seconds{0};
};

struct Check {
  enum class Kind {
    ObjectAt,          // object, position_m, tolerance_m, [rotation_deg, tolerance_deg]
    Selected,          // object ("" = nothing)
    Hovered,           // object ("" = nothing)
    Grabbed,           // object ("" = nothing)
    CameraMoved,       // min_m: camera position moved at least this far from the start
    CameraStill,       // max_m: ... at most this far
    RoleState,         // role, state
    Dropped,           // min, max (samples dropped)
    CalibrationImage,  // shown
    StatusContains,    // text
    Screenshot,        // reference (PNG), max_mean_error, max_bad_fraction
  };
  Kind kind{Kind::ObjectAt};
  std::string where;  // "file:line" of the check, for the report
  std::string object;
  std::array<double, 3> position_m{};
  double tolerance_m{0.005};
  std::optional<std::array<double, 3>> rotation_deg;
  double tolerance_deg{2.0};
  double distance_m{0};
  std::string role;
  std::string state;
  std::uint64_t min{0};
  std::uint64_t max{~0ull};
  bool shown{false};
  std::string text;
  std::filesystem::path reference;
  double max_mean_error{3.0};     // mean absolute difference per channel, 0..255
  double max_bad_fraction{0.01};  // fraction of pixels differing by more than 48 in a channel
};

struct CheckStep {
  Check check;
};

using Step =
    std::variant<SampleStep, InjectNanStep, WaitStep, CheckStep, DisconnectStep, ReconnectStep>;

struct Scenario {
  std::string name;
  std::filesystem::path file;
  std::filesystem::path scene;
  int window_width{480};
  int window_height{360};
  std::vector<Step> steps;
};

// Bounds of a scenario (docs/reliability.md gives the reasons); beyond them the file is
// refused with a located error.
namespace limits {
inline constexpr double kRepeat = 1'000;                                  // copies of one line
inline constexpr std::size_t kSamples = 10'000;                           // recorded ones too
inline constexpr double kWaitS = 60;                                      // one wait_s
inline constexpr double kTotalWaitS = 300;                                // all waits together
inline constexpr std::uintmax_t kRecordBytes = std::uintmax_t{16} << 20;  // one record file
}  // namespace limits

// Throws scene::JsonFileError ("file:line:column: what") for malformed or wrong input, and
// for bad samples in the timeline (the codec's message, located at the entry).
Scenario load_scenario(const std::filesystem::path& path);

}  // namespace vg::scenario
