#include "vg/scene/scene_loader.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <set>
#include <sstream>
#include <system_error>
#include <utility>

#include "vg/scene/limits.hpp"

namespace vg::scene {

const Object* Scene::find(const std::string& object_name) const {
  for (const auto& o : objects) {
    if (o.name == object_name) return &o;
  }
  return nullptr;
}

namespace {

std::string number_text(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

// A position in metres: three finite numbers within +-limits::kCoordinateM.
Vec3 parse_coordinates(const JsonValue& v) {
  const Vec3 p = v.numbers<3>();
  for (std::size_t i = 0; i < 3; ++i) {
    if (std::abs(p[i]) > limits::kCoordinateM) {
      v.at(i).fail("coordinates are within +-" + number_text(limits::kCoordinateM) + " m, got " +
                   number_text(p[i]));
    }
  }
  return p;
}

// [x0, y0, x1, y1] within [0, 1], x0 < x1 and y0 < y1 by at least 1 % of the viewport.
std::array<double, 4> laser_region(const JsonValue& v) {
  const auto r = v.numbers<4>();
  for (double c : r)
    if (c < 0.0 || c > 1.0)
      v.fail("the laser's region is [x0, y0, x1, y1] of the viewport, each in [0, 1]");
  if (r[2] - r[0] < 0.01 || r[3] - r[1] < 0.01)
    v.fail("the laser's region needs x0 < x1 and y0 < y1 (at least 0.01 apart)");
  return r;
}

Vec3 coordinates_or(const JsonValue& v, const std::string& key, const Vec3& fallback) {
  return v.has(key) ? parse_coordinates(v[key]) : fallback;
}

// Euler angles in degrees, each within +-limits::kRotationDeg.
Vec3 rotation_or(const JsonValue& v, const std::string& key, const Vec3& fallback) {
  if (!v.has(key)) return fallback;
  const JsonValue r = v[key];
  const Vec3 a = r.numbers<3>();
  for (std::size_t i = 0; i < 3; ++i) {
    if (std::abs(a[i]) > limits::kRotationDeg) {
      r.at(i).fail("angles are within +-" + number_text(limits::kRotationDeg) + " degrees, got " +
                   number_text(a[i]));
    }
  }
  return a;
}

void require_range(const JsonValue& v, double x, double low, double high, const char* what) {
  if (x < low || x > high) {
    v.fail(std::string(what) + " is in [" + number_text(low) + ", " + number_text(high) +
           "], got " + number_text(x));
  }
}

// A length in metres (size, radius, height): within [kMinLengthM, kMaxLengthM].
double length_or(const JsonValue& v, const std::string& key, double fallback) {
  if (!v.has(key)) return fallback;
  const double x = v[key].positive();
  require_range(v[key], x, limits::kMinLengthM, limits::kMaxLengthM, "a length in metres");
  return x;
}

double scale_or(const JsonValue& v, const std::string& key, double fallback) {
  if (!v.has(key)) return fallback;
  const double x = v[key].positive();
  require_range(v[key], x, limits::kMinScale, limits::kMaxScale, "a scale");
  return x;
}

// A number of the interaction block within its range (limits.hpp), or the fallback.
double ranged_or(const JsonValue& v, const std::string& key, double fallback, limits::Range range,
                 const char* what) {
  if (!v.has(key)) return fallback;
  const double x = v[key].number();
  require_range(v[key], x, range.low, range.high, what);
  return x;
}

bool has_control_character(const std::string& s) {
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) return true;
  }
  return false;
}

// Text shown or printed (names, labels): no control characters, at most `max` units, counted
// in bytes or, with `code_points`, in UTF-8 code points (nlohmann has checked the encoding).
std::string parse_text(const JsonValue& v, std::size_t max, bool code_points, const char* what) {
  const std::string s = v.string();
  std::size_t n = 0;
  for (const char c : s) n += !code_points || (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  if (n > max) {
    v.fail(std::string(what) + " has " + std::to_string(n) +
           (code_points ? " characters" : " bytes") + ", at most " + std::to_string(max) +
           " are allowed");
  }
  if (has_control_character(s)) v.fail(std::string(what) + " contains a control character");
  return s;
}

Rgb parse_color(const JsonValue& v) {
  const auto c = v.numbers<3>();
  for (std::size_t i = 0; i < 3; ++i) {
    if (c[i] < 0 || c[i] > 1) v.at(i).fail("colour components are in [0, 1]");
  }
  return c;
}

Shape parse_shape(const JsonValue& v) {
  const std::string s = v.string();
  if (s == "cube") return Shape::Cube;
  if (s == "sphere") return Shape::Sphere;
  if (s == "cylinder") return Shape::Cylinder;
  if (s == "cone") return Shape::Cone;
  if (s == "plane") return Shape::Plane;
  v.fail("unknown shape \"" + s + "\" (cube, sphere, cylinder, cone, plane; or give \"mesh\")");
}

Object parse_object(const JsonValue& v, const JsonFile& file) {
  v.require_object();
  v.allow_only({"name", "shape", "mesh", "size_m", "radius_m", "height_m", "position_m",
                "rotation_deg", "scale", "color", "opacity", "pickable", "label"});
  Object o;
  o.name = parse_text(v["name"], limits::kNameBytes, false, "an object name");
  if (o.name.empty()) v["name"].fail("an object needs a non-empty name");
  if (v.has("mesh") == v.has("shape")) v.fail("give exactly one of \"shape\" and \"mesh\"");
  if (v.has("mesh")) {
    o.shape = Shape::Mesh;
    std::filesystem::path mesh = v["mesh"].string();
    if (mesh.is_relative()) mesh = file.directory() / mesh;
    const std::string ext = mesh.extension().string();
    if (ext != ".stl" && ext != ".obj" && ext != ".vtp" && ext != ".ply") {
      v["mesh"].fail("mesh files are .stl, .obj, .vtp or .ply, got \"" + ext + "\"");
    }
    if (!std::filesystem::is_regular_file(mesh)) {
      v["mesh"].fail("mesh file does not exist: " + mesh.string());
    }
    std::error_code ec;
    const std::uintmax_t bytes = std::filesystem::file_size(mesh, ec);
    if (ec || bytes > limits::kMeshFileBytes) {
      v["mesh"].fail("mesh file " + mesh.string() + " is " + std::to_string(bytes) +
                     " bytes, more than the " + std::to_string(limits::kMeshFileBytes >> 20) +
                     " MiB a mesh may have");
    }
    o.mesh = mesh;
  } else {
    o.shape = parse_shape(v["shape"]);
  }
  if (v.has("size_m")) {
    const JsonValue s = v["size_m"];
    o.size_m = s.numbers<3>();
    for (std::size_t i = 0; i < 3; ++i) {
      if (o.size_m[i] < 0) s.at(i).fail("sizes are >= 0");
      if (o.size_m[i] > limits::kMaxLengthM) {
        s.at(i).fail("sizes are at most " + number_text(limits::kMaxLengthM) + " m, got " +
                     number_text(o.size_m[i]));
      }
    }
  }
  o.radius_m = length_or(v, "radius_m", o.radius_m);
  o.height_m = length_or(v, "height_m", o.height_m);
  o.placement.position_m = coordinates_or(v, "position_m", o.placement.position_m);
  o.placement.rotation_deg = rotation_or(v, "rotation_deg", o.placement.rotation_deg);
  o.placement.scale = scale_or(v, "scale", 1.0);
  if (v.has("color")) o.color = parse_color(v["color"]);
  o.opacity = v.number_or("opacity", 1.0);
  if (o.opacity < 0 || o.opacity > 1) v["opacity"].fail("opacity is in [0, 1]");
  o.pickable = v.boolean_or("pickable", true);
  if (v.has("label")) o.label = parse_text(v["label"], limits::kLabelChars, true, "a label");
  return o;
}

Light parse_light(const JsonValue& v) {
  v.require_object();
  v.allow_only({"type", "position_m", "focal_point_m", "color", "intensity"});
  Light l;
  const std::string type = v.string_or("type", "scene");
  if (type == "headlight") {
    l.kind = LightKind::Headlight;
  } else if (type == "scene") {
    l.kind = LightKind::Scene;
  } else {
    v["type"].fail("light type is \"headlight\" or \"scene\", got \"" + type + "\"");
  }
  l.position_m = coordinates_or(v, "position_m", l.position_m);
  l.focal_point_m = coordinates_or(v, "focal_point_m", l.focal_point_m);
  if (v.has("color")) l.color = parse_color(v["color"]);
  l.intensity = v.number_or("intensity", 1.0);
  if (l.intensity < 0) v["intensity"].fail("intensity is >= 0");
  return l;
}

CameraSetup parse_camera(const JsonValue& v) {
  v.require_object();
  v.allow_only({"position_m", "focal_point_m", "view_up", "view_angle_deg"});
  CameraSetup c;
  c.position_m = coordinates_or(v, "position_m", c.position_m);
  c.focal_point_m = coordinates_or(v, "focal_point_m", c.focal_point_m);
  c.view_up = coordinates_or(v, "view_up", c.view_up);
  if (c.view_up == Vec3{0, 0, 0}) v["view_up"].fail("the view-up vector is not zero");
  c.view_angle_deg = v.positive_or("view_angle_deg", c.view_angle_deg);
  if (c.view_angle_deg >= 180) v["view_angle_deg"].fail("view angle is below 180 degrees");
  if (c.position_m == c.focal_point_m) v.fail("camera position equals its focal point");
  return c;
}

int parse_pixels(const JsonValue& v) {
  const double n = v.positive();
  if (n != static_cast<double>(static_cast<int>(n)) || n > 16384) {
    v.fail("expected a whole number of pixels up to 16384");
  }
  return static_cast<int>(n);
}

WorkbenchScreen parse_screen(const JsonValue& v) {
  v.require_object();
  v.allow_only({"width_m", "height_m", "width_px", "height_px", "center_m", "rotation_deg"});
  WorkbenchScreen s;
  s.width_m = length_or(v, "width_m", s.width_m);
  s.height_m = length_or(v, "height_m", s.height_m);
  if (v.has("width_px")) s.width_px = parse_pixels(v["width_px"]);
  if (v.has("height_px")) s.height_px = parse_pixels(v["height_px"]);
  s.center_m = coordinates_or(v, "center_m", s.center_m);
  s.rotation_deg = rotation_or(v, "rotation_deg", s.rotation_deg);
  return s;
}

}  // namespace

namespace {

Stereo parse_stereo(const JsonValue& v) {
  v.require_object();
  v.allow_only({"mode", "eye_separation_m"});
  static const std::pair<const char*, StereoMode> modes[] = {
      {"off", StereoMode::Off},
      {"crystal_eyes", StereoMode::CrystalEyes},
      {"split_horizontal", StereoMode::SplitViewportHorizontal},
      {"anaglyph", StereoMode::Anaglyph},
      {"interlaced", StereoMode::Interlaced},
      {"left", StereoMode::Left},
      {"right", StereoMode::Right}};
  Stereo s;
  const std::string mode = v.string_or("mode", "off");
  const auto* found = std::find_if(std::begin(modes), std::end(modes),
                                   [&](const auto& m) { return mode == m.first; });
  if (found == std::end(modes)) {
    v["mode"].fail(
        "stereo mode is \"off\", \"crystal_eyes\", \"split_horizontal\", \"anaglyph\", "
        "\"interlaced\", \"left\" or \"right\", got \"" +
        mode + "\"");
  }
  s.mode = found->second;
  s.eye_separation_m = ranged_or(v, "eye_separation_m", s.eye_separation_m, limits::kEyeSeparationM,
                                 "the eye separation (m)");
  return s;
}

}  // namespace

Interaction parse_interaction(const JsonValue& v) {
  v.require_object();
  v.allow_only({"roles", "tracker_to_world", "navigation", "laser", "lost_after_s",
                "max_position_m", "cursor_margin_px", "grab_radius_m", "event_device", "stereo"});
  Interaction in;
  if (v.has("roles")) {
    const JsonValue r = v["roles"];
    r.allow_only({"manipulate", "navigate", "laser", "head"});
    in.roles.manipulate = r.string_or("manipulate", in.roles.manipulate);
    in.roles.navigate = r.string_or("navigate", in.roles.navigate);
    in.roles.laser = r.string_or("laser", in.roles.laser);
    in.roles.head = r.string_or("head", in.roles.head);
  }
  if (v.has("tracker_to_world")) {
    const JsonValue t = v["tracker_to_world"];
    t.allow_only({"rotation_deg", "translation_m", "scale"});
    in.tracker_to_world.rotation_deg =
        rotation_or(t, "rotation_deg", in.tracker_to_world.rotation_deg);
    in.tracker_to_world.translation_m =
        coordinates_or(t, "translation_m", in.tracker_to_world.translation_m);
    in.tracker_to_world.scale = scale_or(t, "scale", in.tracker_to_world.scale);
  }
  if (v.has("navigation")) {
    const JsonValue n = v["navigation"];
    n.allow_only({"mode", "neutral_m", "dead_zone_m", "gain", "max_speed_mps", "roll_gain"});
    const std::string mode = n.string_or("mode", "fly");
    if (mode == "fly") {
      in.navigation.mode = NavigationMode::Fly;
    } else if (mode == "grab_world") {
      in.navigation.mode = NavigationMode::GrabWorld;
    } else {
      n["mode"].fail("navigation mode is \"fly\" or \"grab_world\", got \"" + mode + "\"");
    }
    in.navigation.neutral_m = coordinates_or(n, "neutral_m", in.navigation.neutral_m);
    in.navigation.dead_zone_m = ranged_or(n, "dead_zone_m", in.navigation.dead_zone_m,
                                          limits::kDeadZoneM, "the dead zone (m)");
    in.navigation.gain =
        ranged_or(n, "gain", in.navigation.gain, limits::kNavigationGain, "the navigation gain");
    in.navigation.max_speed_mps = ranged_or(n, "max_speed_mps", in.navigation.max_speed_mps,
                                            limits::kMaxSpeedMps, "the speed limit (m/s)");
    in.navigation.roll_gain =
        ranged_or(n, "roll_gain", in.navigation.roll_gain, limits::kRollGain, "the roll gain");
  }
  if (v.has("laser")) {
    const JsonValue l = v["laser"];
    l.allow_only({"dwell_s", "dwell_radius_px", "white_calibration", "region"});
    in.laser.dwell_s =
        ranged_or(l, "dwell_s", in.laser.dwell_s, limits::kDwellS, "the dwell time (s, 0: off)");
    in.laser.dwell_radius_px = ranged_or(l, "dwell_radius_px", in.laser.dwell_radius_px,
                                         limits::kDwellRadiusPx, "the dwell radius (px)");
    in.laser.white_calibration = l.boolean_or("white_calibration", in.laser.white_calibration);
    if (l.has("region")) in.laser.region = laser_region(l["region"]);
  }
  in.lost_after_s =
      ranged_or(v, "lost_after_s", in.lost_after_s, limits::kLostAfterS, "the lost time (s)");
  in.max_position_m = ranged_or(v, "max_position_m", in.max_position_m, limits::kMaxPositionM,
                                "the position limit (m)");
  in.cursor_margin_px = ranged_or(v, "cursor_margin_px", in.cursor_margin_px,
                                  limits::kCursorMarginPx, "the cursor margin (px)");
  in.grab_radius_m =
      ranged_or(v, "grab_radius_m", in.grab_radius_m, limits::kGrabRadiusM, "the grab radius (m)");
  in.event_device = v.string_or("event_device", in.event_device);
  if (in.event_device != "RightController" && in.event_device != "LeftController" &&
      in.event_device != "GenericTracker" && in.event_device != "HeadMountedDisplay") {
    v["event_device"].fail(
        "event_device is \"RightController\", \"LeftController\", \"GenericTracker\" or "
        "\"HeadMountedDisplay\", got \"" +
        in.event_device + "\"");
  }
  if (v.has("stereo")) in.stereo = parse_stereo(v["stereo"]);
  return in;
}

Interaction load_interaction(const std::filesystem::path& path) {
  const JsonFile file = JsonFile::load(path);
  return parse_interaction(JsonValue(file));
}

Scene parse_scene(const JsonFile& file) {
  const JsonValue root(file);
  root.require_object();
  root.allow_only({"name", "background", "background_top", "camera", "lights", "objects", "screen",
                   "interaction"});
  Scene scene;
  scene.file = file.name();
  scene.name = root.string_or("name", std::filesystem::path(file.name()).stem().string());
  if (root.has("background")) scene.background = parse_color(root["background"]);
  if (root.has("background_top")) scene.background_top = parse_color(root["background_top"]);
  if (root.has("camera")) scene.camera = parse_camera(root["camera"]);
  if (root.has("lights")) {
    const JsonValue lights = root["lights"];
    if (lights.size() > limits::kLights) {
      lights.fail("a scene has at most " + std::to_string(limits::kLights) + " lights, this one " +
                  std::to_string(lights.size()));
    }
    for (std::size_t i = 0; i < lights.size(); ++i)
      scene.lights.push_back(parse_light(lights.at(i)));
  }
  const JsonValue objects = root["objects"];
  if (objects.size() > limits::kObjects) {
    objects.fail("a scene has at most " + std::to_string(limits::kObjects) + " objects, this one " +
                 std::to_string(objects.size()));
  }
  std::set<std::string> names;
  std::uintmax_t mesh_bytes = 0;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    Object o = parse_object(objects.at(i), file);
    if (!names.insert(o.name).second) {
      objects.at(i)["name"].fail("duplicate object name \"" + o.name + "\"");
    }
    if (o.shape == Shape::Mesh) {
      mesh_bytes += std::filesystem::file_size(o.mesh);
      if (mesh_bytes > limits::kSceneMeshBytes) {
        objects.at(i)["mesh"].fail(
            "the scene's meshes (each object reads its own) add up to more "
            "than " +
            std::to_string(limits::kSceneMeshBytes >> 20) + " MiB");
      }
    }
    scene.objects.push_back(std::move(o));
  }
  if (root.has("screen")) scene.screen = parse_screen(root["screen"]);
  if (root.has("interaction")) scene.interaction = parse_interaction(root["interaction"]);
  return scene;
}

Scene load_scene(const std::filesystem::path& path) { return parse_scene(JsonFile::load(path)); }

}  // namespace vg::scene
