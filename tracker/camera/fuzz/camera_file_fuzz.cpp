// libFuzzer target for camera files (OpenCV FileStorage YAML or ROS camera_info YAML): any bytes
// are a camera file, read with read_camera_file. The contract: the file loads, as a model of
// positive size with finite intrinsics, a focal length of at least 1 px and its principal point
// inside the image, or it is refused with a CameraFileError naming the file. A crash, a
// sanitizer report, any other exception, a 10 s hang or 1 GB of memory is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "vg/camera/camera_file.hpp"
#include "vg/fuzzing/scratch_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const vg::fuzzing::ScratchFile scratch("camera.yaml", data, size);
  const std::string path = scratch.path().string();
  try {
    const vg::camera::CameraModel model = vg::camera::read_camera_file(path);
    const auto k = model.intrinsics();
    if (model.width() <= 0 || model.height() <= 0) std::abort();
    if (!(std::isfinite(k.fx) && std::isfinite(k.fy) && k.fx >= 1 && k.fy >= 1)) std::abort();
    if (!(k.cx >= 0 && k.cx <= model.width() && k.cy >= 0 && k.cy <= model.height())) std::abort();
  } catch (const vg::camera::CameraFileError& e) {
    if (std::string(e.what()).find(path) == std::string::npos) std::abort();
  }
  return 0;
}
