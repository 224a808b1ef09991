#include "vgMeshCheck.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <vector>

#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "vg/scene/limits.hpp"
#include "vg/vtk/vgSceneView.h"

namespace vg::vtk {

namespace {

namespace limits = vg::scene::limits;

constexpr std::size_t kMaxHeaderLines = 1000;
constexpr std::size_t kMaxHeaderLine = 1000;
// VTK's PLY reader reads an ASCII line in 4096-byte pieces: a longer line would be split.
constexpr std::size_t kMaxAsciiLine = 4000;
constexpr std::size_t kMaxProperties = 64;

[[noreturn]] void Fail(const std::string& file, const std::string& where, const std::string& what) {
  throw SceneError(file + ": " + where + ": " + what);
}

std::string LineAt(std::size_t n) { return "line " + std::to_string(n); }

struct PlyType {
  int bytes{0};
  bool is_float{false};
  bool is_signed{false};
};

std::optional<PlyType> TypeOf(const std::string& name) {
  static const std::map<std::string, PlyType> types = {
      {"char", {1, false, true}},    {"int8", {1, false, true}},    {"uchar", {1, false, false}},
      {"uint8", {1, false, false}},  {"short", {2, false, true}},   {"int16", {2, false, true}},
      {"ushort", {2, false, false}}, {"uint16", {2, false, false}}, {"int", {4, false, true}},
      {"int32", {4, false, true}},   {"uint", {4, false, false}},   {"uint32", {4, false, false}},
      {"float", {4, true, true}},    {"float32", {4, true, true}},  {"double", {8, true, true}},
      {"float64", {8, true, true}}};
  const auto it = types.find(name);
  if (it == types.end()) return std::nullopt;
  return it->second;
}

struct PlyProperty {
  std::string name;
  PlyType type;
  bool list{false};
  PlyType count;
  bool indices{false};  // a face's vertex_indices: values are vertex ids
};

struct PlyElement {
  std::string name;
  std::uint64_t count{0};
  std::vector<PlyProperty> props;
};

enum class PlyFormat { Ascii, LittleEndian, BigEndian };

struct PlyHeader {
  PlyFormat format{PlyFormat::Ascii};
  std::vector<PlyElement> elements;
  std::size_t lines{0};
  std::uint64_t body_offset{0};
  std::uint64_t vertices{0};
};

enum class LineRead { Ok, End, TooLong };

// One line without its '\n'; at most `max` characters.
LineRead ReadLine(std::streambuf& in, std::string& line, std::size_t max) {
  line.clear();
  for (;;) {
    const int c = in.sbumpc();
    if (c == std::char_traits<char>::eof()) return line.empty() ? LineRead::End : LineRead::Ok;
    if (c == '\n') return LineRead::Ok;
    if (line.size() >= max) return LineRead::TooLong;
    line.push_back(static_cast<char>(c));
  }
}

// A PLY header's words (its other control bytes are refused before); `vertical_space` also
// splits at \v and \f, as VTK's OBJ reader does (isspace).
std::vector<std::string> Words(const std::string& line, bool vertical_space = false) {
  std::vector<std::string> out;
  std::size_t i = 0;
  const auto space = [&](char c) {
    return c == ' ' || c == '\t' || c == '\r' || (vertical_space && (c == '\v' || c == '\f'));
  };
  while (i < line.size()) {
    while (i < line.size() && space(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !space(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

std::optional<std::uint64_t> ParseCount(const std::string& s) {
  if (s.empty() || s.size() > 12 ||
      !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return std::nullopt;
  }
  return std::stoull(s);
}

PlyProperty ParseProperty(const std::vector<std::string>& w, const PlyElement& element,
                          const std::string& file, const std::string& where) {
  PlyProperty p;
  const bool list = w.size() > 1 && w[1] == "list";
  if (w.size() != (list ? 5u : 3u)) {
    Fail(file, where, "a property is \"property TYPE NAME\" or \"property list COUNT TYPE NAME\"");
  }
  const auto type = TypeOf(w[list ? 3 : 1]);
  if (!type) Fail(file, where, "unknown PLY type \"" + w[list ? 3 : 1] + "\"");
  p.name = w.back();
  p.type = *type;
  p.list = list;
  if (list) {
    const auto count = TypeOf(w[2]);
    if (!count || count->is_float) Fail(file, where, "a list's count type is an integer type");
    p.count = *count;
    p.indices = element.name == "face" && (p.name == "vertex_indices" || p.name == "vertex_index");
    if (p.indices && p.type.is_float) Fail(file, where, "vertex indices are of an integer type");
  }
  return p;
}

void ParseElement(const std::vector<std::string>& w, PlyHeader& h, const std::string& file,
                  const std::string& where) {
  if (w.size() != 3) Fail(file, where, "an element is \"element NAME COUNT\"");
  const auto count = ParseCount(w[2]);
  const bool vertex = w[1] == "vertex";
  const std::uint64_t max = vertex ? limits::kMeshPoints : limits::kMeshCells;
  if (!count) Fail(file, where, "the element count \"" + w[2] + "\" is not a whole number");
  if (*count > max) {
    Fail(file, where,
         "the header claims " + w[2] + " " + w[1] + " elements, at most " + std::to_string(max) +
             " are allowed");
  }
  h.elements.push_back(PlyElement{w[1], *count, {}});
  if (vertex) h.vertices = *count;
}

// Returns true at end_header.
bool ParseHeaderLine(const std::vector<std::string>& w, PlyHeader& h, bool& has_format,
                     const std::string& file, const std::string& where) {
  if (w.empty()) Fail(file, where, "an empty line in the header");
  const std::string& key = w[0];
  if (key == "comment" || key == "obj_info") return false;
  if (key == "end_header") return true;
  if (key == "format") {
    if (w.size() != 3 || w[2] != "1.0") Fail(file, where, "the format line is \"format KIND 1.0\"");
    if (w[1] == "ascii") {
      h.format = PlyFormat::Ascii;
    } else if (w[1] == "binary_little_endian") {
      h.format = PlyFormat::LittleEndian;
    } else if (w[1] == "binary_big_endian") {
      h.format = PlyFormat::BigEndian;
    } else {
      Fail(file, where, "unknown PLY format \"" + w[1] + "\"");
    }
    has_format = true;
  } else if (key == "element") {
    ParseElement(w, h, file, where);
  } else if (key == "property") {
    if (h.elements.empty()) Fail(file, where, "a property before any element");
    PlyElement& e = h.elements.back();
    if (e.props.size() >= kMaxProperties) Fail(file, where, "more than 64 properties");
    e.props.push_back(ParseProperty(w, e, file, where));
  } else {
    Fail(file, where, "unknown header line \"" + key + "\"");
  }
  return false;
}

// VTK's PLY reader reads the "vertex" and "face" elements by property name and trusts their
// shape: it crashes on a header without a vertex element (or without x, y, z), on a face
// element without vertex_indices (vertex_index), on a property it
// reads as a list given as a value or the other way round, and on a repeated property name.
// The properties it reads as lists are a face's vertex_indices, vertex_index and texcoord.
void CheckElementShape(const PlyElement& e, const std::string& file) {
  std::set<std::string> names;
  for (const auto& p : e.props) {
    if (!names.insert(p.name).second) {
      Fail(file, "header", "the \"" + e.name + "\" element has two properties \"" + p.name + "\"");
    }
    const bool list = e.name == "face" && (p.name == "vertex_indices" || p.name == "vertex_index" ||
                                           p.name == "texcoord");
    if (p.list != list) {
      Fail(file, "header",
           "the \"" + e.name + "\" property \"" + p.name + "\" must be " +
               (list ? "a list" : "a single value"));
    }
  }
}

// VTK's reader reads the vertex and face elements where it stands in the body and does not
// skip any other element: one before them (with a count) would be read as vertices or faces.
void CheckNoElementBeforeVtksData(const PlyHeader& h, const std::string& file) {
  const auto is_data = [](const PlyElement& e) { return e.name == "vertex" || e.name == "face"; };
  const auto last_data = std::find_if(h.elements.rbegin(), h.elements.rend(), is_data);
  for (const auto& e : h.elements) {
    // VTK's reader frees memory it never allocated when it closes such a file (count 0 too);
    // a vertex or face element without its properties is named below.
    if (e.props.empty() && !is_data(e))
      Fail(file, "header", "the \"" + e.name + "\" element has no properties");
  }
  for (auto e = h.elements.begin(); e != last_data.base(); ++e) {
    if (is_data(*e) || e->count == 0) continue;
    Fail(file, "header",
         "the \"" + e->name + "\" element comes before the vertex or face data, which VTK's " +
             "reader would then misread (an element it does not know goes after them)");
  }
}

void CheckVtkElements(const PlyHeader& h, const std::string& file) {
  std::set<std::string> seen;
  CheckNoElementBeforeVtksData(h, file);
  for (const auto& e : h.elements) {
    if (e.name != "vertex" && e.name != "face") continue;
    // The reader takes the first of each, the checks here count the last.
    if (!seen.insert(e.name).second) Fail(file, "header", "two \"" + e.name + "\" elements");
    CheckElementShape(e, file);
    if (e.name == "face" && std::none_of(e.props.begin(), e.props.end(),
                                         [](const PlyProperty& p) { return p.indices; }))
      Fail(file, "header", "the \"face\" element has no vertex_indices (or vertex_index) list");
    if (e.name != "vertex") continue;
    for (const char* axis : {"x", "y", "z"}) {
      if (std::none_of(e.props.begin(), e.props.end(),
                       [&](const PlyProperty& p) { return p.name == axis; }))
        Fail(file, "header", std::string("the \"vertex\" element has no property ") + axis);
    }
  }
  if (!seen.count("vertex")) Fail(file, "header", "no \"vertex\" element");
}

PlyHeader ReadHeader(std::streambuf& in, const std::string& file) {
  PlyHeader h;
  std::string line;
  bool has_format = false;
  for (;;) {
    const std::string where = LineAt(h.lines + 1);
    const LineRead r = ReadLine(in, line, kMaxHeaderLine);
    if (r == LineRead::End) Fail(file, where, "the file ends before end_header");
    if (r == LineRead::TooLong) Fail(file, where, "a header line longer than 1000 characters");
    if (++h.lines > kMaxHeaderLines) Fail(file, where, "a header longer than 1000 lines");
    // VTK reads the header as C strings: a NUL would end a word there and not here.
    if (std::any_of(line.begin(), line.end(),
                    [](char c) { return (c < 0x20 || c > 0x7E) && c != '\t' && c != '\r'; }))
      Fail(file, where, "a header line with a byte that is not printable ASCII");
    const auto w = Words(line);
    if (h.lines == 1) {
      if (w.size() != 1 || w[0] != "ply") Fail(file, where, "not a PLY file (no \"ply\" line)");
      continue;
    }
    if (ParseHeaderLine(w, h, has_format, file, where)) break;
  }
  if (!has_format) Fail(file, LineAt(h.lines), "the header has no format line");
  CheckVtkElements(h, file);
  h.body_offset = static_cast<std::uint64_t>(in.pubseekoff(0, std::ios::cur, std::ios::in));
  return h;
}

// The fewest body bytes the header's counts need: binary values at their size, ASCII values
// at one character and a separator each.
void CheckBodySize(const PlyHeader& h, std::uint64_t file_bytes, const std::string& file) {
  std::uint64_t need = 0;
  for (const auto& e : h.elements) {
    std::uint64_t per = 0;
    for (const auto& p : e.props) {
      per += h.format == PlyFormat::Ascii
                 ? 2
                 : static_cast<std::uint64_t>(p.list ? p.count.bytes : p.type.bytes);
    }
    need += per * e.count;
  }
  const std::uint64_t have = file_bytes - h.body_offset;
  if (need > have) {
    Fail(file, "body",
         "the header's element counts need at least " + std::to_string(need) +
             " bytes, the file has " + std::to_string(have) + " after the header");
  }
}

// Checks one value: a whole number for integer types; a vertex id for face indices.
void CheckValue(double v, const PlyProperty& p, bool is_list_item, std::uint64_t vertices,
                const std::string& file, const std::string& where) {
  if (!p.type.is_float && v != std::floor(v)) Fail(file, where, "an integer property is not whole");
  if (p.indices && is_list_item && (v < 0 || v >= static_cast<double>(vertices))) {
    std::ostringstream o;
    o << std::fixed << std::setprecision(0) << "a face refers to vertex " << v << ", the file has "
      << vertices << " vertices";
    Fail(file, where, o.str());
  }
}

std::uint64_t CheckListCount(double n, const std::string& file, const std::string& where) {
  if (n < 0 || n != std::floor(n) || n > static_cast<double>(limits::kCellPoints)) {
    std::ostringstream o;
    o << "a list of " << n << " values (0.." << limits::kCellPoints << " are allowed)";
    Fail(file, where, o.str());
  }
  return static_cast<std::uint64_t>(n);
}

std::optional<double> ParseNumber(const std::string& word) {
  char* end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  if (end != word.c_str() + word.size()) return std::nullopt;
  return v;
}

// One ASCII element line: exactly the values its properties take.
void CheckAsciiElement(const std::vector<std::string>& w, const PlyElement& e,
                       std::uint64_t vertices, const std::string& file, const std::string& where) {
  std::size_t k = 0;
  const auto next = [&]() {
    if (k >= w.size()) {
      Fail(file, where, "too few values for a \"" + e.name + "\" element (one line each)");
    }
    const auto v = ParseNumber(w[k]);
    if (!v) Fail(file, where, "\"" + w[k] + "\" is not a number");
    ++k;
    return *v;
  };
  for (const auto& p : e.props) {
    if (!p.list) {
      CheckValue(next(), p, false, vertices, file, where);
      continue;
    }
    const std::uint64_t n = CheckListCount(next(), file, where);
    for (std::uint64_t j = 0; j < n; ++j) CheckValue(next(), p, true, vertices, file, where);
  }
  if (k != w.size()) {
    Fail(file, where,
         std::to_string(w.size()) + " values where a \"" + e.name + "\" element has " +
             std::to_string(k));
  }
}

void CheckAsciiBody(std::streambuf& in, const PlyHeader& h, const std::string& file) {
  std::size_t line_number = h.lines;
  std::string line;
  for (const auto& e : h.elements) {
    for (std::uint64_t i = 0; i < e.count; ++i) {
      const std::string where = LineAt(++line_number);
      const LineRead r = ReadLine(in, line, kMaxAsciiLine);
      if (r == LineRead::End) {
        Fail(file, where,
             "the file ends after " + std::to_string(i) + " of its " + std::to_string(e.count) +
                 " \"" + e.name + "\" elements");
      }
      if (r == LineRead::TooLong) Fail(file, where, "a line longer than 4000 characters");
      CheckAsciiElement(Words(line), e, h.vertices, file, where);
    }
  }
}

// Binary values, read through the stream buffer, in the file's byte order.
class BinaryReader {
 public:
  BinaryReader(std::streambuf& in, std::uint64_t offset, bool big_endian)
      : in_(in), offset_(offset), swap_(big_endian != (std::endian::native == std::endian::big)) {}

  std::optional<double> Read(const PlyType& t) {
    unsigned char b[8];
    const auto n = static_cast<std::streamsize>(t.bytes);
    if (in_.sgetn(reinterpret_cast<char*>(b), n) != n) return std::nullopt;
    offset_ += static_cast<std::uint64_t>(n);
    if (swap_) std::reverse(b, b + t.bytes);
    return Decode(b, t);
  }
  std::uint64_t offset() const { return offset_; }

 private:
  template <class T>
  static double As(const unsigned char* b) {
    T v;
    std::memcpy(&v, b, sizeof v);
    return static_cast<double>(v);
  }
  static double Decode(const unsigned char* b, const PlyType& t) {
    if (t.is_float) return t.bytes == 4 ? As<float>(b) : As<double>(b);
    switch (t.bytes) {
      case 1:
        return t.is_signed ? As<std::int8_t>(b) : As<std::uint8_t>(b);
      case 2:
        return t.is_signed ? As<std::int16_t>(b) : As<std::uint16_t>(b);
      default:
        return t.is_signed ? As<std::int32_t>(b) : As<std::uint32_t>(b);
    }
  }

  std::streambuf& in_;
  std::uint64_t offset_;
  bool swap_;
};

void CheckBinaryBody(std::streambuf& in, const PlyHeader& h, const std::string& file) {
  BinaryReader r(in, h.body_offset, h.format == PlyFormat::BigEndian);
  for (const auto& e : h.elements) {
    for (std::uint64_t i = 0; i < e.count; ++i) {
      const auto value = [&](const PlyType& t) {
        const auto v = r.Read(t);
        if (!v) {
          Fail(file, "byte " + std::to_string(r.offset()),
               "the file ends in \"" + e.name + "\" element " + std::to_string(i) + " of " +
                   std::to_string(e.count));
        }
        return *v;
      };
      for (const auto& p : e.props) {
        const std::string where = "byte " + std::to_string(r.offset());
        if (!p.list) {
          CheckValue(value(p.type), p, false, h.vertices, file, where);
          continue;
        }
        const std::uint64_t n = CheckListCount(value(p.count), file, where);
        for (std::uint64_t j = 0; j < n; ++j) {
          CheckValue(value(p.type), p, true, h.vertices, file, where);
        }
      }
    }
  }
}

// Offsets and connectivity of one cell array: offsets start at 0, never decrease and end at
// the connectivity's size; each cell has at most kCellPoints ids, each within [0, points).
template <class Array>
void CheckCells(Array* offsets, Array* connectivity, vtkIdType points, const char* kind,
                const std::string& file) {
  const vtkIdType cells = offsets->GetNumberOfValues() - 1;
  if (cells < 0) return;  // an empty cell array may have no offsets at all
  const auto* o = offsets->GetPointer(0);
  const auto* c = connectivity->GetPointer(0);
  const auto size = connectivity->GetNumberOfValues();
  if (o[0] != 0 || o[cells] != size) Fail(file, kind, "the cell offsets do not match the ids");
  for (vtkIdType i = 0; i < cells; ++i) {
    if (o[i + 1] < o[i] || o[i + 1] - o[i] > static_cast<vtkIdType>(limits::kCellPoints)) {
      Fail(file, kind, "cell " + std::to_string(i) + " has a bad number of points");
    }
    for (auto k = o[i]; k < o[i + 1]; ++k) {
      if (c[k] < 0 || c[k] >= points) {
        Fail(file, kind,
             "cell " + std::to_string(i) + " refers to point " + std::to_string(c[k]) +
                 ", the mesh has " + std::to_string(points) + " points");
      }
    }
  }
}

void CheckCellArray(vtkCellArray* cells, vtkIdType points, const char* kind,
                    const std::string& file) {
  if (cells == nullptr) return;
  if (cells->IsStorage64Bit()) {
    CheckCells(cells->GetOffsetsArray64(), cells->GetConnectivityArray64(), points, kind, file);
  } else {
    CheckCells(cells->GetOffsetsArray32(), cells->GetConnectivityArray32(), points, kind, file);
  }
}

}  // namespace

void CheckPlyFile(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream stream(path, std::ios::binary);
  if (!stream) throw SceneError(file + ": cannot open the mesh file");
  std::streambuf& in = *stream.rdbuf();
  const PlyHeader h = ReadHeader(in, file);
  CheckBodySize(h, std::filesystem::file_size(path), file);
  if (h.format == PlyFormat::Ascii) {
    CheckAsciiBody(in, h, file);
  } else {
    CheckBinaryBody(in, h, file);
  }
}

namespace {

// One index of an OBJ vertex reference, against the `defined` entries so far; "" when valid.
std::string ObjIndexProblem(const std::string& text, std::uint64_t defined, const char* what) {
  const bool negative = !text.empty() && text[0] == '-';
  const std::string digits = negative ? text.substr(1) : text;
  const auto value = ParseCount(digits);
  if (!value) return "\"" + text + "\" is not a " + std::string(what) + " index";
  if (*value == 0 || *value > defined) {
    return "a reference to " + std::string(what) + " " + text + ", " + std::to_string(defined) +
           " defined before it";
  }
  return "";
}

// One "v", "v/vt", "v//vn" or "v/vt/vn" of a face, line or point element.
std::string ObjReferenceProblem(const std::string& word, std::uint64_t textures,
                                std::uint64_t normals) {
  const auto first = word.find('/');
  if (first == std::string::npos) return "";
  const auto second = word.find('/', first + 1);
  const std::string vt =
      word.substr(first + 1, second == std::string::npos ? std::string::npos : second - first - 1);
  // "v/" has nothing after its slash: VTK's reader then takes a texture coordinate it never read.
  if (vt.empty() && second == std::string::npos)
    return "\"" + word + "\" is not a vertex reference";
  if (!vt.empty()) {
    if (auto p = ObjIndexProblem(vt, textures, "texture coordinate"); !p.empty()) return p;
  }
  if (second == std::string::npos) return "";
  const std::string vn = word.substr(second + 1);
  if (vn.empty() || vn.find('/') != std::string::npos) {
    return "\"" + word + "\" is not a vertex reference";
  }
  return ObjIndexProblem(vn, normals, "normal");
}

}  // namespace

void CheckObjFile(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(file + ": cannot open the mesh file");
  std::uint64_t textures = 0, normals = 0, line_number = 0;
  std::string line;
  while (std::getline(in, line)) {
    ++line_number;
    const auto w = Words(line, true);
    if (w.empty()) continue;
    if (w[0] == "vt") ++textures;
    if (w[0] == "vn") ++normals;
    if (w[0] != "f" && w[0] != "l" && w[0] != "p") continue;
    for (std::size_t i = 1; i < w.size(); ++i) {
      const std::string problem = ObjReferenceProblem(w[i], textures, normals);
      if (!problem.empty()) Fail(file, LineAt(line_number), problem);
    }
  }
}

void CheckStlFile(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(file + ": cannot open the mesh file");
  char head[256];
  in.read(head, sizeof head);
  const auto got = static_cast<std::size_t>(in.gcount());
  const auto text = [](unsigned char c) {
    return (c >= 0x20 && c <= 0x7E) || c == '\n' || c == '\r' || c == '\t';
  };
  const bool ascii = got >= 5 && std::string_view(head, 5) == "solid" &&
                     std::all_of(head, head + got, [&](char c) { return text(c); });
  if (ascii) return;
  // Binary STL: an 80-byte header, a little-endian uint32 count, 50 bytes a triangle.
  constexpr std::uint64_t kHeader = 84, kTriangle = 50;
  if (got < kHeader) throw SceneError(file + ": a binary STL file shorter than its 84-byte header");
  std::uint32_t count = 0;
  for (int i = 3; i >= 0; --i) count = (count << 8) | static_cast<unsigned char>(head[80 + i]);
  const std::uint64_t fit = (std::filesystem::file_size(path) - kHeader) / kTriangle;
  if (count > limits::kMeshCells || count > fit) {
    throw SceneError(file + ": the binary STL header claims " + std::to_string(count) +
                     " triangles, the file holds " + std::to_string(fit) + " (at most " +
                     std::to_string(limits::kMeshCells) + " are allowed)");
  }
}

void CheckPolyData(vtkPolyData* mesh, const std::string& file) {
  const vtkIdType points = mesh->GetNumberOfPoints();
  const vtkIdType cells = mesh->GetNumberOfCells();
  if (points > static_cast<vtkIdType>(limits::kMeshPoints)) {
    Fail(file, "mesh",
         std::to_string(points) + " points, more than the " + std::to_string(limits::kMeshPoints) +
             " allowed");
  }
  if (cells > static_cast<vtkIdType>(limits::kMeshCells)) {
    Fail(file, "mesh",
         std::to_string(cells) + " cells, more than the " + std::to_string(limits::kMeshCells) +
             " allowed");
  }
  for (vtkIdType i = 0; i < points; ++i) {
    double p[3];
    mesh->GetPoints()->GetPoint(i, p);
    for (const double x : p) {
      if (!std::isfinite(x) || std::abs(x) > limits::kMeshCoordinate) {
        std::ostringstream o;
        o << "point " << i << " has the coordinate " << x << " (finite, within +-"
          << limits::kMeshCoordinate << ", is allowed)";
        Fail(file, "mesh", o.str());
      }
    }
  }
  CheckCellArray(mesh->GetVerts(), points, "vertices", file);
  CheckCellArray(mesh->GetLines(), points, "lines", file);
  CheckCellArray(mesh->GetPolys(), points, "polygons", file);
  CheckCellArray(mesh->GetStrips(), points, "triangle strips", file);
}

}  // namespace vg::vtk
