#pragma once
// Ground truth of one synthetic frame, and its JSONL form (one JSON object per frame):
// {"frame":0,"stamp_ns":..,"device":"mouse6d","trigger":false,
//  "pose":{"position_m":[x,y,z],"quaternion_wxyz":[w,x,y,z],"euler_deg":[rx,ry,rz]},
//  "leds":[{"name":"L2","uv":[u,v],"diameter_px":d,"flux_dn":f,"depth_m":z,
//           "on":true,"in_front":true,"facing":true,"in_frame":true,"visible":true}, ...],
//  "screen":{"corners_px":[[u,v]x4],"size":[W,H]},
//  "cursor":{"visible":true,"screen_px":[x,y],"camera_px":[u,v]},  (positions only while the
//           laser is on)
//  "distractors":[{"uv":[u,v],"diameter_px":d}]}  (every light that is not an LED: scene
//           distractors, device lights, desk reflections)
// Absent parts (no device, no screen) are omitted. See docs/synth.md.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>
#include <opencv2/core/types.hpp>

#include "vg/synth/pose.hpp"

namespace vg::synth {

struct LedTruth {
  std::string name;
  cv::Point2d uv;         // true image position (the projected LED centre; lens distortion)
  double diameter_px{0};  // apparent diameter of the lit face
  double flux_dn{0};      // total signal (DN) after emission cone, distance and exposure
  double depth_m{0};      // z in the camera frame
  bool on{false};         // lit (the trigger LED is off while the button is up)
  bool in_front{false};   // z > 1 mm
  bool facing{false};     // the camera is inside the LED's front hemisphere
  bool in_frame{false};   // uv inside the image
  bool visible{false};    // all of the above: the LED shows in the image
};

struct CursorTruth {
  bool laser_on{false};   // the laser spot is on the screen (off: positions meaningless)
  bool visible{false};    // laser on and its spot inside the image
  cv::Point2d screen_px;  // the true cursor (continuous screen pixels)
  cv::Point2d camera_px;  // where the laser spot is in the image
};

struct ScreenTruth {
  std::array<cv::Point2d, 4> corners_px{};  // TL, TR, BR, BL
  int width{1024}, height{768};
};

struct DistractorTruth {
  cv::Point2d uv;
  double diameter_px{0};
};

struct FrameTruth {
  std::int64_t frame{0};
  std::int64_t stamp_ns{0};
  std::string device;  // "mouse6d", "mouse4d", "laser"
  std::optional<Pose> pose;
  bool trigger{false};
  std::vector<LedTruth> leds;
  std::optional<ScreenTruth> screen;
  std::optional<CursorTruth> cursor;
  std::vector<DistractorTruth> distractors;

  const LedTruth* led(const std::string& name) const;
};

nlohmann::ordered_json to_json(const FrameTruth& truth);
// One line of truth.jsonl (no trailing newline).
std::string to_jsonl(const FrameTruth& truth);

// The inverse (for tools that evaluate a tracker against a vg-synth folder). Throws
// std::invalid_argument naming the missing or malformed field.
FrameTruth truth_from_json(const nlohmann::json& j);
FrameTruth truth_from_jsonl(const std::string& line);
// Every line of a truth.jsonl file; throws std::runtime_error with the file and line number.
std::vector<FrameTruth> read_truth_file(const std::string& path);

}  // namespace vg::synth
