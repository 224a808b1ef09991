#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>

#include "vg/camera/camera_model.hpp"

namespace vg::camera {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The thesis camera of the pose tests: 640x480, 37 deg, k1 only.
CameraModel thesis(double k1) { return from_fov(640, 480, 37.0 * kDeg, {k1, 0, 0, 0, 0}); }

std::string error_of(const auto& make) {
  try {
    make();
  } catch (const CameraError& e) {
    return e.what();
  }
  return "no error";
}

std::vector<Eigen::Vector3d> sample_points() {
  std::vector<Eigen::Vector3d> pts;
  for (double x : {-0.3, -0.1, 0.0, 0.12, 0.35})
    for (double y : {-0.25, -0.05, 0.0, 0.2})
      for (double z : {0.4, 1.0, 2.5}) pts.emplace_back(x, y, z);
  return pts;
}

void expect_matches_opencv(const CameraModel& camera) {
  std::vector<cv::Point3d> object;
  for (const auto& p : sample_points()) object.emplace_back(p.x(), p.y(), p.z());
  std::vector<cv::Point2d> expected;
  cv::projectPoints(object, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera.camera_matrix(),
                    camera.distortion(), expected);
  const auto pts = sample_points();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto uv = camera.project_in_front(pts[i]);
    ASSERT_TRUE(uv.has_value());
    EXPECT_NEAR(uv->x, expected[i].x, 1e-9);
    EXPECT_NEAR(uv->y, expected[i].y, 1e-9);
  }
}

TEST(FromFov, ThesisModelFromFieldOfView) {
  const CameraModel m = from_fov(640, 480, 37.0 * kDeg);
  EXPECT_NEAR(m.fx(), 320.0 / std::tan(18.5 * M_PI / 180.0), 1e-9);
  EXPECT_DOUBLE_EQ(m.fx(), m.fy());
  EXPECT_DOUBLE_EQ(m.cx(), 319.5);
  EXPECT_DOUBLE_EQ(m.cy(), 239.5);
  EXPECT_NEAR(m.horizontal_fov_rad() * 180.0 / std::numbers::pi, 37.0, 1e-9);
  EXPECT_TRUE(m.distortion().empty());
  EXPECT_FALSE(m.has_distortion());
  EXPECT_THROW(from_fov(640, 480, 0 * kDeg), std::invalid_argument);
  EXPECT_THROW(from_fov(640, 480, 200 * kDeg), std::invalid_argument);
}

TEST(FromFov, HfovCameraHasCentredPrincipalPointAndThesisFocal) {
  const CameraModel c = from_fov(640, 480, 37.0 * kDeg);
  EXPECT_NEAR(c.fx(), 320.0 / std::tan(18.5 * kDeg), 1e-9);
  EXPECT_EQ(c.fx(), c.fy());
  EXPECT_EQ(c.cx(), 319.5);
  EXPECT_EQ(c.cy(), 239.5);
  EXPECT_NEAR(c.horizontal_fov_rad(), 37.0 * kDeg, 1e-12);
  const auto centre = c.project_in_front({0.0, 0.0, 1.0});
  ASSERT_TRUE(centre);
  EXPECT_EQ(centre->x, 319.5);
  EXPECT_EQ(centre->y, 239.5);
}

// The conventions exactly: f = (W / 2) / tan(hfov / 2) to the bit (also as W / (2 tan) and
// from degrees as deg pi / 360), the principal point at ((W - 1) / 2, (H - 1) / 2), the centre
// of the pixel grid whose first pixel's centre is 0, for odd sizes too.
TEST(FromFov, ConventionsToTheBit) {
  for (const auto& [w, h, deg] : {std::tuple{640, 480, 37.0}, std::tuple{321, 239, 52.5},
                                  std::tuple{1920, 1080, 90.0}, std::tuple{1, 1, 1.0}}) {
    const double rad = deg * std::numbers::pi / 180.0;
    const CameraModel c = from_fov(w, h, rad);
    EXPECT_EQ(c.fx(), (w / 2.0) / std::tan(rad / 2.0));
    EXPECT_EQ(c.fx(), w / (2.0 * std::tan(rad / 2)));
    EXPECT_EQ(c.fx(), (w / 2.0) / std::tan(deg * std::numbers::pi / 360.0));
    EXPECT_EQ(c.fy(), c.fx());
    EXPECT_EQ(c.skew(), 0.0);
    EXPECT_EQ(c.cx(), (w - 1) / 2.0);
    EXPECT_EQ(c.cy(), (h - 1) / 2.0);
    EXPECT_EQ(c.image_size(), cv::Size(w, h));
    // The image's outer edge (u = -0.5 and W - 0.5) is at +-hfov / 2.
    const Eigen::Vector2d left = c.undistort_normalised(Eigen::Vector2d(-0.5, c.cy()));
    const Eigen::Vector2d right = c.undistort_normalised(Eigen::Vector2d(w - 0.5, c.cy()));
    EXPECT_NEAR(std::atan(right.x()) - std::atan(left.x()), rad, 1e-12);
    EXPECT_NEAR(right.x(), -left.x(), 1e-15);
  }
  const CameraModel distorted = from_fov(640, 480, 37.0 * kDeg, {-0.2, 0, 0, 0});
  ASSERT_EQ(distorted.distortion().size(), 4u);
  EXPECT_TRUE(distorted.has_distortion());
  EXPECT_EQ(distorted.dist_coeffs().cols, 4);
  EXPECT_NE(error_of([] { from_fov(640, 480, std::numbers::pi); }).find("horizontal FOV"),
            std::string::npos);
  EXPECT_NE(error_of([] { from_fov(0, 480, 1.0); }).find("image size must be positive, got 0x480"),
            std::string::npos);
  EXPECT_THROW(from_fov(640, 480, std::nan("")), CameraError);
}

TEST(CameraModel, ProjectionMatchesOpenCvWithoutDistortion) {
  expect_matches_opencv(from_fov(640, 480, 37.0 * kDeg));
}

TEST(CameraModel, ProjectionMatchesOpenCvWithRadialAndTangentialDistortion) {
  const Intrinsics k{820.0, 815.0, 401.3, 297.8};
  std::vector<double> d = {-0.28, 0.09, 0.0012, -0.0008};
  expect_matches_opencv(CameraModel(k, {800, 600}, d));
  d.push_back(-0.015);  // k3
  expect_matches_opencv(CameraModel(k, {800, 600}, d));
  d.insert(d.end(), {0.02, -0.004, 0.001});  // k4 k5 k6: the rational model
  expect_matches_opencv(CameraModel(k, {800, 600}, d));
}

TEST(CameraModel, UndistortPointsInvertsTheProjection) {
  const CameraModel c = from_fov(640, 480, 50.0 * kDeg, {-0.2, 0.05, 0.001, 0.0015});
  std::vector<cv::Point2d> pixels;
  std::vector<cv::Point2d> normalised;
  for (const auto& p : sample_points()) {
    pixels.push_back(*c.project_in_front(p));
    normalised.emplace_back(p.x() / p.z(), p.y() / p.z());
  }
  std::vector<cv::Point2d> recovered;
  cv::undistortPoints(
      pixels, recovered, c.camera_matrix(), c.distortion(), cv::noArray(), cv::noArray(),
      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    EXPECT_NEAR(recovered[i].x, normalised[i].x, 1e-6);
    EXPECT_NEAR(recovered[i].y, normalised[i].y, 1e-6);
  }
}

// project -> undistort_normalised returns the ray, and undistort -> distort the pixel, for
// each distortion model the camera takes, with skew, over the whole image.
TEST(CameraModel, ProjectAndUndistortRoundTrip) {
  const Intrinsics k{900, 905, 321, 238, 0.7};
  for (const std::vector<double>& d :
       {std::vector<double>{}, std::vector<double>{-0.21, 0.09, 0.002, -0.001},
        std::vector<double>{-0.21, 0.09, 0.002, -0.001, 0.01},
        std::vector<double>{-0.21, 0.09, 0.002, -0.001, 0.01, 0.02, 0.003, 0.001}}) {
    const CameraModel cam(k, {640, 480}, d);
    for (const auto& p : sample_points()) {
      const Eigen::Vector2d px = cam.project(p);
      if (!cam.in_frame({px.x(), px.y()})) continue;
      const Eigen::Vector2d ray = cam.undistort_normalised(px);
      EXPECT_LT((ray - p.hnormalized()).norm(), 1e-12) << d.size() << " coefficients";
      EXPECT_LT((cam.distort(ray) - px).norm(), 1e-9);
      Eigen::Matrix<double, 2, 3> j;
      EXPECT_EQ(cam.project(p, j), cam.project_no_jacobian(p));
    }
    for (double u = -0.5; u < 640; u += 91.3)
      for (double v = -0.5; v < 480; v += 67.1) {
        const Eigen::Vector2d px(u, v);
        EXPECT_LT((cam.distort(cam.undistort_normalised(px)) - px).norm(), 1e-9);
      }
  }
}

TEST(CameraModel, DistortMatchesOpenCvAndUndistortInvertsIt) {
  const CameraModel camera =
      CameraModel::from_opencv(thesis(-0.2).camera_matrix(),
                               std::vector<double>{-0.2, 0.05, 0.001, -0.002, 0.01}, {640, 480});
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::vector<cv::Point3d> object;
  std::vector<Eigen::Vector2d> ideal;
  for (int i = 0; i < 50; ++i) {
    ideal.emplace_back(u(rng), u(rng));
    object.emplace_back(ideal.back().x(), ideal.back().y(), 1.0);
  }
  std::vector<cv::Point2d> cv_px;
  cv::projectPoints(object, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera.camera_matrix(),
                    camera.dist_coeffs(), cv_px);
  std::vector<Eigen::Vector2d> px;
  for (std::size_t i = 0; i < ideal.size(); ++i) {
    px.push_back(camera.distort(ideal[i]));
    EXPECT_NEAR(px.back().x(), cv_px[i].x, 1e-9);
    EXPECT_NEAR(px.back().y(), cv_px[i].y, 1e-9);
  }
  const auto back = camera.undistort_normalised(px);
  for (std::size_t i = 0; i < ideal.size(); ++i) EXPECT_LT((back[i] - ideal[i]).norm(), 1e-10);
}

TEST(CameraModel, HandlesSkew) {
  cv::Mat k = (cv::Mat_<double>(3, 3) << 832.5, 0.2, 304, 0, 832.5, 206, 0, 0, 1);
  const CameraModel camera = CameraModel::from_opencv(k, cv::Mat(), {640, 480});
  const Eigen::Vector2d ideal(0.2, -0.3);
  const Eigen::Vector2d px = camera.distort(ideal);
  EXPECT_NEAR(px.x(), 832.5 * 0.2 + 0.2 * -0.3 + 304, 1e-12);
  EXPECT_LT((camera.undistort_normalised(std::vector{px})[0] - ideal).norm(), 1e-14);
}

TEST(CameraModel, JacobianMatchesCentralDifferences) {
  cv::Mat k = (cv::Mat_<double>(3, 3) << 900, 0.7, 321, 0, 905, 238, 0, 0, 1);
  cv::Mat dist = (cv::Mat_<double>(1, 8) << -0.21, 0.09, 0.002, -0.001, 0.01, 0.02, 0.003, 0.001);
  const CameraModel cam = CameraModel::from_opencv(k, dist, {640, 480});
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0.05, -0.03, 0.3), Eigen::Vector3d(-0.1, 0.08, 0.4),
        Eigen::Vector3d(0.0, 0.0, 1.0)}) {
    Eigen::Matrix<double, 2, 3> j;
    const Eigen::Vector2d px = cam.project(p, j);
    EXPECT_LT((px - cam.project(p)).norm(), 1e-12);
    for (int a = 0; a < 3; ++a) {
      const double h = 1e-6;
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(a) * h;
      const Eigen::Vector2d numeric = (cam.project(p + e) - cam.project(p - e)) / (2 * h);
      EXPECT_LT((numeric - j.col(a)).norm(), 1e-5 * j.norm()) << "axis " << a;
    }
  }
}

TEST(CameraModel, NewtonUndistortMatchesOpenCv) {
  const CameraModel cam = thesis(-0.2);
  std::vector<Eigen::Vector2d> px;
  for (double u = -0.5; u < 640; u += 63.7)
    for (double v = -0.5; v < 480; v += 47.9) px.emplace_back(u, v);
  std::vector<Eigen::Vector2d> ours(px.size());
  cam.undistort_normalised(px, ours);
  std::vector<cv::Point2d> in, out;
  for (const auto& p : px) in.emplace_back(p.x(), p.y());
  cv::undistortPoints(
      in, out, cam.camera_matrix(), cam.dist_coeffs(), cv::noArray(), cv::noArray(),
      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-14));
  for (std::size_t i = 0; i < px.size(); ++i) {
    EXPECT_NEAR(ours[i].x(), out[i].x, 1e-10);
    EXPECT_NEAR(ours[i].y(), out[i].y, 1e-10);
    // And it is the inverse of the forward model.
    EXPECT_LT((cam.distort(ours[i]) - px[i]).norm(), 1e-9);
  }
}

// Where the radial model folds (k1 = -2 turns back at r = 0.27 normalised) Newton has no
// inverse to find; the point goes to cv::undistortPoints, whose finite result it returns.
TEST(CameraModel, FoldedDistortionFallsBackToOpenCv) {
  const CameraModel cam({650, 640, 319.5, 239.5}, {640, 480}, {-2, 0, 0, 0, 0});
  const Eigen::Vector2d corner(-0.5, -0.5);
  const Eigen::Vector2d ours = cam.undistort_normalised(corner);
  std::vector<cv::Point2d> in{{-0.5, -0.5}}, out;
  cv::undistortPoints(
      in, out, cam.camera_matrix(), cam.dist_coeffs(), cv::noArray(), cv::noArray(),
      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-14));
  EXPECT_TRUE(ours.allFinite());
  EXPECT_NEAR(ours.x(), out[0].x, 1e-9);
  EXPECT_NEAR(ours.y(), out[0].y, 1e-9);
}

TEST(CameraModel, PointsBehindTheLensDoNotProject) {
  const CameraModel c = from_fov(640, 480, 37.0 * kDeg);
  EXPECT_FALSE(c.project_in_front({0.0, 0.0, -1.0}));
  EXPECT_FALSE(c.project_in_front({0.0, 0.0, 0.0}));
  EXPECT_FALSE(c.project_in_front({NAN, 0.0, 1.0}));
  EXPECT_TRUE(c.in_frame({-0.5, -0.5}));
  EXPECT_FALSE(c.in_frame({639.5, 10.0}));
}

TEST(CameraModel, BadParametersAreRefused) {
  EXPECT_THROW(from_fov(640, 480, 0.0), std::invalid_argument);
  EXPECT_THROW(from_fov(640, 480, std::numbers::pi), std::invalid_argument);
  EXPECT_THROW(from_fov(0, 480, 1.0), std::invalid_argument);
  EXPECT_THROW(from_fov(640, 480, 1.0, {0.1, 0.2}), std::invalid_argument);
  EXPECT_THROW(
      CameraModel::from_opencv(cv::Matx33d(-1, 0, 0, 0, 1, 0, 0, 0, 1), cv::noArray(), {640, 480}),
      std::invalid_argument);
}

TEST(CameraModel, RejectsBadCalibrations) {
  const cv::Mat good = (cv::Mat_<double>(3, 3) << 900, 0, 320, 0, 900, 240, 0, 0, 1);
  const cv::Size size(640, 480);
  EXPECT_THROW(CameraModel::from_opencv(cv::Mat::eye(2, 2, CV_64F), cv::Mat(), size), CameraError);
  cv::Mat nan = good.clone();
  nan.at<double>(0, 0) = std::nan("");
  EXPECT_THROW(CameraModel::from_opencv(nan, cv::Mat(), size), CameraError);
  cv::Mat negative = good.clone();
  negative.at<double>(1, 1) = -900;
  EXPECT_THROW(CameraModel::from_opencv(negative, cv::Mat(), size), CameraError);
  EXPECT_THROW(CameraModel::from_opencv(good, cv::Mat::zeros(1, 3, CV_64F), size), CameraError);
  EXPECT_THROW(CameraModel::from_opencv(good, cv::Mat::zeros(1, 14, CV_64F), size), CameraError);
  EXPECT_NO_THROW(CameraModel::from_opencv(good, cv::Mat::zeros(1, 8, CV_64F), size));
}

// Each refusal says what is wrong.
TEST(CameraModel, ValidationErrorsNameTheProblem) {
  const cv::Size size(640, 480);
  const auto has = [](const std::string& error, const std::string& part) {
    return error.find(part) != std::string::npos;
  };
  EXPECT_TRUE(has(error_of([&] {
                    CameraModel({0, 900, 320, 240}, size);
                  }),
                  "focal lengths must be positive, got fx 0"));
  EXPECT_TRUE(has(error_of([&] {
                    CameraModel({900, 900, NAN, 240}, size);
                  }),
                  "camera matrix is not finite"));
  EXPECT_TRUE(has(error_of([&] {
                    CameraModel({900, 900, 320, 240, INFINITY}, size);
                  }),
                  "camera matrix is not finite"));
  EXPECT_TRUE(has(error_of([&] {
                    CameraModel({900, 900, 320, 240}, {640, -1});
                  }),
                  "image size must be positive, got 640x-1"));
  EXPECT_TRUE(has(error_of([&] {
                    CameraModel({900, 900, 320, 240}, size, {0.1, 0.2, 0.3});
                  }),
                  "distortion must have 0, 4 (k1 k2 p1 p2), 5 (+ k3) or 8 (+ k4 k5 k6) "
                  "coefficients, got 3"));
  EXPECT_TRUE(has(error_of([&] {
                    CameraModel({900, 900, 320, 240}, size, {0.1, 0, 0, NAN});
                  }),
                  "distortion coefficient is not finite"));
  const cv::Matx33d sheared(900, 0, 320, 0.5, 900, 240, 0, 0, 1);
  EXPECT_TRUE(has(error_of([&] { CameraModel::from_opencv(sheared, cv::noArray(), size); }),
                  "camera matrix must be [fx s cx; 0 fy cy; 0 0 1]"));
  EXPECT_TRUE(has(error_of([&] {
                    CameraModel::from_opencv(cv::Matx33d::eye(), cv::Mat::zeros(2, 2, CV_64F),
                                             size);
                  }),
                  "distortion must be a 1xN or Nx1"));
  // Another depth is converted, a column vector is read like a row.
  const CameraModel f32 = CameraModel::from_opencv(cv::Matx33f(900, 0, 320, 0, 900, 240, 0, 0, 1),
                                                   cv::Mat(cv::Matx41f(-0.25f, 0, 0, 0)), size);
  EXPECT_EQ(f32.fx(), 900.0);
  ASSERT_EQ(f32.distortion().size(), 4u);
  EXPECT_EQ(f32.distortion()[0], static_cast<double>(-0.25f));
}

}  // namespace
}  // namespace vg::camera
