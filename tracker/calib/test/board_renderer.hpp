#pragma once
// Renders a chessboard seen by a camera with known intrinsics and distortion: every square is
// projected with cv::projectPoints (edges sampled, so distortion bends them) and filled at 4x
// resolution, then area-averaged down, which anti-aliases the edges like a real sensor.
#include <opencv2/core.hpp>

#include "vg/calib/calibration_board.hpp"
#include "vg/camera/camera_model.hpp"

namespace vg::calib::testing {

cv::Mat render_chessboard(const camera::CameraModel& camera, const BoardSpec& board,
                          const cv::Vec3d& rvec, const cv::Vec3d& tvec);

// rvec/tvec placing the board's centre at `centre_m` with rotation Rx(rx) Ry(ry) Rz(rz), degrees.
void board_pose(const BoardSpec& board, const cv::Vec3d& centre_m, double rx_deg, double ry_deg,
                double rz_deg, cv::Vec3d& rvec, cv::Vec3d& tvec);

}  // namespace vg::calib::testing
