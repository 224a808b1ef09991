#pragma once
// An LED pattern on the 6-DOF device (docs/design.md 4): four homography corners, LEDs that only
// tell which corner is which, and the trigger LED. Coordinates in the device frame, metres.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core/types.hpp>

namespace vg::identify {

enum class LedRole { Corner, Identification, Trigger };

struct PatternLed {
  std::string name;
  cv::Point2d position_m;  // device frame x, y (z = 0)
  LedRole role{LedRole::Corner};
};

class Pattern {
 public:
  // Validates: named LEDs with unique names, finite coordinates within kMaxLedOffsetM of the
  // origin, no two LEDs closer than kMinLedSeparationM, exactly four corners forming a convex
  // quadrilateral with no corner within kMinLedSeparationM of the line through its two
  // neighbours, at most one trigger. Throws std::invalid_argument "<origin>: <the problem>".
  Pattern(std::string name, std::vector<PatternLed> leds, std::string_view origin = "pattern");

  // Two LEDs closer than this make one blob in the image: the pattern could never be identified.
  static constexpr double kMinLedSeparationM = 0.5e-3;
  // No hand-held device is larger (and 1e300 would overflow the corner area).
  static constexpr double kMaxLedOffsetM = 10.0;

  const std::string& name() const { return name_; }
  const std::vector<PatternLed>& leds() const { return leds_; }
  // Corner LED indices in convex order, turning from +x towards +y (L2, L3, L4, L5 by default).
  const std::array<int, 4>& corners() const { return corners_; }
  // Identification and trigger LEDs (everything that is not a corner).
  const std::vector<int>& interior() const { return interior_; }
  std::optional<int> trigger() const { return trigger_; }
  std::optional<int> index_of(std::string_view led_name) const;
  // Square root of the corner quadrilateral's area: the pattern's size, metres.
  double size_m() const { return size_m_; }

 private:
  std::string name_;
  std::vector<PatternLed> leds_;
  std::array<int, 4> corners_{};
  std::vector<int> interior_;
  std::optional<int> trigger_;
  double size_m_{0};
};

// The built-in default pattern of docs/design.md 4 (L2..L5 corners, L1 identification, Lt trigger).
Pattern default_pattern();

// A device file, YAML or JSON (JSON is read as YAML flow style):
//   name: my-mouse
//   units: mm            # mm (default) or m
//   leds:
//     - {name: L2, x: -40, y: -30, role: corner}     # role: corner | identification | trigger
// Throws std::invalid_argument with the file name and the problem.
Pattern parse_pattern(std::string_view text, std::string_view origin = "<text>");
Pattern load_pattern(const std::filesystem::path& file);

std::string_view to_string(LedRole role);

}  // namespace vg::identify
