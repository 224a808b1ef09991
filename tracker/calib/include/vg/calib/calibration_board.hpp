#pragma once
// Calibration targets: a chessboard (inner corners) or a circle grid.
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace vg::calib {

enum class BoardKind { Chessboard, Circles, AsymmetricCircles };

struct BoardSpec {
  BoardKind kind{BoardKind::Chessboard};
  int cols{9};  // inner corners (chessboard) or circles per row
  int rows{6};
  double pitch_m{0.025};  // square size or circle spacing

  cv::Size pattern_size() const { return {cols, rows}; }
  std::string describe() const;  // "chessboard 9x6, 25 mm"
};

std::optional<BoardKind> parse_board_kind(const std::string& text);

// Board points in the board's own plane (z = 0), metres, in the detector's order.
std::vector<cv::Point3f> board_points(const BoardSpec& board);

// The board's points in a grey image, refined to sub-pixel; nullopt when not (fully) found.
std::optional<std::vector<cv::Point2f>> find_board(const cv::Mat& grey, const BoardSpec& board);

}  // namespace vg::calib
