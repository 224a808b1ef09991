#include "vg/calib/calibration_board.hpp"

#include <cmath>
#include <sstream>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace vg::calib {

std::string BoardSpec::describe() const {
  std::ostringstream out;
  out << (kind == BoardKind::Chessboard ? "chessboard"
          : kind == BoardKind::Circles  ? "circles"
                                        : "acircles")
      << ' ' << cols << 'x' << rows << ", " << pitch_m * 1000.0 << " mm";
  return out.str();
}

std::optional<BoardKind> parse_board_kind(const std::string& text) {
  if (text == "chessboard") return BoardKind::Chessboard;
  if (text == "circles") return BoardKind::Circles;
  if (text == "acircles") return BoardKind::AsymmetricCircles;
  return std::nullopt;
}

std::vector<cv::Point3f> board_points(const BoardSpec& board) {
  std::vector<cv::Point3f> points;
  const auto p = static_cast<float>(board.pitch_m);
  for (int r = 0; r < board.rows; ++r)
    for (int c = 0; c < board.cols; ++c) {
      // OpenCV's asymmetric grid: odd rows shifted by half a pitch, rows half a pitch apart.
      if (board.kind == BoardKind::AsymmetricCircles)
        points.emplace_back((2 * c + r % 2) * p, r * p, 0.f);
      else
        points.emplace_back(c * p, r * p, 0.f);
    }
  return points;
}

std::optional<std::vector<cv::Point2f>> find_board(const cv::Mat& grey, const BoardSpec& board) {
  if (grey.empty() || grey.type() != CV_8UC1) return std::nullopt;
  std::vector<cv::Point2f> corners;
  bool found = false;
  switch (board.kind) {
    case BoardKind::Chessboard:
      found = cv::findChessboardCorners(
          grey, board.pattern_size(), corners,
          cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK);
      if (found)
        cv::cornerSubPix(grey, corners, {5, 5}, {-1, -1},
                         {cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 0.001});
      break;
    case BoardKind::Circles:
      found = cv::findCirclesGrid(grey, board.pattern_size(), corners, cv::CALIB_CB_SYMMETRIC_GRID);
      break;
    case BoardKind::AsymmetricCircles:
      found =
          cv::findCirclesGrid(grey, board.pattern_size(), corners, cv::CALIB_CB_ASYMMETRIC_GRID);
      break;
  }
  if (!found || corners.size() != static_cast<std::size_t>(board.cols * board.rows))
    return std::nullopt;
  return corners;
}

}  // namespace vg::calib
