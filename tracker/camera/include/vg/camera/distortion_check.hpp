#pragma once
// Sanity of a camera model's distortion coefficients (OpenCV's model: k1 k2 p1 p2 [k3 [k4 k5 k6
// [s1..s4 [tx ty]]]]): bounds that real lenses and OpenCV's calibration stay well inside, and a
// radial model that grows monotonically out to the image corners, so that undistortion is well
// defined over the whole image (docs/tracker.md, "Camera file: distortion bounds").
#include <optional>
#include <string>

#include <span>

#include "vg/camera/camera_model.hpp"

namespace vg::camera {

// |k1..k6| above this is garbage, not a lens: OpenCV's rational fits reach tens to hundreds,
// with numerator and denominator cancelling; plumb_bob fits of real lenses stay below ~10.
inline constexpr double kMaxRadialCoefficient = 1000;
// Decentring (p1, p2) and thin-prism (s1..s4) terms of real lenses are ~1e-3.
inline constexpr double kMaxTangentialCoefficient = 0.1;
// Sensor tilt (tx, ty), radians: Scheimpflug adapters tilt by a few degrees.
inline constexpr double kMaxTiltRad = 0.5;
// The distorted corner radius over the undistorted one: beyond these no lens a pinhole-plus-
// polynomial model can describe.
inline constexpr double kMaxCornerStretch = 10;
// |k1| of a polynomial (plumb_bob) model, no rational terms: real lenses' fits stay below ~1
// (Zhang's camera -0.23, wide webcams about -0.4); beyond 10 no pinhole-plus-polynomial lens.
inline constexpr double kMaxPolynomialK1 = 10;
// Field of view the focal length gives over the image, each axis, degrees: below 1 degree is a
// telescope (or a focal length in the wrong unit), above 170 more than a pinhole model holds.
inline constexpr double kMinFovDeg = 1;
inline constexpr double kMaxFovDeg = 170;

// The problem with the focal lengths (naming fx or fy and the field of view they give), or
// nullopt. For finite, positive focal lengths.
std::optional<std::string> field_of_view_problem(const Intrinsics& intrinsics, cv::Size image_size);

// The problem, naming the coefficient(s), or nullopt when the distortion is usable. Takes the
// coefficients as a file gives them (any of OpenCV's lengths, 12 and 14 included), for a
// camera with positive focal lengths and image size (read_camera_file checks those first).
std::optional<std::string> distortion_problem(const Intrinsics& intrinsics, cv::Size image_size,
                                              std::span<const double> distortion);
std::optional<std::string> distortion_problem(const CameraModel& model);

}  // namespace vg::camera
