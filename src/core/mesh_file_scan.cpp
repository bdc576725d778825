#include "core/mesh_file_scan.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/error.hpp"
#include "core/input_file.hpp"

namespace airclay {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& path, const std::string& what) {
  throw InputError(path.string() + ": " + what);
}
[[noreturn]] void fail_at(const fs::path& path, std::size_t line, const std::string& what) {
  throw InputError(path.string() + ":" + std::to_string(line) + ": " + what);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

// Splits text into lines, numbering from 1, dropping '#' comments and surrounding blanks.
struct Line {
  std::size_t number;
  std::string_view text;
};

std::vector<Line> content_lines(std::string_view text, bool strip_comments) {
  std::vector<Line> lines;
  std::size_t number = 0, start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    ++number;
    std::string_view line = text.substr(start, end - start);
    if (strip_comments) {
      if (auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    }
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.front()))) line.remove_prefix(1);
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.remove_suffix(1);
    if (!line.empty()) lines.push_back({number, line});
    start = end + 1;
  }
  return lines;
}

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    std::size_t j = i;
    while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

bool parse_double(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && ptr == token.data() + token.size();
}

bool parse_long(std::string_view token, long long& value) {
  auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && ptr == token.data() + token.size();
}

void check_text(const fs::path& path, std::string_view text, const char* format) {
  const std::size_t probe = std::min<std::size_t>(text.size(), 1 << 16);
  for (std::size_t i = 0; i < probe; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == 0 || (c < 32 && c != '\n' && c != '\r' && c != '\t' && c != '\f' && c != '\v'))
      fail(path, std::string("not a text ") + format + " file (binary byte at offset " + std::to_string(i) + ")");
  }
}

std::array<double, 3> check_coordinates(const fs::path& path, const Line& line,
                                        const std::vector<std::string_view>& tok, std::size_t first,
                                        std::size_t vertex_index) {
  std::array<double, 3> xyz{};
  if (tok.size() < first + 3)
    fail_at(path, line.number, "vertex " + std::to_string(vertex_index) + " has fewer than 3 coordinates");
  for (std::size_t k = first; k < first + 3; ++k) {
    double v = 0;
    if (!parse_double(tok[k], v))
      fail_at(path, line.number, "vertex " + std::to_string(vertex_index) + ": '" + std::string(tok[k]) +
                                     "' is not a number");
    if (!std::isfinite(v))
      fail_at(path, line.number, "vertex " + std::to_string(vertex_index) + " has a non-finite coordinate '" +
                                     std::string(tok[k]) + "'");
    xyz[k - first] = v;
  }
  return xyz;
}

// ---- OFF ------------------------------------------------------------------------------------------
DeclaredContent scan_off(const fs::path& path, const std::string& text) {
  check_text(path, text, "OFF");
  const auto lines = content_lines(text, true);
  if (lines.empty()) fail(path, "file has no content");
  auto head = tokens(lines[0].text);
  std::string magic(head[0]);
  // Accept OFF and its per-vertex attribute variants only where OpenMesh reads them as OFF.
  if (magic != "OFF" && magic != "COFF" && magic != "NOFF" && magic != "CNOFF")
    fail_at(path, lines[0].number, "not an OFF file (first word is '" + magic.substr(0, 20) + "', expected OFF)");
  std::vector<std::string_view> counts;
  std::size_t next = 1;
  if (head.size() > 1) {
    counts.assign(head.begin() + 1, head.end());  // "OFF 8 12 0" on one line
  } else {
    if (lines.size() < 2) fail(path, "truncated: no vertex and face counts after the OFF header");
    counts = tokens(lines[1].text);
    next = 2;
  }
  long long nv = 0, nf = 0;
  if (counts.size() < 2 || !parse_long(counts[0], nv) || !parse_long(counts[1], nf) || nv < 0 || nf < 0)
    fail_at(path, lines[next - 1].number, "malformed OFF counts line (expected: vertices faces edges)");
  if (nv == 0) fail(path, "file declares no vertices");
  // A vertex or face a line: counts beyond the lines there are are refused before anything is allocated.
  const std::size_t left = lines.size() - next;
  if (std::size_t(nv) > left || std::size_t(nf) > left - std::min(left, std::size_t(nv)))
    fail_at(path, lines[next - 1].number, "declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                                              " faces, but the file holds " + std::to_string(left) + " lines after the counts");
  std::vector<std::array<double, 3>> points;
  points.reserve(std::size_t(nv));
  std::size_t vertices_seen = 0;
  std::size_t at = next;
  for (; at < lines.size() && vertices_seen < std::size_t(nv); ++at, ++vertices_seen) {
    auto tok = tokens(lines[at].text);
    points.push_back(check_coordinates(path, lines[at], tok, 0, vertices_seen));
  }
  if (vertices_seen < std::size_t(nv))
    fail(path, "truncated: declares " + std::to_string(nv) + " vertices but holds " +
                   std::to_string(vertices_seen));
  PolygonFaces polygons;
  polygons.reserve(std::size_t(nf), 4 * std::size_t(nf));
  std::vector<int> corners;
  std::size_t faces_seen = 0;
  const bool ends_mid_line = !text.empty() && text.back() != '\n';
  for (; at < lines.size() && faces_seen < std::size_t(nf); ++at, ++faces_seen) {
    auto tok = tokens(lines[at].text);
    long long degree = 0;
    const bool malformed = !parse_long(tok[0], degree) || degree < 3 || tok.size() < std::size_t(degree) + 1;
    if (malformed && ends_mid_line && at + 1 == lines.size())
      fail(path, "truncated: declares " + std::to_string(nf) + " faces, the file ends inside face " +
                     std::to_string(faces_seen));
    if (malformed)
      fail_at(path, lines[at].number, "face " + std::to_string(faces_seen) + " is malformed (expected: n i1 ... in, n >= 3)");
    corners.clear();
    for (long long k = 1; k <= degree; ++k) {
      long long index = -1;
      if (!parse_long(tok[k], index))
        fail_at(path, lines[at].number, "face " + std::to_string(faces_seen) + ": '" + std::string(tok[k]) +
                                            "' is not a vertex index");
      if (index < 0 || index >= nv)
        fail_at(path, lines[at].number, "face " + std::to_string(faces_seen) + " uses vertex index " +
                                            std::to_string(index) + ", past the " + std::to_string(nv) +
                                            " vertices");
      corners.push_back(int(index));
    }
    polygons.add(corners);
  }
  if (faces_seen < std::size_t(nf))
    fail(path, "truncated: declares " + std::to_string(nf) + " faces but holds " + std::to_string(faces_seen));
  return {MeshFormat::Off, std::size_t(nv), std::size_t(nf), std::move(points), std::move(polygons)};
}

// ---- OBJ ------------------------------------------------------------------------------------------
DeclaredContent scan_obj(const fs::path& path, const std::string& text) {
  check_text(path, text, "OBJ");
  static const std::array<std::string_view, 20> known = {
      "v", "vt", "vn", "vp", "f", "l", "p", "g", "o", "s", "usemtl", "mtllib", "cstype", "deg",
      "curv", "surf", "parm", "end", "mg", "bevel"};
  const auto lines = content_lines(text, true);
  std::size_t nv = 0, nf = 0;
  std::vector<std::array<double, 3>> points;
  PolygonFaces polygons;
  std::vector<int> corners;
  for (const Line& line : lines) {
    auto tok = tokens(line.text);
    const std::string_view key = tok[0];
    if (std::find(known.begin(), known.end(), key) == known.end())
      fail_at(path, line.number, "unknown OBJ statement '" + std::string(key.substr(0, 20)) + "'");
    if (key == "v") {
      points.push_back(check_coordinates(path, line, tok, 1, nv));
      ++nv;
    } else if (key == "f") {
      if (tok.size() < 4) fail_at(path, line.number, "face " + std::to_string(nf) + " has fewer than 3 vertices");
      corners.clear();
      for (std::size_t k = 1; k < tok.size(); ++k) {
        std::string_view ref = tok[k].substr(0, tok[k].find('/'));
        long long index = 0;
        if (!parse_long(ref, index) || index == 0)
          fail_at(path, line.number, "face " + std::to_string(nf) + ": '" + std::string(tok[k]) +
                                         "' is not a vertex reference");
        const long long absolute = index > 0 ? index - 1 : static_cast<long long>(nv) + index;
        if (absolute < 0 || absolute >= static_cast<long long>(nv))
          fail_at(path, line.number, "face " + std::to_string(nf) + " uses vertex " + std::to_string(index) +
                                         ", past the " + std::to_string(nv) + " vertices defined before it");
        corners.push_back(int(absolute));
      }
      polygons.add(corners);
      ++nf;
    }
  }
  if (nv == 0) fail(path, "file has no vertices ('v' lines)");
  return {MeshFormat::Obj, nv, nf, std::move(points), std::move(polygons)};
}

// ---- PLY ------------------------------------------------------------------------------------------
struct PlyProperty {
  std::string name;
  std::string type;        // a scalar's type, or a list's item type
  std::string count_type;  // a list's count type; empty for a scalar
};

struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<PlyProperty> properties;
  bool has_list() const {
    return std::any_of(properties.begin(), properties.end(), [](const PlyProperty& p) { return !p.count_type.empty(); });
  }
};

std::size_t ply_type_size(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" || type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

bool ply_type_is_integer(const std::string& type) { return type != "float" && type != "float32" && type != "double" && type != "float64"; }
bool ply_type_is_signed(const std::string& type) { return type == "char" || type == "int8" || type == "short" || type == "int16" || type == "int" || type == "int32"; }

// An integer of a PLY type at `at` (its size checked by the caller).
long long read_ply_integer(const char* at, const std::string& type, bool big_endian) {
  const std::size_t size = ply_type_size(type);
  unsigned char b[8] = {};
  std::memcpy(b, at, size);
  if (big_endian) std::reverse(b, b + size);
  std::uint64_t u = 0;
  for (std::size_t i = 0; i < size; ++i) u |= std::uint64_t(b[i]) << (8 * i);
  if (ply_type_is_signed(type) && (u >> (8 * size - 1)) & 1u) return static_cast<long long>(u) - (1ll << (8 * size));
  return static_cast<long long>(u);
}

// The most corners a face may list: more is a corrupt count, not a polygon.
constexpr long long kMaxFaceCorners = 1 << 16;

// Every record of a binary body, in order: each list's count within the bytes left, each face's
// corners inside the vertex list (OpenMesh's reader loops for ever on a count of -1 and allocates
// what any count asks).
void walk_binary_ply(const fs::path& path, std::string_view body, const std::vector<PlyElement>& elements, bool big_endian,
                     std::size_t vertices) {
  std::size_t at = 0;
  for (const PlyElement& e : elements) {
    const bool is_face = e.name == "face";
    for (std::size_t i = 0; i < e.count; ++i) {
      for (const PlyProperty& p : e.properties) {
        const std::size_t item = ply_type_size(p.type);
        if (p.count_type.empty()) {
          if (body.size() - at < item)
            fail(path, "truncated: binary PLY ends in " + e.name + " " + std::to_string(i) + " of " + std::to_string(e.count));
          at += item;
          continue;
        }
        const std::size_t count_size = ply_type_size(p.count_type);
        if (body.size() - at < count_size)
          fail(path, "truncated: binary PLY ends in " + e.name + " " + std::to_string(i) + " of " + std::to_string(e.count));
        const long long n = read_ply_integer(body.data() + at, p.count_type, big_endian);
        at += count_size;
        if (n < 0 || n > kMaxFaceCorners || std::size_t(n) * item > body.size() - at)
          fail(path, e.name + " " + std::to_string(i) + ": a list of " + std::to_string(n) + " is corrupt (" +
                         std::to_string(body.size() - at) + " bytes are left)");
        const bool corners = is_face && (p.name == "vertex_indices" || p.name == "vertex_index");
        if (corners && n < 3) fail(path, "face " + std::to_string(i) + " has " + std::to_string(n) + " corners");
        if (corners && ply_type_is_integer(p.type))
          for (long long k = 0; k < n; ++k) {
            const long long index = read_ply_integer(body.data() + at + std::size_t(k) * item, p.type, big_endian);
            if (index < 0 || index >= static_cast<long long>(vertices))
              fail(path, "face " + std::to_string(i) + " uses vertex index " + std::to_string(index) + ", past the " +
                             std::to_string(vertices) + " vertices");
          }
        at += std::size_t(n) * item;
      }
    }
  }
}

DeclaredContent scan_ply(const fs::path& path, const std::string& text) {
  if (text.rfind("ply\n", 0) != 0 && text.rfind("ply\r\n", 0) != 0) fail(path, "not a PLY file (no 'ply' line first)");
  // The first line that is end_header and nothing else (OpenMesh's reader looks for the word and read
  // for ever past "end_header1", logging each line).
  std::size_t header_end = text.find("\nend_header");
  while (header_end != std::string::npos) {
    const std::size_t after = header_end + 11;
    const std::size_t line_end = std::min(text.find('\n', after), text.size());
    if (text.find_first_not_of(" \t\r", after) >= line_end) break;
    header_end = text.find("\nend_header", after);
  }
  if (header_end == std::string::npos) fail(path, "truncated: PLY header has no end_header line");
  // The header is text of a few known keywords (OpenMesh's reader hung on one with bytes it did not
  // expect): anything else is refused by its line.
  for (std::size_t i = 0; i < header_end; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\n' && c != '\r' && c != '\t') || c >= 0x7f)
      fail_at(path, std::size_t(std::count(text.begin(), text.begin() + std::ptrdiff_t(i), '\n')) + 1,
              "a byte that is not text in the PLY header");
  }
  std::size_t body = text.find('\n', header_end + 1);  // the end of the end_header line
  body = body == std::string::npos ? text.size() : body + 1;
  const auto header = content_lines(std::string_view(text).substr(0, header_end), false);
  std::string format;
  std::vector<PlyElement> elements;
  for (const Line& line : header) {
    auto tok = tokens(line.text);
    if (tok[0] != "ply" && tok[0] != "format" && tok[0] != "comment" && tok[0] != "obj_info" && tok[0] != "element" &&
        tok[0] != "property")
      fail_at(path, line.number, "'" + std::string(tok[0].substr(0, 20)) + "' is no PLY header keyword");
    if (tok[0] == "ply" && line.number != 1) fail_at(path, line.number, "a second 'ply' line");
    if (tok[0] == "format") {
      if (tok.size() != 3 || tok[2] != "1.0") fail_at(path, line.number, "a PLY format line is 'format <kind> 1.0'");
      format = tok[1];
    } else if (tok[0] == "element") {
      long long n = 0;
      if (tok.size() != 3 || !parse_long(tok[2], n) || n < 0) fail_at(path, line.number, "malformed element line");
      elements.push_back({std::string(tok[1]), std::size_t(n), {}});
    } else if (tok[0] == "property") {
      if (elements.empty()) fail_at(path, line.number, "a property before any element");
      PlyProperty property;
      if (tok.size() == 5 && tok[1] == "list") {
        property = {std::string(tok[4]), std::string(tok[3]), std::string(tok[2])};
        if (ply_type_size(property.count_type) == 0 || !ply_type_is_integer(property.count_type))
          fail_at(path, line.number, "a PLY list's count must be of an integer type, not '" + property.count_type + "'");
      } else if (tok.size() == 3 && tok[1] != "list") {
        property = {std::string(tok[2]), std::string(tok[1]), ""};
      } else {
        fail_at(path, line.number, "malformed property line");
      }
      if (ply_type_size(property.type) == 0) fail_at(path, line.number, "unknown PLY property type '" + property.type + "'");
      elements.back().properties.push_back(property);
    }
  }
  if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
    fail(path, "unknown PLY format '" + format + "'");
  auto find = [&](const char* name) -> const PlyElement* {
    for (auto& e : elements)
      if (e.name == name) return &e;
    return nullptr;
  };
  const PlyElement* vertex = find("vertex");
  const PlyElement* face = find("face");
  if (!vertex || vertex->count == 0) fail(path, "PLY file declares no vertices");
  const std::size_t nv = vertex->count, nf = face ? face->count : 0;
  for (const char* axis : {"x", "y", "z"})
    if (std::none_of(vertex->properties.begin(), vertex->properties.end(), [&](const PlyProperty& p) { return p.name == axis; }))
      fail(path, std::string("PLY vertex has no '") + axis + "' property");
  // Every record takes a line (ASCII) or a byte (binary) at least: a count beyond that is corrupt,
  // refused before anything is allocated for it.
  const std::size_t data_bytes = text.size() - body;
  const std::size_t limit =
      format == "ascii" ? std::size_t(std::count(text.begin() + std::ptrdiff_t(body), text.end(), '\n')) + 1 : data_bytes;
  std::size_t records = 0;
  for (const auto& e : elements) {
    records += e.count;
    if (e.count > limit || records > limit)
      fail(path, "declares " + std::to_string(e.count) + " " + e.name + " records, more than the file's " +
                     std::to_string(data_bytes) + " bytes of data can hold");
  }

  if (format == "ascii") {
    const auto lines = content_lines(std::string_view(text).substr(body), false);
    std::size_t at = 0;
    const std::size_t header_lines = std::count(text.begin(), text.begin() + body, '\n');
    for (const auto& e : elements) {
      for (std::size_t i = 0; i < e.count; ++i, ++at) {
        if (at >= lines.size())
          fail(path, "truncated: declares " + std::to_string(e.count) + " " + e.name + " records but holds " +
                         std::to_string(i));
        Line line{lines[at].number + header_lines, lines[at].text};
        auto tok = tokens(line.text);
        if (&e == vertex) {
          for (const char* axis : {"x", "y", "z"}) {
            const auto it = std::find_if(e.properties.begin(), e.properties.end(), [&](const PlyProperty& p) { return p.name == axis; });
            const std::size_t k = std::size_t(it - e.properties.begin());
            double v = 0;
            if (k >= tok.size() || !parse_double(tok[k], v))
              fail_at(path, line.number, "vertex " + std::to_string(i) + " is malformed");
            if (!std::isfinite(v))
              fail_at(path, line.number, "vertex " + std::to_string(i) + " has a non-finite coordinate");
          }
        } else if (&e == face) {
          long long degree = 0;
          if (tok.empty() || !parse_long(tok[0], degree) || degree < 3 || degree > kMaxFaceCorners ||
              tok.size() < std::size_t(degree) + 1)
            fail_at(path, line.number, "face " + std::to_string(i) + " is malformed");
          for (long long k = 1; k <= degree; ++k) {
            long long index = -1;
            if (!parse_long(tok[std::size_t(k)], index) || index < 0 || index >= static_cast<long long>(nv))
              fail_at(path, line.number, "face " + std::to_string(i) + " uses vertex index " + std::string(tok[std::size_t(k)]) +
                                             ", past the " + std::to_string(nv) + " vertices");
          }
        }
      }
    }
  } else {
    walk_binary_ply(path, std::string_view(text).substr(body), elements, format == "binary_big_endian", nv);
  }
  return {MeshFormat::Ply, nv, nf, {}, {}};
}

// ---- STL ------------------------------------------------------------------------------------------
// An STL's triangles as a soup whose corners at one position (in single precision, as the format
// stores them) are one vertex, as OpenMesh's reader merges them.
class TriangleSoup {
 public:
  explicit TriangleSoup(std::size_t triangles) : out_{MeshFormat::Stl, std::nullopt, triangles, {}, {}} {
    out_.polygons.reserve(triangles, 3 * triangles);
  }
  void add(const std::array<std::array<float, 3>, 3>& corners) {
    std::array<int, 3> index{};
    for (std::size_t c = 0; c < 3; ++c) index[c] = vertex(corners[c]);
    out_.polygons.add(index);
  }
  DeclaredContent done() {
    out_.vertices = out_.points.size();
    return std::move(out_);
  }
  DeclaredContent& content() { return out_; }

 private:
  int vertex(const std::array<float, 3>& q) {
    std::uint32_t bits[3];
    std::memcpy(bits, q.data(), sizeof bits);
    const std::uint64_t key = (std::uint64_t(bits[0]) * 0x9E3779B97F4A7C15ull) ^ (std::uint64_t(bits[1]) * 0xC2B2AE3D27D4EB4Full) ^ bits[2];
    std::vector<int>& same = at_position_[key];
    for (int v : same) {
      const auto& p = out_.points[std::size_t(v)];
      if (float(p[0]) == q[0] && float(p[1]) == q[1] && float(p[2]) == q[2]) return v;
    }
    same.push_back(int(out_.points.size()));
    out_.points.push_back({double(q[0]), double(q[1]), double(q[2])});
    return same.back();
  }
  DeclaredContent out_;
  std::unordered_map<std::uint64_t, std::vector<int>> at_position_;  // a hash of a corner's bits -> its vertices
};

// STL is parsed here (OpenMesh's reader took a binary file with bytes after its triangles for ASCII
// and read none of them).
DeclaredContent scan_stl(const fs::path& path, const std::string& text) {
  const bool looks_ascii = text.rfind("solid", 0) == 0 && text.find("facet") != std::string::npos &&
                           text.find('\0') == std::string::npos;
  if (!looks_ascii) {
    if (text.size() < 84) fail(path, "truncated: a binary STL needs at least 84 bytes, file has " + std::to_string(text.size()));
    std::uint32_t count = 0;
    std::memcpy(&count, text.data() + 80, 4);
    const std::uint64_t expected = 84ull + 50ull * count;
    if (text.size() < expected)
      fail(path, "truncated: binary STL declares " + std::to_string(count) + " triangles (" + std::to_string(expected) +
                     " bytes) but has " + std::to_string(text.size()) + " bytes");
    if (count == 0) fail(path, "STL file holds no triangles");
    TriangleSoup soup(count);
    for (std::uint32_t t = 0; t < count; ++t) {
      std::array<std::array<float, 3>, 3> corners;
      std::memcpy(corners.data(), text.data() + 84 + 50ull * t + 12, sizeof corners);
      for (const auto& q : corners)
        if (!std::isfinite(q[0]) || !std::isfinite(q[1]) || !std::isfinite(q[2]))
          fail(path, "triangle " + std::to_string(t) + " has a non-finite coordinate");
      soup.add(corners);
    }
    const std::uint64_t extra = text.size() - expected;
    if (extra) soup.content().notes.push_back(std::to_string(extra) + (extra == 1 ? " byte" : " bytes") + " after the " +
                                              std::to_string(count) + " triangles ignored");
    return soup.done();
  }
  const auto lines = content_lines(text, false);
  std::size_t facets = 0, vertices = 0;
  for (const Line& line : lines) {
    auto tok = tokens(line.text);
    if (tok[0] == "facet") ++facets;
    else if (tok[0] == "vertex") ++vertices;
  }
  if (facets == 0) fail(path, "STL file holds no triangles");
  if (vertices != 3 * facets)
    fail(path, "truncated or malformed: " + std::to_string(facets) + " facets but " + std::to_string(vertices) + " vertices");
  TriangleSoup soup(facets);
  std::array<std::array<float, 3>, 3> corners{};
  std::size_t corner = 0, vertex = 0;
  for (const Line& line : lines) {
    auto tok = tokens(line.text);
    if (tok[0] == "facet") corner = 0;
    if (tok[0] != "vertex") continue;
    if (corner >= 3) fail_at(path, line.number, "a facet with more than three vertices");
    const std::array<double, 3> q = check_coordinates(path, line, tok, 1, vertex++);
    corners[corner++] = {float(q[0]), float(q[1]), float(q[2])};
    if (corner == 3) soup.add(corners);
  }
  return soup.done();
}

}  // namespace

MeshFormat mesh_format_from_path(const fs::path& path) {
  const std::string ext = lower(path.extension().string());
  if (ext == ".off") return MeshFormat::Off;
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".ply") return MeshFormat::Ply;
  if (ext == ".stl") return MeshFormat::Stl;
  throw InputError(path.string() + ": unknown mesh format '" + ext + "' (expected .off, .obj, .ply, .stl, .gltf or .glb)");
}

DeclaredContent scan_mesh_file(const fs::path& path) {
  const MeshFormat format = mesh_format_from_path(path);
  std::string text = read_input_file(path, "a mesh file", kMaxMeshFileBytes, std::ios::binary);
  if (text.empty()) fail(path, "file is empty");
  switch (format) {
    case MeshFormat::Off: return scan_off(path, text);
    case MeshFormat::Obj: return scan_obj(path, text);
    case MeshFormat::Ply: return scan_ply(path, text);
    case MeshFormat::Stl: return scan_stl(path, text);
  }
  fail(path, "unknown format");
}

}  // namespace airclay
