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

// Texture coordinate and normal references VTK 9.1's OBJ reader follows unchecked (SIGSEGV in
// vtkOBJReader::RequestData): refused with the line before VTK reads the file.
TEST_F(MeshFiles, ObjTextureAndNormalReferencesMustExist) {
  const std::string uv = kTriangle + "vt 0 0\nvn 0 0 1\n";
  EXPECT_EQ(Load(Write("uv.obj", uv + "f 1/1/1 2/1/1 3/-1/-1\n")), "");
  EXPECT_EQ(Load(Write("normal.obj", uv + "f 1//1 2//1 3//1\n")), "");
  std::string e = Load(Write("vt.obj", "f 1/5\n"));
  EXPECT_HAS(e, "vt.obj: line 1: a reference to texture coordinate 5, 0 defined before it");
  e = Load(Write("slash.obj", kTriangle + "f 1/ 2/ 3/\n"));
  EXPECT_HAS(e, "slash.obj: line 4: \"1/\" is not a vertex reference");
  e = Load(Write("vn.obj", uv + "f 1//2 2//1 3//1\n"));
  EXPECT_HAS(e, "vn.obj: line 6: a reference to normal 2, 1 defined before it");
  e = Load(Write("rel.obj", uv + "f 1/-2 2/1 3/1\n"));
  EXPECT_HAS(e, "rel.obj: line 6: a reference to texture coordinate -2, 1 defined before it");
  e = Load(Write("word.obj", uv + "f 1/a 2/1 3/1\n"));
  EXPECT_HAS(e, "word.obj: line 6: \"a\" is not a texture coordinate index");
  // Found by vg_mesh_fuzz: VTK's reader splits words at any isspace byte, \v and \f too.
  e = Load(Write("vtab.obj", "f\v\v\v\v\v 1/5"));
  EXPECT_HAS(e, "vtab.obj: line 1: a reference to texture coordinate 5, 0 defined before it");
  e = Load(Write("ff.obj", kTriangle + "f\f1/2 2/1 3/1\n"));
  EXPECT_HAS(e, "ff.obj: line 4: a reference to texture coordinate 2, 0 defined before it");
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

// Headers VTK 9.1's PLY reader crashes on (SIGSEGV in vtkPLY::find_element, ascii_get_element or
// vtkPLYReader::RequestData): each is refused before VTK reads it.
TEST_F(MeshFiles, PlyHeadersVtkCannotReadAreRefused) {
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  std::string e = Load(Write("novertex.ply",
                             "ply\nformat ascii 1.0\nelement foo 1\nproperty float x\n"
                             "end_header\n1\n"));
  EXPECT_HAS(e, "novertex.ply: header: no \"vertex\" element");
  e = Load(Write("noz.ply",
                 "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                 "end_header\n1 2\n"));
  EXPECT_HAS(e, "noz.ply: header: the \"vertex\" element has no property z");
  e = Load(Write("scalarface.ply", "ply\nformat ascii 1.0\nelement vertex 3\n" + xyz +
                                       "element face 1\nproperty int vertex_indices\nend_header\n"
                                       "0 0 0\n1 0 0\n0 1 0\n2\n"));
  EXPECT_HAS(e, "scalarface.ply: header: the \"face\" property \"vertex_indices\" must be a list");
  // Found by vg_mesh_fuzz: a face element whose only line is an obj_info (a comment).
  e = Load(Write("noindices.ply", "ply\nformat ascii 1.0\nelement vertex 3\n" + xyz +
                                      "element face 1\nobj_info list uchar int vertex_indices\n"
                                      "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_HAS(e, "noindices.ply: header: the \"face\" element has no vertex_indices");
  e = Load(Write("twice.ply", "ply\nformat ascii 1.0\nelement vertex 1\n" + xyz +
                                  "property list uchar int z\nend_header\n1 2 3 0\n"));
  EXPECT_HAS(e, "twice.ply: header: the \"vertex\" element has two properties \"z\"");
  e = Load(Write("listx.ply",
                 "ply\nformat ascii 1.0\nelement vertex 1\n"
                 "property list uchar float x\nproperty float y\nproperty float z\n"
                 "end_header\n1 0 2 3\n"));
  EXPECT_HAS(e, "listx.ply: header: the \"vertex\" property \"x\" must be a single value");
  e = Load(Write("two.ply", "ply\nformat ascii 1.0\nelement vertex 1\n" + xyz +
                                "element vertex 1\n" + xyz + "end_header\n0 0 0\n0 0 0\n"));
  EXPECT_HAS(e, "two.ply: header: two \"vertex\" elements");
  // VTK reads header words as C strings: "face\0x" is "face" to it.
  e = Load(Write("nul.ply", "ply\nformat ascii 1.0\nelement vertex 1\n" + xyz +
                                std::string("element face\0x 0\n", 17) + "end_header\n0 0 0\n"));
  EXPECT_HAS(e, "nul.ply: line 7: a header line with a byte that is not printable ASCII");
  // Found by vg_mesh_fuzz: VTK's reader does not skip an element it does not know, so one before
  // the vertices is read as vertices, and the faces after them from the wrong place (a SEGV
  // in vtkPLYReader::RequestData). After the vertex and face data such an element is harmless.
  const std::string triangle = "element face 1\nproperty list uchar int vertex_indices\n";
  e = Load(Write("before.ply", "ply\nformat ascii 1.0\nelement extra 2\n" + xyz +
                                   "element vertex 3\n" + xyz + triangle +
                                   "end_header\n9 9 9\n9 9 9\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_HAS(e, "before.ply: header: the \"extra\" element comes before the vertex or face data");
  // Found by vg_mesh_fuzz: an element without properties (its only line a comment), even with a
  // count of 0, makes vtkPLY::ply_close free what it never allocated (SEGV).
  e = Load(Write("bare.ply", "ply\nformat ascii 1.0\nelement vertex 3\n" + xyz + triangle +
                                 "element extra 0\nobj_info list uchar int vertex_indices\n" +
                                 "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_HAS(e, "bare.ply: header: the \"extra\" element has no properties");
  EXPECT_EQ(
      Load(Write("after.ply", "ply\nformat ascii 1.0\nelement vertex 3\n" + xyz + triangle +
                                  "element extra 2\n" + xyz +
                                  "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n9 9 9\n9 9 9\n")),
      "");
  EXPECT_EQ(Load(Write("empty.ply", "ply\nformat ascii 1.0\nelement extra 0\n" + xyz +
                                        "element vertex 3\n" + xyz + triangle +
                                        "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")),
            "");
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

// VTK's STL reader allocates for the count a binary header claims: 167 million triangles in a
// 134-byte file took 6 GB. The count must fit the file and the cell limit.
TEST_F(MeshFiles, StlWithALyingTriangleCountIsRefused) {
  const auto binary = [](std::uint32_t count, std::size_t triangles) {
    std::string stl(80, '\0');
    return stl + Bytes(&count, sizeof count) + std::string(50 * triangles, '\0');
  };
  std::string e = Load(Write("count.stl", binary(2000000000, 1)));
  EXPECT_HAS(e, "count.stl: the binary STL header claims 2000000000 triangles, the file holds 1");
  e = Load(Write("large.stl", binary(167772160, 1)));
  EXPECT_HAS(e, "large.stl: the binary STL header claims 167772160 triangles, the file holds 1");
  e = Load(Write("cut.stl", std::string(80, '\0') + "ab"));
  EXPECT_HAS(e, "cut.stl: a binary STL file shorter than its 84-byte header");
  // A binary STL whose count fits loads; so does an ASCII one (its bytes 80..83 are text).
  std::string one = binary(1, 0);
  const float triangle[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
  one += Bytes(triangle, sizeof triangle) + std::string(2, '\0');
  EXPECT_EQ(Load(Write("one.stl", one)), "");
  std::string ascii = "solid t\n";
  for (int i = 0; i < 3; ++i) {
    ascii +=
        " facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
        "   vertex 0 1 0\n  endloop\n endfacet\n";
  }
  EXPECT_EQ(Load(Write("ascii.stl", ascii + "endsolid t\n")), "");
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
