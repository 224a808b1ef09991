#include "vg/synth/projected_screen.hpp"

#include <stdexcept>

#include <Eigen/Dense>

namespace vg::synth {

namespace {

// Homography taking src[i] to dst[i] (four point pairs, no three collinear), h33 = 1.
cv::Matx33d homography_from_4(const std::array<cv::Point2d, 4>& src,
                              const std::array<cv::Point2d, 4>& dst) {
  Eigen::Matrix<double, 8, 8> A;
  Eigen::Matrix<double, 8, 1> b;
  for (int i = 0; i < 4; ++i) {
    const double x = src[static_cast<std::size_t>(i)].x, y = src[static_cast<std::size_t>(i)].y;
    const double u = dst[static_cast<std::size_t>(i)].x, v = dst[static_cast<std::size_t>(i)].y;
    A.row(2 * i) << x, y, 1, 0, 0, 0, -u * x, -u * y;
    A.row(2 * i + 1) << 0, 0, 0, x, y, 1, -v * x, -v * y;
    b(2 * i) = u;
    b(2 * i + 1) = v;
  }
  const Eigen::FullPivLU<Eigen::Matrix<double, 8, 8>> lu(A);
  if (!lu.isInvertible())
    throw std::invalid_argument("projected screen: corners are degenerate (three collinear)");
  const Eigen::Matrix<double, 8, 1> h = lu.solve(b);
  return {h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), 1.0};
}

std::array<cv::Point2d, 4> screen_corners(int w, int h) {
  return {cv::Point2d(0, 0), cv::Point2d(w, 0), cv::Point2d(w, h), cv::Point2d(0, h)};
}

cv::Point2d apply(const cv::Matx33d& H, const cv::Point2d& p) {
  const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

// The corners in the frame the homographies use: camera pixels, or through a lens the ideal
// normalised coordinates of the corners' rays.
std::array<cv::Point2d, 4> homography_corners(const ProjectedScreen& s) {
  if (!s.lens) return s.corners_px;
  std::array<cv::Point2d, 4> ideal{};
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector2d n =
        s.lens->undistort_normalised(Eigen::Vector2d(s.corners_px[i].x, s.corners_px[i].y));
    ideal[i] = {n.x(), n.y()};
  }
  return ideal;
}

}  // namespace

cv::Matx33d ProjectedScreen::screen_to_camera() const {
  return homography_from_4(screen_corners(screen_width, screen_height), homography_corners(*this));
}

cv::Matx33d ProjectedScreen::camera_to_screen() const {
  return homography_from_4(homography_corners(*this), screen_corners(screen_width, screen_height));
}

cv::Point2d ProjectedScreen::to_camera(const cv::Point2d& screen_px) const {
  const cv::Point2d p = apply(screen_to_camera(), screen_px);
  if (!lens) return p;
  const Eigen::Vector2d uv = lens->distort(Eigen::Vector2d(p.x, p.y));
  return {uv.x(), uv.y()};
}

cv::Point2d ProjectedScreen::to_screen(const cv::Point2d& camera_px) const {
  if (!lens) return apply(camera_to_screen(), camera_px);
  const Eigen::Vector2d n = lens->undistort_normalised(Eigen::Vector2d(camera_px.x, camera_px.y));
  return apply(camera_to_screen(), {n.x(), n.y()});
}

ProjectedScreen screen_from_rectangle(const camera::CameraModel& camera, const Pose& pose,
                                      double width_m, double height_m) {
  if (!(width_m > 0.0) || !(height_m > 0.0))
    throw std::invalid_argument("projected screen: width and height must be > 0");
  ProjectedScreen s;
  const double hw = width_m / 2.0, hh = height_m / 2.0;
  const Eigen::Vector3d corners[4] = {{-hw, -hh, 0}, {hw, -hh, 0}, {hw, hh, 0}, {-hw, hh, 0}};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto uv = camera.project_in_front(pose.apply(corners[i]));
    if (!uv) throw std::invalid_argument("projected screen: a corner is behind the camera");
    s.corners_px[i] = *uv;
  }
  if (camera.has_distortion()) s.lens = camera;
  return s;
}

}  // namespace vg::synth
