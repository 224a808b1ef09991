#pragma once
// A scene as plain values (no VTK): what the JSON scene format describes. The VTK plugin
// builds actors from it. Units: metres; angles in degrees in the file, R = Rx Ry Rz.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace vg::scene {

using Vec3 = std::array<double, 3>;
using Rgb = std::array<double, 3>;

// Placement of an object: p_world = R(rotation_deg) * (scale * p_object) + position.
struct Placement {
  Vec3 position_m{0, 0, 0};
  Vec3 rotation_deg{0, 0, 0};  // R = Rx(rx) Ry(ry) Rz(rz)
  double scale{1.0};
};

enum class Shape { Cube, Sphere, Cylinder, Cone, Plane, Mesh };

struct Object {
  std::string name;
  Shape shape{Shape::Cube};
  Vec3 size_m{0.1, 0.1, 0.1};  // cube: x, y, z; plane: x, y (z ignored)
  double radius_m{0.05};       // sphere, cylinder, cone
  double height_m{0.1};        // cylinder, cone (along the object's y axis)
  std::filesystem::path mesh;  // Shape::Mesh: absolute path (STL, OBJ, VTP, PLY)
  Placement placement;
  Rgb color{0.8, 0.8, 0.8};
  double opacity{1.0};
  bool pickable{true};
  std::string label;  // optional text shown on the object (buttons)
};

struct CameraSetup {
  Vec3 position_m{0, 0, 1.0};
  Vec3 focal_point_m{0, 0, 0};
  Vec3 view_up{0, 1, 0};
  double view_angle_deg{30.0};
};

enum class LightKind { Headlight, Scene };

struct Light {
  LightKind kind{LightKind::Scene};
  Vec3 position_m{1, 1, 1};
  Vec3 focal_point_m{0, 0, 0};
  Rgb color{1, 1, 1};
  double intensity{1.0};
};

// The physical screen the scene is shown on (the workbench screen or the projected screen):
// its size in metres and pixels, and where it sits in the world (centre, facing +z by default).
struct WorkbenchScreen {
  double width_m{0.52};
  double height_m{0.32};
  int width_px{1024};
  int height_px{768};
  Vec3 center_m{0, 0, 0};
  Vec3 rotation_deg{0, 0, 0};
};

// Which device id drives which interaction role (empty: role off).
struct Roles {
  std::string manipulate{"mouse6d"};
  std::string navigate{"mouse4d"};
  std::string laser{"laser"};
  std::string head;  // head tracking (off-axis projection) is off unless a device is named
};

enum class NavigationMode { Fly, GrabWorld };

struct Navigation {
  NavigationMode mode{NavigationMode::Fly};
  Vec3 neutral_m{0, 0, 0.6};  // hand position (camera frame) at which fly speed is zero
  double dead_zone_m{0.02};   // offsets from neutral below this do nothing
  double gain{2.0};           // fly: world m/s per metre of offset; grab: world m per hand m
  double max_speed_mps{1.0};  // speed limit of the camera (world m/s)
  double roll_gain{1.0};      // 4-DOF roll -> camera roll, degrees per degree (fly)
};

struct Laser {
  double dwell_s{1.0};           // a still cursor this long clicks (0: off)
  double dwell_radius_px{12.0};  // "still" means within this radius (screen px)
  bool white_calibration{true};  // show a white image until a screen calibration arrives
  // The part of the renderer's viewport the projected screen covers, as VTK's normalised
  // viewport coordinates (x0, y0, x1, y1), bottom-left origin: the whole viewport by default;
  // less when the window is larger than what the projector shows.
  std::array<double, 4> region{0.0, 0.0, 1.0, 1.0};
};

// Camera frame -> world: p_world = scale * R(rotation_deg) * p_cam + translation_m.
struct TrackerToWorld {
  // Default: the camera sits at the screen and faces the user, so the user's right is the
  // camera's -x, up is -y, and moving the hand towards the screen (smaller z) goes into the
  // scene (world -z); a hand 0.6 m from the camera is at the world origin.
  Vec3 rotation_deg{0, 0, 180};
  Vec3 translation_m{0, 0, -0.6};
  double scale{1.0};
};

// How head tracking shows the scene: mono, or one of VTK's stereo types (vtkRenderWindow::
// SetStereoType), with the eyes eye_separation_m apart along the screen's horizontal.
enum class StereoMode {
  Off,                      // mono: one image from the point between the eyes
  CrystalEyes,              // quad-buffered (shutter glasses), where the window has the visual
  SplitViewportHorizontal,  // left eye in the left half of the viewport, right in the right
  Anaglyph,                 // left eye red, right eye cyan
  Interlaced,               // alternate rows (line-interlaced 3-D monitors)
  Left,                     // the left eye's image only (one projector of a passive pair)
  Right                     // the right eye's image only
};

struct Stereo {
  StereoMode mode{StereoMode::Off};
  double eye_separation_m{0.064};  // between the pupils
};

struct Interaction {
  Roles roles;
  TrackerToWorld tracker_to_world;
  Navigation navigation;
  Laser laser;
  double lost_after_s{0.5};       // no pose for this long: the device counts as lost
  double max_position_m{10.0};    // positions farther than this from the camera are absurd
  double cursor_margin_px{2048};  // cursor samples this far outside the screen are absurd
  double grab_radius_m{0.03};     // a trigger press this close to an object's surface grabs it
  // The VTK device (vtkEventDataDevice) the manipulating role's 3-D events carry:
  // "RightController", "LeftController", "GenericTracker" or "HeadMountedDisplay".
  std::string event_device{"RightController"};
  Stereo stereo;  // head tracking's view (the "head" role)
};

struct Scene {
  std::string name;
  std::filesystem::path file;
  Rgb background{0.1, 0.1, 0.14};
  std::optional<Rgb> background_top;  // gradient when present
  CameraSetup camera;
  std::vector<Light> lights;
  std::vector<Object> objects;
  WorkbenchScreen screen;
  Interaction interaction;

  const Object* find(const std::string& object_name) const;
};

}  // namespace vg::scene
