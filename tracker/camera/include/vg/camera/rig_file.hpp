#pragma once
// The rig file (docs/camera.md, "Rig file"): where each camera of a several-camera setup is, in
// one common frame. YAML:
//   frame: cam0                      # the name of the common frame
//   cameras:
//     - id: cam0
//       camera_file: cam0/camera.yaml   # optional, relative to the rig file
//       position_m: [x, y, z]            # the camera's origin in the common frame
//       quaternion_wxyz: [w, x, y, z]    # R of p_common = R p_camera + t
//       rms_px: 0.02                     # optional: its reprojection RMS (vg-calibrate)
// vg-synth writes the rig it rendered (its truth), vg-calibrate extrinsics the rig it solved.
// Every problem is a RigFileError whose message names the file, the key and the line.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace vg::camera {

class RigFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RigCameraPose {
  std::string id;
  std::string camera_file;                                // as written in the file (empty: none)
  Eigen::Matrix3d rotation{Eigen::Matrix3d::Identity()};  // common <- camera
  Eigen::Vector3d position_m{Eigen::Vector3d::Zero()};
  std::optional<double> rms_px;
};

struct RigFile {
  std::string frame;
  std::vector<RigCameraPose> cameras;
  // The camera of this id, or nullptr.
  const RigCameraPose* find(const std::string& id) const;
};

// At least one camera, unique non-empty ids (at most 64 characters), a unit quaternion
// (within 1e-6, normalised on reading), finite positions within 100 m.
RigFile read_rig_file(const std::string& path);
// Through a temporary file renamed into place. Throws RigFileError naming the path.
void write_rig_file(const std::string& path, const RigFile& rig);

}  // namespace vg::camera
