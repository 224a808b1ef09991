#include "vg/scene/scene_loader.hpp"

#include <filesystem>
#include <fstream>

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

}  // namespace
}  // namespace vg::scene
