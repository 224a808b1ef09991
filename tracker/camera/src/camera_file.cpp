#include "vg/camera/camera_file.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <opencv2/core.hpp>

#include "vg/camera/distortion_check.hpp"
#include "vg/core/yaml_document.hpp"

namespace vg::camera {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw CameraFileError("camera file " + path + ": " + what);
}

// OpenCV writes "%YAML:1.0", which is not a valid YAML directive; the rest of its format (a
// !!opencv-matrix map of rows, cols, dt, data) is plain YAML, as ROS camera_info is.
std::string yaml_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot be read (" + std::string(std::strerror(errno)) + ")");
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  if (text.rfind("%YAML:", 0) == 0) {
    const auto eol = text.find('\n');
    text = eol == std::string::npos ? std::string{} : text.substr(eol);  // lines keep their numbers
  }
  return text;
}

// The keys a camera file may have. Read: the image size, the camera matrix, the distortion
// (and ROS's distortion_model). Accepted and not used: what vg-calibrate, OpenCV's calibration
// samples and ROS camera_info files also write. Any other key is a typo or another format.
const std::set<std::string, std::less<>> kCameraKeys = {
    "image_width", "image_height", "camera_matrix", "distortion_coefficients", "distortion_model",
    // vg-calibrate and OpenCV's calibration samples
    "calibration_time", "board", "nr_of_frames", "nframes", "avg_reprojection_error", "board_width",
    "board_height", "square_size", "aspectRatio", "fix_aspect_ratio", "flags", "fisheye_model",
    "per_view_reprojection_errors", "extrinsic_parameters", "image_points", "grid_points",
    // ROS camera_info
    "camera_name", "rectification_matrix", "projection_matrix"};
const std::set<std::string, std::less<>> kMatrixKeys = {"rows", "cols", "dt", "data"};

// Every key of `map` is one of `known`, named with its line when not.
void check_keys(const YAML::Node& map, const std::set<std::string, std::less<>>& known,
                const std::string& path, const std::string& where) {
  for (const auto& kv : map) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "(not a name)";
    if (!known.count(key))
      fail(path, where + "unknown key '" + key + "' (line " +
                     std::to_string(kv.first.Mark().line + 1) + ")");
  }
}

int read_int(const YAML::Node& root, const std::string& key, const std::string& path) {
  const YAML::Node node = root[key];
  if (!node) fail(path, "missing key '" + key + "'");
  try {
    return node.as<int>();
  } catch (const YAML::Exception&) {
    fail(path, "'" + key + "' is not an integer");
  }
}

std::vector<double> read_matrix(const YAML::Node& root, const std::string& key,
                                const std::string& path, int& rows, int& cols) {
  const YAML::Node node = root[key];
  if (!node) fail(path, "missing key '" + key + "'");
  if (!node.IsMap() || !node["data"] || !node["rows"] || !node["cols"])
    fail(path, "'" + key + "' must be a matrix with rows, cols and data");
  check_keys(node, kMatrixKeys, path, "'" + key + "': ");
  std::vector<double> data;
  try {
    rows = node["rows"].as<int>();
    cols = node["cols"].as<int>();
    data = node["data"].as<std::vector<double>>();
  } catch (const YAML::Exception&) {
    fail(path, "'" + key + "' has non-numeric rows, cols or data");
  }
  if (rows < 0 || cols < 0 ||
      static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols) != data.size())
    fail(path, "'" + key + "' has " + std::to_string(data.size()) + " values for " +
                   std::to_string(rows) + "x" + std::to_string(cols));
  for (double v : data)
    if (!std::isfinite(v)) fail(path, "'" + key + "' has a non-finite value");
  return data;
}

// The camera matrix's intrinsics, each check naming the key.
Intrinsics read_intrinsics(const YAML::Node& root, const std::string& path, cv::Size size) {
  int rows = 0, cols = 0;
  const auto k = read_matrix(root, "camera_matrix", path, rows, cols);
  if (rows != 3 || cols != 3) fail(path, "'camera_matrix' must be 3x3");
  const Intrinsics in{k[0], k[4], k[2], k[5], k[1]};
  if (!(in.fx > 0 && in.fy > 0)) fail(path, "'camera_matrix' has a non-positive focal length");
  // Below one pixel the view would be wider than 179 degrees: a unit mix-up (metres, mm).
  if (in.fx < 1 || in.fy < 1)
    fail(path, "'camera_matrix' has a focal length below 1 px (fx " + std::to_string(in.fx) +
                   ", fy " + std::to_string(in.fy) + ")");
  if (const auto problem = field_of_view_problem(in, size)) fail(path, *problem);
  if (k[3] != 0 || k[6] != 0 || k[7] != 0 || k[8] != 1)
    fail(path, "'camera_matrix' is not an intrinsic matrix [fx s cx; 0 fy cy; 0 0 1]");
  if (in.cx < 0 || in.cx > size.width || in.cy < 0 || in.cy > size.height)
    fail(path, "principal point lies outside the " + std::to_string(size.width) + "x" +
                   std::to_string(size.height) + " image");
  return in;
}

std::vector<double> read_distortion(const YAML::Node& root, const std::string& path) {
  int rows = 0, cols = 0;
  // ROS calls the key distortion_coefficients too (and D in ROS 2 messages, not files).
  auto d = read_matrix(root, "distortion_coefficients", path, rows, cols);
  const std::size_t n = d.size();
  if (n != 0 && n != 4 && n != 5 && n != 8 && n != 12 && n != 14)
    fail(path, "'distortion_coefficients' must have 0, 4, 5, 8, 12 or 14 values, has " +
                   std::to_string(n));
  if (root["distortion_model"]) {
    const auto model = root["distortion_model"].as<std::string>("");
    if (model != "plumb_bob" && model != "rational_polynomial")
      fail(path,
           "distortion_model '" + model + "' is not supported (plumb_bob, rational_polynomial)");
  }
  return d;
}

}  // namespace

CameraModel read_camera_file(const std::string& path) {
  YAML::Node root;
  try {
    root = load_one_yaml_document(yaml_text(path));
  } catch (const YAML::Exception& e) {
    fail(path, "is not valid YAML (line " + std::to_string(e.mark.line + 1) + ": " + e.msg + ")");
  }
  if (!root.IsMap()) fail(path, "is not a YAML map of camera parameters");
  check_keys(root, kCameraKeys, path, "");

  const cv::Size size(read_int(root, "image_width", path), read_int(root, "image_height", path));
  if (size.width <= 0 || size.height <= 0)
    fail(path, "image size " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                   " is not positive");
  const Intrinsics intrinsics = read_intrinsics(root, path, size);
  std::vector<double> distortion = read_distortion(root, path);
  if (const auto problem = distortion_problem(intrinsics, size, distortion)) fail(path, *problem);
  if (distortion.size() > 8)
    fail(path, "'distortion_coefficients' has " + std::to_string(distortion.size()) +
                   " values: the thin-prism (s1..s4) and tilt (tx, ty) terms are not supported, "
                   "use 4, 5 or 8");
  try {
    return CameraModel(intrinsics, size, std::move(distortion));
  } catch (const CameraError& e) {
    fail(path, e.what());
  }
}

void check_image_size(const CameraModel& model, int width, int height, const std::string& path) {
  if (model.width() != width || model.height() != height)
    throw CameraFileError("camera file " + path + ": calibrated for " +
                          std::to_string(model.width()) + "x" + std::to_string(model.height()) +
                          " but the source gives " + std::to_string(width) + "x" +
                          std::to_string(height));
}

void write_camera_file(const std::string& path, const CameraModel& model,
                       const std::optional<CalibrationInfo>& info) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  try {
    cv::FileStorage fs(tmp, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) throw CameraFileError("camera file " + path + ": cannot be written");
    std::time_t now = std::time(nullptr);
    char stamp[64];
    std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    fs << "calibration_time" << stamp;
    fs << "image_width" << model.width();
    fs << "image_height" << model.height();
    if (info) {
      fs << "board" << info->board;
      fs << "nr_of_frames" << info->views;
      fs << "avg_reprojection_error" << info->rms_px;
    }
    fs << "camera_matrix" << cv::Mat(model.camera_matrix());
    std::vector<double> dist = model.distortion();
    if (dist.empty()) dist.assign(5, 0.0);  // OpenCV's readers expect the matrix
    fs << "distortion_coefficients" << cv::Mat(dist, true);
    fs.release();
  } catch (const cv::Exception& e) {
    std::remove(tmp.c_str());
    throw CameraFileError("camera file " + path + ": cannot be written (" + e.what() + ")");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw CameraFileError("camera file " + path + ": cannot be written (" + ec.message() + ")");
  }
}

}  // namespace vg::camera
