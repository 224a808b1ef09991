// vg-calibrate: camera intrinsics from images of a chessboard or circle grid, or from frames of
// the 6-DOF mouse's own LED pattern (--from-record: self-calibration), written as the camera
// file vg-tracker reads (docs/design.md 6). Exit codes: 0 written, 2 bad command line,
// 3 unreadable input (image, folder, camera), 4 calibration failed, 5 output not writable.
// `vg-calibrate extrinsics` solves a rig's camera poses instead (extrinsics_command.hpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <optional>

#include <opencv2/imgcodecs.hpp>
#include "vg/cli/cli11.hpp"

#include "extrinsics_command.hpp"
#include "from_record.hpp"
#include "vg/calib/calibrator.hpp"
#include "vg/camera/camera_file.hpp"
#include "vg/camera/distortion_check.hpp"
#include "vg/capture/v4l2_camera.hpp"
#include "vg/cli/output_paths.hpp"
#include "vg/io/grey.hpp"
#include "vg/io/source_error.hpp"

namespace {

enum Exit { kOk = 0, kUsage = 2, kInput = 3, kCalibration = 4, kOutput = 5 };

bool is_image(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tif" ||
         ext == ".tiff" || ext == ".pgm";
}

std::vector<std::string> expand_inputs(const std::vector<std::string>& inputs) {
  std::vector<std::string> files;
  for (const auto& in : inputs) {
    std::error_code ec;
    if (std::filesystem::is_directory(in, ec)) {
      std::vector<std::string> found;
      for (const auto& e : std::filesystem::directory_iterator(in, ec))
        if (e.is_regular_file() && is_image(e.path())) found.push_back(e.path().string());
      std::sort(found.begin(), found.end());
      if (found.empty()) throw std::runtime_error("folder " + in + " holds no images");
      files.insert(files.end(), found.begin(), found.end());
    } else if (std::filesystem::exists(in, ec)) {
      files.push_back(in);
    } else {
      throw std::runtime_error("image or folder " + in + " does not exist");
    }
  }
  return files;
}

// Why -o cannot be written before anything is read: it is an input, exists without
// --overwrite, or its folder is not writable.
std::optional<std::string> output_problem(const std::string& output,
                                          const std::vector<std::string>& images,
                                          const std::string& device, bool overwrite) {
  vg::cli::OutputPaths paths(overwrite);
  std::vector<std::string> files;
  try {
    files = expand_inputs(images);  // the images of a folder, not its other files
  } catch (const std::exception&) {
    // Reported when the images are read.
  }
  for (const auto& in : files) paths.add_input("--images", in);
  paths.add_input("--device", device);
  paths.add_output_file("-o", output);
  try {
    paths.check();
  } catch (const vg::cli::OutputPathError& e) {
    return e.what();
  }
  if (const auto why = vg::cli::unwritable_reason(output)) return "-o " + output + ": " + *why;
  return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "extrinsics")
    return vg::calib::app::extrinsics_main(argc, argv);
  CLI::App app{"vg-calibrate: camera calibration from a chessboard or circle grid"};
  app.footer(R"(Examples:
  vg-calibrate --images shots/ --board chessboard --cols 9 --rows 6 --pitch-mm 25 -o camera.yaml
  vg-calibrate --device /dev/video0 --views 20 --cols 9 --rows 6 --pitch-mm 25 -o camera.yaml
  vg-calibrate --from-record rec/%06d.png -o camera.yaml    (vg-tracker --record-video rec/)
  vg-calibrate extrinsics cam0.jsonl cam1.jsonl -o rig.yaml   (a rig: vg-calibrate extrinsics --help)
The output is OpenCV FileStorage YAML (camera_matrix, distortion_coefficients, image_width,
image_height); pass it to vg-tracker --camera. Exit codes: 0 ok, 2 usage, 3 input, 4 calibration
failed, 5 output not writable.)");
  std::vector<std::string> images;
  std::string device;
  std::string board_name = "chessboard";
  vg::calib::BoardSpec board;
  double pitch_mm = 25;
  int views = 15;
  double interval_s = 1.0;
  std::string output;
  vg::calib::CalibrationOptions options;
  bool k3 = false;
  vg::calib_app::FromRecordOptions from_record;
  auto* images_opt = app.add_option("--images", images, "image files or folders of images");
  auto* device_opt = app.add_option("--device", device, "V4L2 camera to take the views from");
  auto* record_opt = app.add_option(
      "--from-record", from_record.source,
      "self-calibration: frames of the 6-DOF mouse moving (a --record-video folder's "
      "DIR/%06d.png, an image sequence or a video file)");
  images_opt->excludes(device_opt);
  record_opt->excludes(images_opt)->excludes(device_opt);
  app.add_option("--device-file", from_record.device_file,
                 "with --from-record: the 6-DOF LED pattern (default: the design's)")
      ->needs(record_opt)
      ->check(CLI::ExistingFile);
  app.add_option("--fov", from_record.fov_deg,
                 "with --from-record: the horizontal field of view to start from, degrees")
      ->needs(record_opt)
      ->capture_default_str()
      ->check(CLI::Range(10.0, 150.0));
  app.add_option("--max-views", from_record.max_views,
                 "with --from-record: views used in the fit, spread over image and tilt")
      ->needs(record_opt)
      ->capture_default_str()
      ->check(CLI::Range(12, 1000));
  app.add_option("--board", board_name, "chessboard | circles | acircles")
      ->capture_default_str()
      ->check(CLI::IsMember({"chessboard", "circles", "acircles"}));
  app.add_option("--cols", board.cols, "inner corners (or circles) per row")
      ->capture_default_str()
      ->check(CLI::Range(2, 100));
  app.add_option("--rows", board.rows, "inner corners (or circles) per column")
      ->capture_default_str()
      ->check(CLI::Range(2, 100));
  app.add_option("--pitch-mm", pitch_mm, "square size or circle spacing, mm")
      ->capture_default_str();
  app.add_option("--views", views, "views to collect from the camera")
      ->capture_default_str()
      ->check(CLI::Range(3, 1000));
  app.add_option("--interval", interval_s, "seconds between camera views")->capture_default_str();
  app.add_option("-o,--output", output, "camera file to write")->required();
  bool overwrite = false;
  app.add_flag("--overwrite", overwrite,
               "replace an existing output (never one of the images or the device)");
  app.add_flag("--k3", k3, "also estimate k3 (wide-angle lenses)");
  app.add_flag("--k1-only", options.fix_k2, "estimate k1 only (k2 = 0)");
  app.add_flag("--zero-tangent", options.zero_tangential, "assume no tangential distortion");
  app.add_flag("--fix-aspect", options.fix_aspect, "assume square pixels (fx = fy)");
  try {
    app.parse(argc, argv);
    if (images.empty() && device.empty() && from_record.source.empty())
      throw CLI::RequiredError("--images, --device or --from-record");
    // CLI11's number checks let NaN through.
    if (!(std::isfinite(pitch_mm) && pitch_mm > 0 && pitch_mm <= 10000))
      throw CLI::ValidationError("--pitch-mm", "must be a size in (0, 10000] mm");
    if (!(std::isfinite(interval_s) && interval_s >= 0 && interval_s <= 3600))
      throw CLI::ValidationError("--interval", "must be 0 to 3600 seconds");
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kUsage;
  }
  if (!std::isfinite(from_record.fov_deg)) {
    std::cerr << "vg-calibrate: --fov must be a number of degrees\n";
    return kUsage;
  }
  if (const auto problem = output_problem(output, images, device, overwrite)) {
    std::cerr << "vg-calibrate: " << *problem << '\n';
    return kUsage;
  }
  options.fix_k3 = !k3;
  board.kind = *vg::calib::parse_board_kind(board_name);
  board.pitch_m = pitch_mm / 1000.0;

  vg::calib::Calibrator calibrator(board);
  std::optional<vg::calib::CalibrationResult> calibrated;
  std::string target = board.describe();
  if (!from_record.source.empty()) {
    from_record.options = options;
    from_record.options.zero_tangential = true;  // 5-6 points a view: k1 k2 only
    target = "6-DOF LED pattern (self-calibration from " + from_record.source + ")";
    try {
      calibrated = vg::calib_app::calibrate_from_record(from_record);
    } catch (const vg::calib::CalibrationError& e) {
      std::cerr << "vg-calibrate: " << e.what() << '\n';
      return kCalibration;
    } catch (const std::exception& e) {
      std::cerr << "vg-calibrate: " << e.what() << '\n';
      return kInput;
    }
  }
  try {
    if (!calibrated && !images.empty()) {
      for (const auto& file : expand_inputs(images)) {
        cv::Mat grey;
        try {
          grey = vg::io::read_grey8(file);
        } catch (const vg::io::SourceError& e) {
          throw std::runtime_error("cannot read image " + file + ": " + e.what());
        }
        const bool found = calibrator.add_view(grey, file);
        std::cerr << file << ": " << (found ? "board found" : "no board, skipped") << '\n';
      }
    } else if (!calibrated) {
      vg::capture::CaptureSettings settings;
      settings.device = device;
      settings.manual_controls = false;  // calibration wants a well exposed board
      vg::capture::V4l2Camera camera(vg::capture::system_device_io(), settings);
      camera.open();
      std::cerr << device << ": " << camera.format().card << ", show the board in " << views
                << " different poses\n";
      auto last = std::chrono::steady_clock::now() - std::chrono::hours(1);
      while (static_cast<int>(calibrator.views()) < views) {
        auto frame = camera.grab();
        if (!frame) continue;
        const auto now = std::chrono::steady_clock::now();
        if (now - last < std::chrono::duration<double>(interval_s)) continue;
        if (calibrator.add_view(frame->image, "frame " + std::to_string(frame->index))) {
          last = now;
          std::cerr << "view " << calibrator.views() << "/" << views << " taken\n";
        }
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "vg-calibrate: " << e.what() << '\n';
    return kInput;
  }

  try {
    if (!calibrated) calibrated = calibrator.calibrate(options);
  } catch (const std::exception& e) {
    std::cerr << "vg-calibrate: " << e.what() << '\n';
    return kCalibration;
  }
  const vg::calib::CalibrationResult& result = *calibrated;
  for (std::size_t i = 0; i < result.per_view_rms_px.size(); ++i)
    std::printf("%s: reprojection error %.3f px\n", result.view_names[i].c_str(),
                result.per_view_rms_px[i]);
  const auto& m = result.model;
  std::printf("fx %.3f fy %.3f cx %.3f cy %.3f (horizontal FOV %.2f deg)\n", m.fx(), m.fy(), m.cx(),
              m.cy(), m.horizontal_fov_rad() * 180.0 / std::numbers::pi);
  std::printf("distortion");
  for (double d : m.distortion()) std::printf(" %.5f", d);
  std::printf("\nRMS reprojection error %.3f px over %zu views\n", result.rms_px,
              result.per_view_rms_px.size());
  // vg-tracker would refuse such a file; too few views or none near the corners give one.
  if (const auto problem = vg::camera::distortion_problem(m)) {
    std::cerr << "vg-calibrate: the fit is no real lens, nothing written: " << *problem
              << " (take more views, with the board also near the image corners)\n";
    return kCalibration;
  }
  try {
    vg::camera::write_camera_file(
        output, m,
        vg::camera::CalibrationInfo{result.rms_px, static_cast<int>(result.per_view_rms_px.size()),
                                    target});
  } catch (const std::exception& e) {
    std::cerr << "vg-calibrate: " << e.what() << '\n';
    return kOutput;
  }
  std::printf("wrote %s\n", output.c_str());
  return kOk;
}
