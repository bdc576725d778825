#include "core/mesh_file_scan.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string_view>
#include <vector>

#include "core/error.hpp"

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
struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<std::string> properties;  // names; "list" properties are named by their last word
  bool has_list = false;
  std::size_t fixed_bytes = 0;  // bytes per record for elements without lists (binary)
};

std::size_t ply_type_size(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" || type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

DeclaredContent scan_ply(const fs::path& path, const std::string& text) {
  if (text.rfind("ply", 0) != 0) fail(path, "not a PLY file (no 'ply' magic)");
  const std::size_t header_end = text.find("end_header");
  if (header_end == std::string::npos) fail(path, "truncated: PLY header has no end_header");
  std::size_t body = text.find('\n', header_end);
  body = body == std::string::npos ? text.size() : body + 1;
  const auto header = content_lines(std::string_view(text).substr(0, header_end), false);
  std::string format;
  std::vector<PlyElement> elements;
  for (const Line& line : header) {
    auto tok = tokens(line.text);
    if (tok[0] == "format" && tok.size() >= 2) format = tok[1];
    else if (tok[0] == "element" && tok.size() >= 3) {
      long long n = 0;
      if (!parse_long(tok[2], n) || n < 0) fail_at(path, line.number, "malformed element count");
      elements.push_back({std::string(tok[1]), std::size_t(n), {}, false, 0});
    } else if (tok[0] == "property" && !elements.empty() && tok.size() >= 3) {
      auto& e = elements.back();
      if (tok[1] == "list") {
        e.has_list = true;
        e.properties.emplace_back(tok.back());
      } else {
        const std::size_t size = ply_type_size(std::string(tok[1]));
        if (size == 0) fail_at(path, line.number, "unknown PLY property type '" + std::string(tok[1]) + "'");
        e.fixed_bytes += size;
        e.properties.emplace_back(tok[2]);
      }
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
            auto it = std::find(e.properties.begin(), e.properties.end(), axis);
            if (it == e.properties.end()) fail(path, std::string("PLY vertex has no '") + axis + "' property");
            const std::size_t k = std::size_t(it - e.properties.begin());
            double v = 0;
            if (k >= tok.size() || !parse_double(tok[k], v))
              fail_at(path, line.number, "vertex " + std::to_string(i) + " is malformed");
            if (!std::isfinite(v))
              fail_at(path, line.number, "vertex " + std::to_string(i) + " has a non-finite coordinate");
          }
        } else if (&e == face) {
          long long degree = 0;
          if (tok.empty() || !parse_long(tok[0], degree) || degree < 3 || tok.size() < std::size_t(degree) + 1)
            fail_at(path, line.number, "face " + std::to_string(i) + " is malformed");
          for (long long k = 1; k <= degree; ++k) {
            long long index = -1;
            if (!parse_long(tok[k], index) || index < 0 || index >= static_cast<long long>(nv))
              fail_at(path, line.number, "face " + std::to_string(i) + " uses vertex index " + std::string(tok[k]) +
                                             ", past the " + std::to_string(nv) + " vertices");
          }
        }
      }
    }
  } else {
    // Binary: fixed-size elements before the faces must fit; the face lists are checked after reading.
    std::size_t needed = 0;
    for (const auto& e : elements) {
      if (e.has_list) break;
      needed += e.count * e.fixed_bytes;
    }
    if (text.size() - body < needed)
      fail(path, "truncated: binary PLY body holds " + std::to_string(text.size() - body) + " bytes, the vertices need " +
                     std::to_string(needed));
  }
  return {MeshFormat::Ply, nv, nf, {}, {}};
}

// ---- STL ------------------------------------------------------------------------------------------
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
    for (std::uint32_t t = 0; t < count; ++t) {
      float xyz[9];
      std::memcpy(xyz, text.data() + 84 + 50ull * t + 12, sizeof xyz);
      for (float v : xyz)
        if (!std::isfinite(v)) fail(path, "triangle " + std::to_string(t) + " has a non-finite coordinate");
    }
    if (count == 0) fail(path, "STL file holds no triangles");
    return {MeshFormat::Stl, std::nullopt, count, {}, {}};
  }
  const auto lines = content_lines(text, false);
  std::size_t facets = 0, vertices = 0;
  for (const Line& line : lines) {
    auto tok = tokens(line.text);
    if (tok[0] == "facet") ++facets;
    else if (tok[0] == "vertex") check_coordinates(path, line, tok, 1, vertices++);
  }
  if (facets == 0) fail(path, "STL file holds no triangles");
  if (vertices != 3 * facets)
    fail(path, "truncated or malformed: " + std::to_string(facets) + " facets but " + std::to_string(vertices) + " vertices");
  return {MeshFormat::Stl, std::nullopt, facets, {}, {}};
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
  std::error_code ec;
  if (!fs::exists(path, ec)) fail(path, "no such file");
  if (fs::is_directory(path, ec)) fail(path, "is a folder, not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open the file for reading");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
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
