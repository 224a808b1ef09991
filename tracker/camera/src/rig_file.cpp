#include "vg/camera/rig_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include <Eigen/Geometry>

#include "vg/core/yaml_document.hpp"

namespace vg::camera {

const RigCameraPose* RigFile::find(const std::string& id) const {
  for (const auto& c : cameras)
    if (c.id == id) return &c;
  return nullptr;
}

namespace {

[[noreturn]] void fail(const std::string& path, const YAML::Node& node, const std::string& what) {
  const int line = node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
  throw RigFileError("rig file " + path + ": " + what +
                     (line > 0 ? " (line " + std::to_string(line) + ")" : ""));
}

template <int N>
Eigen::Matrix<double, N, 1> numbers(const std::string& path, const YAML::Node& cam,
                                    const char* key) {
  const YAML::Node v = cam[key];
  if (!v || !v.IsSequence() || v.size() != N)
    fail(path, v ? v : cam,
         std::string("'") + key + "' must be a list of " + std::to_string(N) + " numbers");
  Eigen::Matrix<double, N, 1> out;
  for (int i = 0; i < N; ++i) {
    double x = 0;
    if (!YAML::convert<double>::decode(v[i], x) || !std::isfinite(x))
      fail(path, v, std::string("'") + key + "' holds something that is not a finite number");
    out(i) = x;
  }
  return out;
}

RigCameraPose read_camera(const std::string& path, const YAML::Node& cam) {
  static const std::set<std::string> kKeys{"id", "camera_file", "position_m", "quaternion_wxyz",
                                           "rms_px"};
  if (!cam.IsMap()) fail(path, cam, "each camera must be a map");
  for (const auto& kv : cam) {
    const std::string key = kv.first.as<std::string>("");
    if (!kKeys.count(key)) fail(path, kv.first, "unknown key '" + key + "'");
  }
  RigCameraPose c;
  if (!cam["id"] || !cam["id"].IsScalar()) fail(path, cam, "a camera without 'id'");
  c.id = cam["id"].as<std::string>();
  if (c.id.empty() || c.id.size() > 64) fail(path, cam["id"], "'id' must be 1..64 characters");
  if (cam["camera_file"]) c.camera_file = cam["camera_file"].as<std::string>("");
  c.position_m = numbers<3>(path, cam, "position_m");
  if (c.position_m.norm() > 100) fail(path, cam["position_m"], "'position_m' further than 100 m");
  const Eigen::Vector4d q = numbers<4>(path, cam, "quaternion_wxyz");
  if (std::fabs(q.norm() - 1) > 1e-6)
    fail(path, cam["quaternion_wxyz"], "'quaternion_wxyz' is not a unit quaternion");
  c.rotation = Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized().toRotationMatrix();
  if (cam["rms_px"]) {
    double rms = 0;
    if (!YAML::convert<double>::decode(cam["rms_px"], rms) || !std::isfinite(rms) || rms < 0)
      fail(path, cam["rms_px"], "'rms_px' must be a number >= 0");
    c.rms_px = rms;
  }
  return c;
}

}  // namespace

RigFile read_rig_file(const std::string& path) {
  YAML::Node root;
  try {
    root = load_one_yaml_file(path);
  } catch (const YAML::BadFile&) {
    throw RigFileError("rig file " + path + " cannot be read");
  } catch (const YAML::Exception& e) {
    throw RigFileError("rig file " + path + ": not valid YAML (line " +
                       std::to_string(e.mark.line + 1) + ": " + e.msg + ")");
  }
  if (!root.IsMap()) throw RigFileError("rig file " + path + " must be a YAML map");
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>("");
    if (key != "frame" && key != "cameras") fail(path, kv.first, "unknown key '" + key + "'");
  }
  RigFile rig;
  rig.frame = root["frame"] ? root["frame"].as<std::string>("") : std::string();
  const YAML::Node cams = root["cameras"];
  if (!cams || !cams.IsSequence() || cams.size() == 0)
    throw RigFileError("rig file " + path + ": 'cameras' must be a non-empty list");
  std::set<std::string> ids;
  for (const auto& cam : cams) {
    rig.cameras.push_back(read_camera(path, cam));
    if (!ids.insert(rig.cameras.back().id).second)
      fail(path, cam, "camera id '" + rig.cameras.back().id + "' given twice");
  }
  return rig;
}

void write_rig_file(const std::string& path, const RigFile& rig) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap << YAML::Key << "frame" << YAML::Value << rig.frame;
  out << YAML::Key << "cameras" << YAML::Value << YAML::BeginSeq;
  for (const auto& c : rig.cameras) {
    const Eigen::Quaterniond q(c.rotation);
    const double s = q.w() < 0 ? -1.0 : 1.0;  // w >= 0, as everywhere (docs/design.md 4)
    out << YAML::BeginMap << YAML::Key << "id" << YAML::Value << c.id;
    if (!c.camera_file.empty()) out << YAML::Key << "camera_file" << YAML::Value << c.camera_file;
    out << YAML::Key << "position_m" << YAML::Value << YAML::Flow << YAML::BeginSeq
        << c.position_m.x() << c.position_m.y() << c.position_m.z() << YAML::EndSeq;
    out << YAML::Key << "quaternion_wxyz" << YAML::Value << YAML::Flow << YAML::BeginSeq
        << s * q.w() << s * q.x() << s * q.y() << s * q.z() << YAML::EndSeq;
    if (c.rms_px) out << YAML::Key << "rms_px" << YAML::Value << *c.rms_px;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    f << out.c_str() << '\n';
    if (!f) {
      std::remove(tmp.c_str());
      throw RigFileError("rig file " + path + " cannot be written");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw RigFileError("rig file " + path + " cannot be written: " + ec.message());
  }
}

}  // namespace vg::camera
