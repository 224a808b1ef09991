#pragma once
// The thesis's Red-Blue scanline detector (Laberge 3.2.6, Figure 3.2). The centre of every
// bright run on a horizontal scan line is marked red, the centre of every bright run on a
// vertical scan line blue; a pixel marked both red and blue is a target centre. Run centres
// fall on half pixels, so the unrefined centre has half-pixel resolution on each axis.
// Implementation: the horizontal runs come from one SIMD pass over the rows (RunImage) and
// are joined into 8-connected components. A component's junction is looked for first on its
// middle row(s): the run there marks its centre column(s) red, and the column's vertical run
// (read from the pixels, up and down) is blue on that row or not; compact targets are settled
// by this one test. Only when no component's middle row holds a junction is the whole frame
// swept for the vertical runs (followed from the differences between the runs of consecutive
// rows, each column keeping 64-row bit masks of its red marks), and the component gets the
// first junction in the order its vertical runs end. A component without a junction is not a
// Red-Blue target. The target's pixels (area, box, peak, refinement) are the component's.
#include <cstdint>
#include <memory>
#include <vector>

#include "vg/detect/detector.hpp"
#include "vg/detect/run_image.hpp"

namespace vg::detect {
namespace detail {
class BitPlane;
class Components;
class WeightedCentroids;
}  // namespace detail

class RedBlueDetector final : public Detector {
 public:
  explicit RedBlueDetector(const DetectParams& params = {});
  ~RedBlueDetector()
      override;  // out of line: Components, WeightedCentroids are defined in the source
  [[nodiscard]] std::string_view name() const override { return "red-blue"; }

 private:
  void find(const cv::Mat& image, const cv::Rect& area) override;

  // One column's open vertical run: where it started and the red marks on it, bit (row % 64)
  // of `exact` (a run centred on this column), `left` / `right` (a run centred half a pixel
  // to the right / left of it).
  struct Column {
    int start;
    std::uint64_t exact, left, right;
  };
  void mark_red(const Run& run);
  void open_columns(int x0, int x1, int y);
  void close_column(int x, int bottom, std::size_t run);
  // Most closing columns carry no red mark at all (only a target's centre columns do).
  [[nodiscard]] bool has_red(int x) const {
    const Column& c = columns_[static_cast<std::size_t>(x - x0_)];
    return (c.exact | c.left | c.right) != 0;
  }

  struct Junction {
    int x2{-1};  // twice the centre (half pixels); -1: none yet
    int y2{-1};
  };
  // A junction on the middle row(s) of component c (box `box`), or none (x2 < 0).
  [[nodiscard]] Junction middle_junction(const cv::Mat& image, int c, const cv::Rect& box);
  // The sweep over the whole area: junctions_[c] = the first junction of every component c.
  void sweep_junctions();
  std::vector<Column> columns_;
  std::vector<Junction> junctions_;  // per component
  int x0_{0};                        // first column of the searched area
  // The fast path: components and middle junctions from the bit plane; false when the frame
  // needs the run labelling (or a component has no middle junction).
  bool find_on_plane(const cv::Mat& image, const cv::Rect& area);
  std::unique_ptr<detail::BitPlane> plane_;
  std::unique_ptr<detail::Components> components_;
  std::unique_ptr<detail::WeightedCentroids> refine_;
  RunImage runs_;
};

}  // namespace vg::detect
