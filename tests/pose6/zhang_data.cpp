#include "zhang_data.hpp"

#include <fstream>
#include <sstream>

namespace vg::pose6::testing {

namespace {

std::optional<std::vector<Eigen::Vector2d>> read_points(const std::string& path, std::string& why) {
  std::ifstream in(path);
  if (!in) {
    why = "cannot read " + path;
    return std::nullopt;
  }
  std::vector<Eigen::Vector2d> points;
  double x = 0, y = 0;
  while (in >> x >> y) points.emplace_back(x, y);
  if (points.size() != 256) {
    why = path + ": expected 256 points, got " + std::to_string(points.size());
    return std::nullopt;
  }
  return points;
}

}  // namespace

std::optional<ZhangData> load_zhang(const std::string& dir, std::string& why) {
  ZhangData data;
  auto model = read_points(dir + "/Model.txt", why);
  if (!model) return std::nullopt;
  data.model = std::move(*model);
  for (int v = 0; v < 5; ++v) {
    auto image = read_points(dir + "/data" + std::to_string(v + 1) + ".txt", why);
    if (!image) return std::nullopt;
    data.image[static_cast<std::size_t>(v)] = std::move(*image);
  }
  const std::string calib_path = dir + "/calibration-result-zhang-withdistortion.txt";
  std::ifstream in(calib_path);
  if (!in) {
    why = "cannot read " + calib_path;
    return std::nullopt;
  }
  auto& c = data.calibration;
  in >> c.alpha >> c.gamma >> c.beta >> c.u0 >> c.v0 >> c.k1 >> c.k2;
  for (int v = 0; v < 5; ++v) {
    auto& r = c.rotation[static_cast<std::size_t>(v)];
    auto& t = c.translation[static_cast<std::size_t>(v)];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) in >> r(i, j);
    }
    in >> t.x() >> t.y() >> t.z();
  }
  if (!in) {
    why = calib_path + ": malformed";
    return std::nullopt;
  }
  return data;
}

}  // namespace vg::pose6::testing
