#pragma once
// Reader of Zhang's calibration data set (../shared/data/zhang, see its README).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace vg::pose6::testing {

struct ZhangCalibration {
  double alpha{0}, gamma{0}, beta{0}, u0{0}, v0{0}, k1{0}, k2{0};
  std::array<Eigen::Matrix3d, 5> rotation;
  std::array<Eigen::Vector3d, 5> translation;  // inches
};

struct ZhangData {
  std::vector<Eigen::Vector2d> model;                 // 256 corners, inches, z = 0
  std::array<std::vector<Eigen::Vector2d>, 5> image;  // measured pixels per view
  ZhangCalibration calibration;                       // the published fit with distortion
};

// nullopt (and a message in `why`) when the directory or a file is missing or malformed.
std::optional<ZhangData> load_zhang(const std::string& dir, std::string& why);

}  // namespace vg::pose6::testing
