#include "vg/scene/json_file.hpp"

#include <gtest/gtest.h>

namespace vg::scene {
namespace {

TEST(LineColumn, CountsLinesAndColumnsFromOne) {
  const std::string text = "ab\ncd\n\nxyz";
  EXPECT_EQ(line_column(text, 0), std::make_pair(1, 1));
  EXPECT_EQ(line_column(text, 1), std::make_pair(1, 2));
  EXPECT_EQ(line_column(text, 3), std::make_pair(2, 1));
  EXPECT_EQ(line_column(text, 7), std::make_pair(4, 1));
  EXPECT_EQ(line_column(text, 9), std::make_pair(4, 3));
}

TEST(JsonFile, MalformedJsonReportsFileLineAndColumn) {
  const std::string text = "{\n  \"a\": 1,\n  \"b\": [1, 2,, 3]\n}\n";
  try {
    JsonFile::parse(text, "broken.json");
    FAIL() << "expected a JsonFileError";
  } catch (const JsonFileError& e) {
    EXPECT_EQ(e.file(), "broken.json");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 14);
    EXPECT_NE(std::string(e.what()).find("broken.json:3:14: malformed JSON"), std::string::npos)
        << e.what();
  }
}

TEST(JsonFile, TruncatedFileReportsTheEnd) {
  try {
    JsonFile::parse("{\"a\": [1,\n2", "cut.json");
    FAIL();
  } catch (const JsonFileError& e) {
    EXPECT_EQ(e.line(), 2);
  }
}

TEST(JsonFile, MissingFileIsAnError) {
  EXPECT_THROW(JsonFile::load("/nonexistent/scene.json"), JsonFileError);
}

TEST(LocatePointer, FindsNestedValues) {
  const std::string text = "{\"x\": {\"k\": \"s,}\", \"y\": [10, {\"z\": 3}]}}";
  const auto at = [&](const char* p) {
    return locate_pointer(text, nlohmann::json::json_pointer(p));
  };
  EXPECT_EQ(text.substr(at("/x/y"), 3), "[10");
  EXPECT_EQ(text.substr(at("/x/y/1/z"), 1), "3");
  EXPECT_EQ(text.substr(at("/x/k"), 4), "\"s,}");
  // A missing key resolves to its deepest existing parent.
  EXPECT_EQ(text.substr(at("/x/nope"), 1), "{");
}

TEST(JsonValue, TypeErrorsNameThePathAndLine) {
  const JsonFile f =
      JsonFile::parse("{\n \"objects\": [\n  {\"radius\": \"big\"}\n ]\n}", "s.json");
  const JsonValue root(f);
  try {
    root["objects"].at(0)["radius"].number();
    FAIL();
  } catch (const JsonFileError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("/objects/0/radius: expected a number, got string"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(root["missing"], JsonFileError);
  EXPECT_THROW(root["objects"].numbers<3>(), JsonFileError);
  EXPECT_THROW(root.allow_only({"other"}), JsonFileError);
}

}  // namespace
}  // namespace vg::scene
