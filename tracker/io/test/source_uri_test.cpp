#include "vg/io/source_uri.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "temp_dir.hpp"
#include "vg/io/source_error.hpp"

namespace vg::io {
namespace {

std::string error_of(std::string_view uri) {
  try {
    parse_source_uri(uri);
  } catch (const SourceError& e) {
    return e.what();
  }
  return "";
}

TEST(SourceUri, V4l2) {
  const SourceSpec s = parse_source_uri("v4l2:/dev/video2");
  EXPECT_EQ(s.scheme, "v4l2");
  EXPECT_EQ(s.target, "/dev/video2");
  EXPECT_EQ(s.uri, "v4l2:/dev/video2");
}

TEST(SourceUri, SyntheticWithParameters) {
  const SourceSpec s = parse_source_uri("synthetic:spots?n=3&seed=7&fps=0");
  EXPECT_EQ(s.scheme, "synthetic");
  EXPECT_EQ(s.target, "spots");
  ASSERT_EQ(s.params.size(), 3u);
  EXPECT_EQ(s.params.at("n"), "3");
  EXPECT_EQ(s.params.at("seed"), "7");
  EXPECT_EQ(s.params.at("fps"), "0");
}

TEST(SourceUri, ImageSequencePatternAndVideoPath) {
  EXPECT_EQ(parse_source_uri("dir/%05d.png").scheme, "images");
  EXPECT_EQ(parse_source_uri("dir/%05d.png").target, "dir/%05d.png");
  EXPECT_EQ(parse_source_uri("frames/img%d.jpg").scheme, "images");
  EXPECT_EQ(parse_source_uri("clips/run1.avi").scheme, "file");
  EXPECT_EQ(parse_source_uri("100%%.avi").scheme, "file");  // "%%" is a literal percent
  EXPECT_EQ(parse_source_uri("/abs/path/video.mp4").target, "/abs/path/video.mp4");
  EXPECT_EQ(parse_source_uri("file:odd%d.avi").scheme, "file");
  EXPECT_EQ(parse_source_uri("images:seq/%03d.png").scheme, "images");
}

TEST(SourceUri, UnknownSchemeIsAClearError) {
  const std::string e = error_of("rtsp://camera/stream");
  EXPECT_NE(e.find("unknown source scheme 'rtsp'"), std::string::npos) << e;
  EXPECT_NE(e.find("v4l2"), std::string::npos) << e;  // lists the known ones
  EXPECT_NE(error_of("vl42:/dev/video0").find("unknown source scheme"), std::string::npos);
}

TEST(SourceUri, AnExistingFileWithAColonIsAFile) {
  test::TempDir dir;
  const std::string path = dir.file("take:1.avi");
  std::ofstream(path) << "x";
  // Relative names with a colon: "take:1.avi" looks like scheme "take".
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir.path());
  const SourceSpec s = parse_source_uri("take:1.avi");
  std::filesystem::current_path(cwd);
  EXPECT_EQ(s.scheme, "file");
  EXPECT_EQ(s.target, "take:1.avi");
}

TEST(SourceUri, EmptyOrIncompleteIsAnError) {
  EXPECT_NE(error_of("").find("empty source"), std::string::npos);
  EXPECT_NE(error_of("v4l2:").find("nothing after"), std::string::npos);
  EXPECT_NE(error_of("synthetic:spots?n").find("not key=value"), std::string::npos);
}

TEST(SourceUri, ExtraSchemesCanBeDeclared) {
  const SourceSpec s = parse_source_uri("gige:cam0", {"gige"});
  EXPECT_EQ(s.scheme, "gige");
  EXPECT_EQ(s.target, "cam0");
}

}  // namespace
}  // namespace vg::io
