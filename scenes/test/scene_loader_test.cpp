#include "vg/scene/scene_loader.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "vg/scene/limits.hpp"

#include <gtest/gtest.h>

namespace vg::scene {
namespace {

std::filesystem::path scenes_dir() { return VG_SCENES_DIR; }

std::string error_of(const std::string& text) {
  try {
    const JsonFile f = JsonFile::parse(text, "t.json");
    parse_scene(f);
  } catch (const JsonFileError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneLoader, LoadsTheLabBench) {
  const Scene s = load_scene(scenes_dir() / "lab-bench.json");
  EXPECT_EQ(s.name, "lab-bench");
  ASSERT_NE(s.find("red-cube"), nullptr);
  EXPECT_EQ(s.find("red-cube")->shape, Shape::Cube);
  EXPECT_FALSE(s.find("bench")->pickable);
  ASSERT_NE(s.find("tetrahedron"), nullptr);
  EXPECT_EQ(s.find("tetrahedron")->shape, Shape::Mesh);
  EXPECT_TRUE(std::filesystem::exists(s.find("tetrahedron")->mesh));
  EXPECT_EQ(s.interaction.roles.manipulate, "mouse6d");
  EXPECT_EQ(s.screen.width_px, 1024);
  EXPECT_TRUE(s.background_top.has_value());
}

TEST(SceneLoader, LoadsThePresentationScreen) {
  const Scene s = load_scene(scenes_dir() / "presentation-screen.json");
  ASSERT_NE(s.find("button-next"), nullptr);
  EXPECT_EQ(s.find("button-next")->label, "next");
  EXPECT_EQ(s.interaction.roles.manipulate, "");
  EXPECT_DOUBLE_EQ(s.interaction.laser.dwell_s, 1.0);
}

TEST(SceneLoader, ReportsLineOfAWrongType) {
  const std::string e = error_of(
      "{\"objects\": [\n"
      "  {\"name\": \"a\", \"shape\": \"cube\"},\n"
      "  {\"name\": \"b\", \"shape\": \"sphere\", \"radius_m\": -1}\n"
      "]}");
  EXPECT_NE(e.find("t.json:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("/objects/1/radius_m: expected a number > 0"), std::string::npos) << e;
}

TEST(SceneLoader, RejectsUnknownKeysShapesAndDuplicates) {
  EXPECT_NE(
      error_of("{\"objects\": [{\"name\": \"a\", \"shape\": \"cube\", \"positon_m\": [0,0,0]}]}")
          .find("unknown key \"positon_m\""),
      std::string::npos);
  EXPECT_NE(
      error_of("{\"objects\": [{\"name\": \"a\", \"shape\": \"torus\"}]}").find("unknown shape"),
      std::string::npos);
  EXPECT_NE(error_of("{\"objects\": [{\"name\": \"a\", \"shape\": \"cube\"},"
                     " {\"name\": \"a\", \"shape\": \"cube\"}]}")
                .find("duplicate object name"),
            std::string::npos);
  EXPECT_NE(error_of("{\"objects\": [{\"name\": \"a\"}]}").find("exactly one of"),
            std::string::npos);
  EXPECT_NE(error_of("{}").find("missing key \"objects\""), std::string::npos);
  EXPECT_NE(error_of("{\"objects\": [], \"background\": [2, 0, 0]}").find("[0, 1]"),
            std::string::npos);
}

TEST(SceneLoader, MissingMeshFileIsReported) {
  const std::string e =
      error_of("{\"objects\": [\n{\"name\": \"m\", \"mesh\": \"no/such/file.stl\"}]}");
  EXPECT_NE(e.find("t.json:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("mesh file does not exist"), std::string::npos) << e;
  EXPECT_NE(error_of("{\"objects\": [{\"name\": \"m\", \"mesh\": \"x.3ds\"}]}").find(".stl, .obj"),
            std::string::npos);
}

TEST(SceneLoader, MalformedSceneFileReportsLine) {
  const auto path = std::filesystem::temp_directory_path() / "vg_scene_malformed.json";
  {
    std::ofstream out(path);
    out << "{\n  \"objects\": [\n    {\"name\": \"a\" \"shape\": \"cube\"}\n  ]\n}\n";
  }
  try {
    load_scene(path);
    FAIL();
  } catch (const JsonFileError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find(path.string() + ":3:"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(SceneLoader, InteractionBlockParses) {
  const JsonFile f = JsonFile::parse(
      "{\"roles\": {\"head\": \"head\", \"manipulate\": \"m6\"},"
      " \"navigation\": {\"mode\": \"grab_world\", \"gain\": 3},"
      " \"tracker_to_world\": {\"scale\": 2}}",
      "i.json");
  const Interaction in = parse_interaction(JsonValue(f));
  EXPECT_EQ(in.roles.head, "head");
  EXPECT_EQ(in.roles.manipulate, "m6");
  EXPECT_EQ(in.roles.navigate, "mouse4d");
  EXPECT_EQ(in.navigation.mode, NavigationMode::GrabWorld);
  EXPECT_DOUBLE_EQ(in.navigation.gain, 3);
  EXPECT_DOUBLE_EQ(in.tracker_to_world.scale, 2);
  const JsonFile bad = JsonFile::parse("{\"navigation\": {\"mode\": \"warp\"}}", "i.json");
  EXPECT_THROW(parse_interaction(JsonValue(bad)), JsonFileError);
}

std::string interaction_error(const std::string& text) {
  try {
    const JsonFile f = JsonFile::parse(text, "i.json");
    parse_interaction(JsonValue(f));
  } catch (const JsonFileError& e) {
    return e.what();
  }
  return "";
}

// The interaction block's numbers have ranges like the scene's (limits.hpp): 1e300 or a
// negative gain were taken (sign and finiteness only).
TEST(SceneLimits, InteractionNumbersAreRanged) {
  const std::pair<const char*, const char*> refused[] = {
      {R"({"navigation": {"gain": 1e300}})",
       "/navigation/gain: the navigation gain is in [0.001, 1000], got 1e+300"},
      {R"({"navigation": {"max_speed_mps": 1e9}})", "/navigation/max_speed_mps: the speed limit"},
      {R"({"navigation": {"dead_zone_m": 50}})",
       "/navigation/dead_zone_m: the dead zone (m) is in"},
      {R"({"navigation": {"roll_gain": -1e6}})", "/navigation/roll_gain: the roll gain is in"},
      {R"({"laser": {"dwell_s": 1e12}})",
       "/laser/dwell_s: the dwell time (s, 0: off) is in [0, 60]"},
      {R"({"laser": {"dwell_radius_px": 1e300}})", "/laser/dwell_radius_px: the dwell radius"},
      {R"({"lost_after_s": 1e300})", "/lost_after_s: the lost time (s) is in [0.01, 3600]"},
      {R"({"max_position_m": 1e6})", "/max_position_m: the position limit (m) is in [0.01, 100]"},
      {R"({"cursor_margin_px": 0.5})", "/cursor_margin_px: the cursor margin (px) is in [1, "},
      {R"({"grab_radius_m": -1})", "/grab_radius_m: the grab radius (m) is in [0, 10], got -1"},
      {R"({"event_device": "Joystick"})",
       "/event_device: event_device is \"RightController\", \"LeftController\", "
       "\"GenericTracker\" or \"HeadMountedDisplay\", got \"Joystick\""},
      {R"({"event_device": 3})", "/event_device: "},
      {R"({"stereo": {"eye_separation_m": 0.5}})",
       "/stereo/eye_separation_m: the eye separation (m) is in [0, 0.2], got 0.5"},
      {R"({"stereo": {"mode": "quad"}})",
       "/stereo/mode: stereo mode is \"off\", \"crystal_eyes\", \"split_horizontal\", "
       "\"anaglyph\", \"interlaced\", \"left\" or \"right\", got \"quad\""},
      {R"({"stereo": {"mode": "anaglyph", "eyes": 2}})", "/stereo/eyes: unknown key \"eyes\""},
  };
  for (const auto& [text, expected] : refused) {
    const std::string e = interaction_error(text);
    EXPECT_NE(e.find(expected), std::string::npos) << text << " -> " << e;
    EXPECT_EQ(e.rfind("i.json:1:", 0), 0u) << e;
  }
  // The shipped values and the limits themselves are accepted.
  EXPECT_EQ(interaction_error(R"({"navigation": {"gain": 1000, "max_speed_mps": 0.5,)"
                              R"( "dead_zone_m": 0, "roll_gain": -100},)"
                              R"( "laser": {"dwell_s": 0, "dwell_radius_px": 12},)"
                              R"( "lost_after_s": 0.01, "grab_radius_m": 0.03})"),
            "");
  for (const char* device :
       {"RightController", "LeftController", "GenericTracker", "HeadMountedDisplay"}) {
    const std::string text = std::string(R"({"event_device": ")") + device + R"("})";
    EXPECT_EQ(interaction_error(text), "") << device;
  }
  for (const char* mode :
       {"off", "crystal_eyes", "split_horizontal", "anaglyph", "interlaced", "left", "right"}) {
    const std::string text =
        std::string(R"({"stereo": {"eye_separation_m": 0.2, "mode": ")") + mode + R"("}})";
    EXPECT_EQ(interaction_error(text), "") << mode;
  }
}

// A fresh directory under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            (std::string("vg_scene_") + info->test_suite_name() + "_" + info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name, std::ios::binary) << text;
    return path_ / name;
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

std::string load_error(const std::filesystem::path& path) {
  try {
    load_scene(path);
  } catch (const JsonFileError& e) {
    return e.what();
  }
  return "";
}

std::string objects_scene(std::size_t n) {
  std::ostringstream o;
  o << "{\"objects\": [";
  for (std::size_t i = 0; i < n; ++i) {
    o << (i ? ",\n" : "\n") << "{\"name\": \"o" << i << "\", \"shape\": \"cube\"}";
  }
  o << "]}";
  return o.str();
}

TEST(SceneLimits, ObjectCountIsBounded) {
  EXPECT_EQ(error_of(objects_scene(limits::kObjects)), "");
  const std::string e = error_of(objects_scene(limits::kObjects + 1));
  EXPECT_NE(e.find("t.json:1:"), std::string::npos) << e;
  EXPECT_NE(e.find("/objects: a scene has at most 1000 objects, this one 1001"), std::string::npos)
      << e;
}

TEST(SceneLimits, HugeNumbersAreRefusedWhereTheyAre) {
  const auto object = [](const std::string& keys) {
    return "{\"objects\": [\n{\"name\": \"a\", \"shape\": \"sphere\", " + keys + "}]}";
  };
  std::string e = error_of(object("\"position_m\": [0, 1e300, 0]"));
  EXPECT_NE(e.find("t.json:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("/objects/0/position_m/1: coordinates are within +-1000 m, got 1e+300"),
            std::string::npos)
      << e;
  e = error_of(object("\"radius_m\": 1e300"));
  EXPECT_NE(e.find("/objects/0/radius_m: a length in metres is in [1e-06, 1000], got 1e+300"),
            std::string::npos)
      << e;
  EXPECT_NE(error_of(object("\"radius_m\": 1e-300")).find("a length in metres"), std::string::npos);
  EXPECT_NE(error_of(object("\"height_m\": 5000")).find("/objects/0/height_m"), std::string::npos);
  EXPECT_NE(
      error_of(object("\"size_m\": [1, 1, 1e9]")).find("/objects/0/size_m/2: sizes are at most"),
      std::string::npos);
  EXPECT_NE(error_of(object("\"scale\": 1e300")).find("/objects/0/scale: a scale is in"),
            std::string::npos);
  EXPECT_NE(error_of(object("\"rotation_deg\": [0, 0, 1e300]")).find("angles are within +-360"),
            std::string::npos);
  EXPECT_NE(error_of("{\"objects\": [], \"camera\": {\"position_m\": [1e300, 0, 1]}}")
                .find("/camera/position_m/0: coordinates are within"),
            std::string::npos);
  EXPECT_NE(error_of("{\"objects\": [], \"lights\": [{\"position_m\": [0, 0, -1e300]}]}")
                .find("/lights/0/position_m/2"),
            std::string::npos);
  EXPECT_NE(error_of("{\"objects\": [], \"interaction\": {\"tracker_to_world\": {\"translation_m\":"
                     " [0, 0, 1e300]}}}")
                .find("/interaction/tracker_to_world/translation_m/2"),
            std::string::npos);
  // A number beyond double range is located too (nlohmann gives it no offset).
  e = error_of("{\"objects\": [\n{\"name\": \"a\", \"shape\": \"sphere\", \"radius_m\": 1e400}]}");
  EXPECT_NE(e.find("t.json:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("number overflow parsing '1e400'"), std::string::npos) << e;
  // The limits themselves are accepted.
  EXPECT_EQ(error_of(object("\"position_m\": [1000, -1000, 0], \"radius_m\": 1000, "
                            "\"rotation_deg\": [360, -360, 0], \"scale\": 1e6")),
            "");
}

TEST(SceneLimits, LabelsAndNamesAreBounded) {
  const auto labelled = [](const std::string& label) {
    return "{\"objects\": [{\"name\": \"b\", \"shape\": \"cube\", \"label\": \"" + label + "\"}]}";
  };
  EXPECT_EQ(error_of(labelled(std::string(64, 'x'))), "");
  // 64 two-byte characters are 64 characters.
  std::string accents;
  for (int i = 0; i < 64; ++i) accents += "\xc3\xa9";
  EXPECT_EQ(error_of(labelled(accents)), "");
  const std::string e = error_of(labelled(std::string(1 << 20, 'x')));
  EXPECT_NE(e.find("/objects/0/label: a label has 1048576 characters, at most 64 are allowed"),
            std::string::npos)
      << e.substr(0, 300);
  EXPECT_NE(error_of(labelled("a\\u001b[31mred")).find("contains a control character"),
            std::string::npos);
  EXPECT_NE(error_of("{\"objects\": [{\"name\": \"" + std::string(129, 'n') +
                     "\", \"shape\": \"cube\"}]}")
                .find("an object name has 129 bytes, at most 128"),
            std::string::npos);
}

TEST(SceneLimits, LightCountIsBounded) {
  std::string lights;
  for (int i = 0; i < 17; ++i) lights += std::string(i ? "," : "") + "{}";
  EXPECT_NE(error_of("{\"objects\": [], \"lights\": [" + lights + "]}")
                .find("/lights: a scene has at most 16 lights, this one 17"),
            std::string::npos);
}

TEST(SceneLimits, JsonFilesAreRegularAndBounded) {
  const TempDir dir;
  std::string e = load_error("/dev/zero");
  EXPECT_NE(e.find("/dev/zero:0:0: not a regular file"), std::string::npos) << e;
  std::ofstream(dir.path() / "big.json", std::ios::binary)
      << "{\"objects\": []}" << std::string(limits::kJsonFileBytes, ' ');
  e = load_error(dir.path() / "big.json");
  EXPECT_NE(e.find("big.json:0:0: file is 16777231 bytes, more than the 16 MiB"), std::string::npos)
      << e;
}

TEST(SceneLimits, MeshFilesAreBounded) {
  const TempDir dir;
  {
    std::ofstream big(dir.path() / "big.stl", std::ios::binary);
    big.seekp(static_cast<std::streamoff>(limits::kMeshFileBytes));
    big.put('\0');  // a sparse file one byte over the limit
  }
  std::string e = load_error(
      dir.write("s.json", "{\"objects\": [\n{\"name\": \"m\", \"mesh\": \"big.stl\"}]}"));
  EXPECT_NE(e.find("s.json:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("more than the 256 MiB a mesh may have"), std::string::npos) << e;
  // Five objects reading one 255 MiB mesh each add up to more than 1 GiB.
  std::filesystem::resize_file(dir.path() / "big.stl", limits::kMeshFileBytes - (1 << 20));
  std::string objects;
  for (int i = 0; i < 5; ++i) {
    objects += std::string(i ? ",\n" : "\n") + "{\"name\": \"m" + std::to_string(i) +
               "\", \"mesh\": \"big.stl\"}";
  }
  e = load_error(dir.write("five.json", "{\"objects\": [" + objects + "]}"));
  EXPECT_NE(e.find("five.json:6:"), std::string::npos) << e;
  EXPECT_NE(e.find("/objects/4/mesh: the scene's meshes"), std::string::npos) << e;
}

}  // namespace
}  // namespace vg::scene

namespace vg::scene {
namespace {

// The laser's screen region of the viewport (docs/vtk.md, "The screen region").
TEST(SceneLoader, LaserRegionIsAPartOfTheViewport) {
  const JsonFile f = JsonFile::parse(R"({"laser": {"region": [0.1, 0.2, 0.9, 0.8]}})", "i.json");
  const Interaction in = parse_interaction(JsonValue(f));
  EXPECT_EQ(in.laser.region, (std::array<double, 4>{0.1, 0.2, 0.9, 0.8}));
  const JsonFile plain = JsonFile::parse("{}", "i.json");
  EXPECT_EQ(parse_interaction(JsonValue(plain)).laser.region,
            (std::array<double, 4>{0.0, 0.0, 1.0, 1.0}));
  EXPECT_NE(interaction_error(R"({"laser": {"region": [0.5, 0, 0.4, 1]}})")
                .find("i.json:1:22: /laser/region: the laser's region needs x0 < x1"),
            std::string::npos)
      << interaction_error(R"({"laser": {"region": [0.5, 0, 0.4, 1]}})");
  EXPECT_NE(interaction_error(R"({"laser": {"region": [0, 0, 1.5, 1]}})")
                .find("/laser/region: the laser's region is [x0, y0, x1, y1] of the viewport"),
            std::string::npos);
  EXPECT_NE(interaction_error(R"({"laser": {"region": [0, 0, 1]}})").find("/laser/region"),
            std::string::npos);
}

}  // namespace
}  // namespace vg::scene
