#include "board_renderer.hpp"

#include <cmath>
#include <numbers>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace vg::calib::testing {
namespace {

constexpr int kSuper = 4;
constexpr int kEdgeSamples = 12;

std::vector<cv::Point> project_quad(const std::vector<cv::Point3d>& corners, const cv::Mat& k,
                                    const cv::Mat& dist, const cv::Vec3d& rvec,
                                    const cv::Vec3d& tvec) {
  std::vector<cv::Point3d> outline;
  for (std::size_t i = 0; i < 4; ++i) {
    const cv::Point3d a = corners[i], b = corners[(i + 1) % 4];
    for (int s = 0; s < kEdgeSamples; ++s)
      outline.push_back(a + (b - a) * (s / double(kEdgeSamples)));
  }
  std::vector<cv::Point2d> projected;
  cv::projectPoints(outline, rvec, tvec, k, dist, projected);
  std::vector<cv::Point> poly;
  // Fixed-point (shift 4) keeps sub-pixel positions in fillPoly.
  for (const auto& p : projected)
    poly.emplace_back(static_cast<int>(std::lround(p.x * 16)),
                      static_cast<int>(std::lround(p.y * 16)));
  return poly;
}

}  // namespace

cv::Mat render_chessboard(const camera::CameraModel& camera, const BoardSpec& board,
                          const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  // High-res pixel X maps to low-res (X + 0.5) / s - 0.5.
  cv::Mat k(camera.camera_matrix());
  k.at<double>(0, 0) *= kSuper;
  k.at<double>(1, 1) *= kSuper;
  k.at<double>(0, 1) *= kSuper;
  k.at<double>(0, 2) = (camera.cx() + 0.5) * kSuper - 0.5;
  k.at<double>(1, 2) = (camera.cy() + 0.5) * kSuper - 0.5;
  const cv::Mat dist(camera.distortion(), true);
  cv::Mat hi(camera.height() * kSuper, camera.width() * kSuper, CV_8UC1, cv::Scalar(70));
  const double p = board.pitch_m;
  auto quad = [&](double x0, double y0, double x1, double y1) {
    return std::vector<cv::Point3d>{{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}};
  };
  // White card with a margin of one square around the pattern.
  const auto card = project_quad(quad(-2 * p, -2 * p, (board.cols + 1) * p, (board.rows + 1) * p),
                                 k, dist, rvec, tvec);
  cv::fillPoly(hi, std::vector<std::vector<cv::Point>>{card}, cv::Scalar(220), cv::LINE_8, 4);
  for (int j = -1; j < board.rows; ++j)
    for (int i = -1; i < board.cols; ++i) {
      if ((i + j + 2) % 2) continue;
      const auto sq =
          project_quad(quad(i * p, j * p, (i + 1) * p, (j + 1) * p), k, dist, rvec, tvec);
      cv::fillPoly(hi, std::vector<std::vector<cv::Point>>{sq}, cv::Scalar(25), cv::LINE_8, 4);
    }
  cv::Mat lo;
  cv::resize(hi, lo, camera.image_size(), 0, 0, cv::INTER_AREA);
  return lo;
}

void board_pose(const BoardSpec& board, const cv::Vec3d& centre_m, double rx_deg, double ry_deg,
                double rz_deg, cv::Vec3d& rvec, cv::Vec3d& tvec) {
  const double d = std::numbers::pi / 180.0;
  const double cx = std::cos(rx_deg * d), sx = std::sin(rx_deg * d);
  const double cy = std::cos(ry_deg * d), sy = std::sin(ry_deg * d);
  const double cz = std::cos(rz_deg * d), sz = std::sin(rz_deg * d);
  const cv::Matx33d rx(1, 0, 0, 0, cx, -sx, 0, sx, cx);
  const cv::Matx33d ry(cy, 0, sy, 0, 1, 0, -sy, 0, cy);
  const cv::Matx33d rz(cz, -sz, 0, sz, cz, 0, 0, 0, 1);
  const cv::Matx33d r = rx * ry * rz;
  const cv::Vec3d middle((board.cols - 1) * board.pitch_m / 2, (board.rows - 1) * board.pitch_m / 2,
                         0);
  tvec = centre_m - r * middle;
  cv::Rodrigues(r, rvec);
}

}  // namespace vg::calib::testing
