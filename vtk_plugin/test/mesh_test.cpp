// Mesh files that lie (point ids out of range, truncated bodies, absurd counts) are refused with
// an error naming the file, before VTK's readers or mappers see the lie; nothing is printed.
// Each file is written by the test into its own temporary directory.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkRenderer.h>

#include "vg/scene/scene.hpp"
#include "vg/vtk/vgSceneView.h"

namespace {

class MeshFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() / (std::string("vg_mesh_") + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path Write(const std::string& name, const std::string& bytes) {
    std::ofstream(dir_ / name, std::ios::binary) << bytes;
    return dir_ / name;
  }

  // Builds a one-object scene on the mesh; returns the error ("" when it loads) and asserts
  // that nothing reached stderr (VTK's messages are the error, not printed).
  std::string Load(const std::filesystem::path& mesh) {
    vg::scene::Scene scene;
    vg::scene::Object o;
    o.name = "m";
    o.shape = vg::scene::Shape::Mesh;
    o.mesh = mesh;
    scene.objects.push_back(o);
    vtkNew<vtkRenderer> renderer;
    vtkNew<vgSceneView> view;
    std::string error;
    ::testing::internal::CaptureStderr();
    try {
      view->Build(scene, renderer);
    } catch (const vg::vtk::SceneError& e) {
      error = e.what();
    }
    const std::string printed = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(printed.substr(0, 500), "") << "printed " << printed.size() << " bytes";
    return error;
  }

  std::filesystem::path dir_;
};

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST_F(MeshFiles, ObjIndicesOutOfRangeAreRefused) {
  struct Case {
    const char* face;
    const char* message;
  };
  for (const Case c :
       {Case{"f 1 2 100000000", "refers to point 99999999, the mesh has 3 points"},
        Case{"f 1 2 4", "refers to point 3, the mesh has 3 points"},
        Case{"f 1 2 0", "refers to point -1"}, Case{"f 1 2 -5", "refers to point -2"},
        Case{"f 1 2 3000000000", "the mesh has 3 points"}}) {
    const auto path = Write("bad.obj", kTriangle + c.face + "\n");
    const std::string e = Load(path);
    EXPECT_HAS(e, "object \"m\": " + path.string() + ": polygons: cell 0 " + "");
    EXPECT_HAS(e, c.message);
  }
  // OBJ's relative indices (-1 is the last vertex) are valid.
  EXPECT_EQ(Load(Write("relative.obj", kTriangle + "f -3 -2 -1\n")), "");
}

std::string PlyHeader(const char* format, std::uint64_t vertices, std::uint64_t faces) {
  return std::string("ply\nformat ") + format + " 1.0\nelement vertex " + std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
         std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n";
}

TEST_F(MeshFiles, PlyAsciiLiesAreRefusedWithTheLine) {
  const std::string header = PlyHeader("ascii", 3, 1);
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_EQ(Load(Write("good.ply", header + vertices + "3 0 1 2\n")), "");
  std::string e = Load(Write("oob.ply", header + vertices + "3 0 1 99999999\n"));
  EXPECT_HAS(e, "oob.ply: line 13: a face refers to vertex 99999999, the file has 3 vertices");
  e = Load(Write("neg.ply", header + vertices + "3 0 -7 1\n"));
  EXPECT_HAS(e, "neg.ply: line 13: a face refers to vertex -7");
  // Truncated: fewer bytes than the counts need, or enough bytes but a missing line.
  e = Load(Write("short.ply", header + "0 0 0\n1 0 0\n"));
  EXPECT_HAS(e, "short.ply: body: the header's element counts need at least 20 bytes");
  e = Load(Write("cut.ply", header + "0 0 0 1 0 0 0 1 0 3 0 1 2\n"));
  EXPECT_HAS(e, "cut.ply: line 10: 13 values where a \"vertex\" element has 3");
  e = Load(Write("lines.ply", header + vertices + "3 0 1\n"));
  EXPECT_HAS(e, "lines.ply: line 13: too few values for a \"face\" element");
  e = Load(Write("word.ply", header + "0 0 x\n1 0 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_HAS(e, "word.ply: line 10: \"x\" is not a number");
  e = Load(Write("list.ply", header + vertices + "200 0 1 2\n"));
  EXPECT_HAS(e, "list.ply: line 13: too few values");
}

TEST_F(MeshFiles, PlyHeaderClaimingTwoBillionVerticesIsRefusedAtOnce) {
  std::string e = Load(Write("huge.ply", PlyHeader("ascii", 2000000000, 1) + "0 0 0\n"));
  EXPECT_HAS(e,
             "huge.ply: line 3: the header claims 2000000000 vertex elements, at most "
             "10000000 are allowed");
  // Within the count limit, but the file is far shorter than the counts need.
  e = Load(Write("long.ply", PlyHeader("binary_little_endian", 9000000, 1) + "abc"));
  EXPECT_HAS(e,
             "long.ply: body: the header's element counts need at least 108000001 bytes, "
             "the file has 3 after the header");
  e = Load(Write("format.ply", "ply\nformat ascii 2.0\nend_header\n"));
  EXPECT_HAS(e, "format.ply: line 2: the format line is");
  e = Load(Write("type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty half x\n"));
  EXPECT_HAS(e, "type.ply: line 4: unknown PLY type \"half\"");
  e = Load(Write("noend.ply", "ply\nformat ascii 1.0\nelement vertex 1\n"));
  EXPECT_HAS(e, "noend.ply: line 4: the file ends before end_header");
}

std::string Bytes(const void* data, std::size_t n) {
  return std::string(static_cast<const char*>(data), n);
}

std::string BinaryTriangle(bool big_endian, std::int32_t third) {
  const auto put = [&](auto v) {
    std::string b = Bytes(&v, sizeof v);
    if (big_endian) b = std::string(b.rbegin(), b.rend());
    return b;
  };
  std::string body;
  for (const float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) body += put(x);
  body += static_cast<char>(3);
  for (const std::int32_t i : {0, 1, third}) body += put(i);
  return body;
}

TEST_F(MeshFiles, PlyBinaryLiesAreRefusedWithTheByte) {
  const std::string le = PlyHeader("binary_little_endian", 3, 1);
  const std::string be = PlyHeader("binary_big_endian", 3, 1);
  EXPECT_EQ(Load(Write("le.ply", le + BinaryTriangle(false, 2))), "");
  EXPECT_EQ(Load(Write("be.ply", be + BinaryTriangle(true, 2))), "");
  std::string e = Load(Write("oob.ply", le + BinaryTriangle(false, 99999999)));
  EXPECT_HAS(e, "oob.ply: byte ");
  EXPECT_HAS(e, "a face refers to vertex 99999999, the file has 3 vertices");
  e = Load(Write("neg.ply", be + BinaryTriangle(true, -3)));
  EXPECT_HAS(e, "a face refers to vertex -3");
  // The munmap_chunk() abort of VTK's reader: a body cut short.
  const std::string full = BinaryTriangle(false, 2);
  e = Load(Write("cut.ply", le + full.substr(0, 20)));
  EXPECT_HAS(e,
             "cut.ply: body: the header's element counts need at least 37 bytes, the file "
             "has 20");
  // Enough bytes for the minimum, but the face list is longer than what is left.
  e = Load(
      Write("list.ply", le + full.substr(0, 36) + static_cast<char>(200) + std::string(4, '\0')));
  EXPECT_HAS(e, "list.ply: byte ");
  EXPECT_HAS(e, "the file ends in \"face\" element 0 of 1");
}

std::string Vtp(const std::string& points, const std::string& connectivity,
                const std::string& offsets) {
  return "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "<PolyData><Piece NumberOfPoints=\"" +
         points +
         "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"1\">\n"
         "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">"
         "0 0 0 1 0 0 0 1 0</DataArray></Points>\n"
         "<Polys><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">" +
         connectivity +
         "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">" + offsets +
         "</DataArray></Polys>\n</Piece></PolyData></VTKFile>\n";
}

TEST_F(MeshFiles, VtpIdsOutOfRangeAreRefused) {
  EXPECT_EQ(Load(Write("good.vtp", Vtp("3", "0 1 2", "3"))), "");
  std::string e = Load(Write("oob.vtp", Vtp("3", "0 1 7", "3")));
  EXPECT_HAS(e, "oob.vtp: polygons: cell 0 refers to point 7, the mesh has 3 points");
  e = Load(Write("neg.vtp", Vtp("3", "0 -1 2", "3")));
  EXPECT_HAS(e, "neg.vtp: polygons: cell 0 refers to point -1");
  // VTK's own errors become the message, without VTK's source location.
  e = Load(Write("offsets.vtp", Vtp("3", "0 1 2", "300")));
  EXPECT_HAS(e, "offsets.vtp: mesh file does not parse: Cannot read cell connectivity");
  EXPECT_EQ(e.find("ERROR: In "), std::string::npos) << e;
  e = Load(Write("points.vtp", Vtp("2000000000", "0 1 2", "3")));
  EXPECT_HAS(e, "points.vtp: mesh file does not parse: Cannot read points array");
}

TEST_F(MeshFiles, NonFiniteAndHugeCoordinatesAreRefused) {
  std::string e =
      Load(Write("nan.ply", PlyHeader("ascii", 3, 1) + "0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_HAS(e, "nan.ply: mesh: point 1 has the coordinate nan");
  e = Load(Write("far.obj", "v 0 0 0\nv 1e30 0 0\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_HAS(e, "far.obj: mesh: point 1 has the coordinate 1e+30");
}

TEST_F(MeshFiles, StlWithALyingTriangleCountIsRefused) {
  std::string stl(80, '\0');
  const std::uint32_t count = 2000000000;
  stl += Bytes(&count, sizeof count) + std::string(50, '\0');
  const std::string e = Load(Write("count.stl", stl));
  EXPECT_HAS(e, "count.stl: mesh file does not parse");
}

TEST_F(MeshFiles, VtkOutputIsRestoredAfterAMeshIsRead) {
  vtkOutputWindow* window = vtkOutputWindow::GetInstance();
  const auto cutoff = vtkLogger::GetCurrentVerbosityCutoff();
  EXPECT_NE(Load(Write("offsets.vtp", Vtp("3", "0 1 2", "300"))), "");
  EXPECT_EQ(Load(Write("good.vtp", Vtp("3", "0 1 2", "3"))), "");
  EXPECT_EQ(vtkOutputWindow::GetInstance(), window);
  EXPECT_EQ(vtkLogger::GetCurrentVerbosityCutoff(), cutoff);
}

}  // namespace
