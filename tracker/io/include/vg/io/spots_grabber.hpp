#pragma once
// A simple synthetic source: bright round spots moving on a dark background, deterministic
// for a given seed. It is the stand-in until the full synthetic camera (tracker/synth) plugs in
// through the same Grabber interface. The spot centres of frame i are spot_centres(i), so tests
// can check a detector against them.
//
// URI: synthetic:spots[?w=640&h=480&n=2&r=4&frames=0&fps=60&seed=1&noise=0]
//   frames=0: endless; fps=0: as fast as possible (file-like: every frame, no pacing).
#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core/types.hpp>

#include "vg/core/frame.hpp"
#include "vg/graph/grabber.hpp"

namespace vg::io {

struct SpotsOptions {
  int width{640};
  int height{480};
  int spots{2};
  double radius_px{4.0};
  std::int64_t frames{0};  // 0: endless
  double fps{60.0};        // 0: no pacing
  std::uint32_t seed{1};
  double noise_sigma{0.0};  // Gaussian sensor noise, grey levels
  int background{12};
  int brightness{250};
};

class SpotsGrabber final : public graph::Grabber<Frame> {
 public:
  // Throws std::invalid_argument for sizes or counts out of range.
  explicit SpotsGrabber(SpotsOptions options = {}, std::string node_name = "synthetic-spots");

  const SpotsOptions& options() const noexcept { return opt_; }
  // Ground truth: the centres (pixel coordinates) of the spots in frame `index`.
  std::vector<cv::Point2d> spot_centres(std::int64_t index) const;
  // Renders frame `index` (without noise pacing), as grab() does.
  Frame render(std::int64_t index) const;

 protected:
  std::optional<Frame> grab() override;

 private:
  struct Motion {
    double cx, cy, ax, ay, wx, wy, phase_x, phase_y;
  };
  SpotsOptions opt_;
  std::vector<Motion> motion_;
  std::int64_t next_{0};
  Nanos start_ns_{0};
};

}  // namespace vg::io
