#pragma once
// The samples a tracker publishes, as plain C++ values (no DDS, no VTK): the one model
// behind the JSONL record (docs/design.md 6), the DDS topics (idl/vg_topics.idl) and the
// interaction scenarios, which replay a record.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "vg/core/tracking_state.hpp"

namespace vg::record {

using vg::TrackingState;  // one enum for processors and samples (tracker/core)

// Fields every sample carries (Monado: every pose carries its timestamp).
struct SampleHeader {
  std::string device;          // device id, the DDS key
  std::int64_t frame{0};       // 0-based index of the input frame
  std::int64_t capture_ns{0};  // capture stamp of that frame, monotonic ns
  std::int64_t publish_ns{0};  // when the tracker published it (0 if unknown)
};

struct Pose6Sample {
  SampleHeader header;
  TrackingState state{TrackingState::Lost};
  // Present only while tracking: a lost frame never carries a stale or NaN pose.
  std::optional<std::array<double, 3>> position_m;
  std::optional<std::array<double, 4>> quaternion_wxyz;
  std::optional<std::array<double, 3>> euler_deg;  // R = Rx(rx) Ry(ry) Rz(rz)
  int leds{0};
  std::optional<double> reproj_px;
};

struct Pose4Sample {
  SampleHeader header;
  TrackingState state{TrackingState::Lost};
  std::optional<std::array<double, 3>> position_m;
  std::optional<double> roll_deg;
  int leds{0};
};

struct TriggerSample {
  SampleHeader header;
  bool pressed{false};
};

struct CursorSample {
  SampleHeader header;
  bool visible{false};
  std::optional<std::array<double, 2>> screen_px;
  std::optional<std::array<double, 2>> normalised;
};

struct ScreenSample {
  SampleHeader header;
  std::array<std::array<double, 2>, 4> corners_px{};  // TL, TR, BR, BL in camera pixels
  std::array<double, 9> homography{};                 // camera px -> screen px, row-major
  int camera_width{0}, camera_height{0};
  int screen_width{1024}, screen_height{768};
};

struct StatusSample {
  SampleHeader header;  // frame = frames processed so far
  TrackingState state{TrackingState::Initialising};
  std::uint64_t frames_in{0};
  std::uint64_t frames_processed{0};
  double capture_rate_hz{0};
  double algorithm_rate_hz{0};
  double processing_us{0};
  double latency_us{0};
  std::string message;
};

// One identified LED of a 6-DOF device in one camera's image.
struct ObservedLed {
  int led{0};                          // index in the device's pattern (device file order)
  std::array<double, 3> model_m{};     // its position in the device frame, metres
  std::array<double, 2> normalised{};  // undistorted normalised image point (x/z, y/z)
  double sigma{0};  // standard deviation of each coordinate, normalised units (px / focal)
};

// What one camera saw of a 6-DOF device in one frame: its identified LEDs and the camera's
// single-view pose (vg/observation6), so that several cameras' views can be combined.
struct Observation6Sample {
  SampleHeader header;
  std::string camera;  // camera id, the second DDS key
  TrackingState state{TrackingState::Lost};
  // The single-view pose, p_cam = R p_dev + t: present only while tracking.
  std::optional<std::array<double, 3>> position_m;
  std::optional<std::array<double, 4>> quaternion_wxyz;
  std::vector<ObservedLed> points;  // at most kMaxObservedLeds (validate.hpp)
};

// The order is TopicKind's (dds/qos.hpp): a new topic goes at the end.
using Sample = std::variant<Pose6Sample, Pose4Sample, TriggerSample, CursorSample, ScreenSample,
                            StatusSample, Observation6Sample>;

}  // namespace vg::record
