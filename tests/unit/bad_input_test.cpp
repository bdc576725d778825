// Every kind of bad mesh file gives one InputError line naming the file and what is wrong.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <fstream>
#include <functional>
#include <random>

#include "core/deformation_files.hpp"
#include "core/error.hpp"
#include "core/mesh_io.hpp"
#include "unit/test_paths.hpp"

namespace airclay {
namespace {

std::filesystem::path write_file(const std::string& name, const std::string& content) {
  static const auto dir = test::output_dir("bad_input");
  const auto path = dir / name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The error for path must mention the file, contain every fragment, and be a single line.
void expect_input_error(const std::filesystem::path& path, std::initializer_list<const char*> fragments) {
  try {
    read_mesh(path);
    ADD_FAILURE() << path << " was accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
    for (const char* f : fragments) EXPECT_NE(message.find(f), std::string::npos) << "'" << f << "' in: " << message;
  }
}

const char* kCube =
    "OFF\n8 6 0\n-1 -1 -1\n-1 1 -1\n1 1 -1\n1 -1 -1\n-1 -1 1\n-1 1 1\n1 1 1\n1 -1 1\n"
    "4 0 1 2 3\n4 7 6 5 4\n4 0 4 5 1\n4 1 5 6 2\n4 2 6 7 3\n4 3 7 4 0\n";

TEST(BadInput, MissingFile) { expect_input_error(test::output_dir("missing") / "nothing.off", {"no such file"}); }

TEST(BadInput, EmptyFile) { expect_input_error(write_file("empty.off", ""), {"empty"}); }

TEST(BadInput, TruncatedCow) {
  const std::string cow = read_text(test::cgal("cow.off"));
  expect_input_error(write_file("truncated_cow.off", cow.substr(0, cow.size() / 2)), {"truncated", "5804 faces"});
}

TEST(BadInput, TruncatedInsideVertices) {
  const std::string cow = read_text(test::cgal("cow.off"));
  expect_input_error(write_file("truncated_cow_vertices.off", cow.substr(0, 200)), {"truncated", "2904 vertices"});
}

std::string random_bytes(unsigned seed) {
  std::mt19937 rng(seed);
  std::string bytes(4096, '\0');
  for (char& c : bytes) c = char(rng() & 0xff);
  return bytes;
}

TEST(BadInput, GarbageBytesAsObj) {
  expect_input_error(write_file("garbage.obj", random_bytes(7)), {"not a text OBJ file"});
}

TEST(BadInput, GarbageBytesAsOff) {
  expect_input_error(write_file("garbage.off", random_bytes(8)), {"not a text OFF file"});
}

TEST(BadInput, TextThatIsNotOff) { expect_input_error(write_file("prose.off", "hello world\n1 2 3\n"), {"not an OFF file"}); }

TEST(BadInput, TextThatIsNotObj) {
  expect_input_error(write_file("prose.obj", "v 0 0 0\nhello world\n"), {":2:", "unknown OBJ statement"});
}

TEST(BadInput, NanCoordinate) {
  std::string text = kCube;
  text.replace(text.find("\n1 1 -1\n"), 8, "\n1 nan -1\n");
  expect_input_error(write_file("nan.off", text), {":5:", "vertex 2", "non-finite"});
}

TEST(BadInput, InfiniteCoordinateObj) {
  expect_input_error(write_file("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n"), {":3:", "non-finite"});
}

TEST(BadInput, FaceIndexPastVertexCount) {
  std::string text = kCube;
  text.replace(text.find("4 0 1 2 3"), 9, "4 0 1 2 9");
  expect_input_error(write_file("index.off", text), {":11:", "vertex index 9", "past the 8 vertices"});
}

TEST(BadInput, ObjFaceIndexPastVertexCount) {
  expect_input_error(write_file("index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"), {":4:", "past the 3 vertices"});
}

TEST(BadInput, ComplexEdgeFacesAreCountedAndReported) {
  // Three triangles on one edge (0-1): OpenMesh can keep two, the third is a complex edge.
  const std::string text = "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n";
  expect_input_error(write_file("complex.off", text), {"1 of 3 faces", "non-manifold"});
}

TEST(BadInput, UnknownExtension) { expect_input_error(write_file("mesh.xyz", "1 2 3\n"), {"unknown mesh format"}); }

TEST(BadInput, TruncatedBinaryStl) {
  const std::string stl = read_text(test::cgal("sphere.stl"));
  expect_input_error(write_file("truncated.stl", stl.substr(0, stl.size() - 60)), {"truncated", "320 triangles"});
}

TEST(BadInput, TruncatedAsciiPly) {
  const std::string ply = read_text(test::cgal("sphere.ply"));
  expect_input_error(write_file("truncated.ply", ply.substr(0, ply.size() / 2)), {"truncated"});
}

TEST(BadInput, PlyWithoutEndHeader) {
  expect_input_error(write_file("header.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"), {"end_header"});
}

TEST(BadInput, FileThatIsAFolder) {
  const auto dir = test::output_dir("folder.off");
  expect_input_error(dir, {"folder"});
}

// Headers that OpenMesh alone misreads (../shared/environment.md) are read right.
// The deformation survey's files: one clear line for what cannot be read.
void expect_survey_error(const std::function<void()>& read, const char* fragment) {
  try {
    read();
    FAIL() << "expected an InputError with '" << fragment << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(BadInput, SurveyFilesWithWrongContent) {
  expect_survey_error([] { read_handle_transform(write_file("short.def", "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0\n")); }, "15 numbers");
  expect_survey_error([] { read_vertex_labels(write_file("labels.sel", "# labels\n0\n3\n")); }, "label 3");
  expect_survey_error([] { read_vertex_labels(write_file("word.sel", "0\nfixed\n")); }, ":2: 'fixed'");
  EXPECT_EQ(read_vertex_labels(write_file("ok.sel", "# per vertex status\n0\n1\n2\n")), (std::vector<int>{0, 1, 2}));
}

// Issue 33's fuzzing reproducers: each crashed, hung or ran out of memory inside OpenMesh's readers or
// in allocations the counts asked for. The scan refuses them first, in one line.
std::string binary_ply_header(const std::string& format, long long vertices, long long faces) {
  return "ply\nformat " + format + " 1.0\nelement vertex " + std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(faces) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
}
std::string binary_triangle_ply(signed char corners, int index) {
  std::string text = binary_ply_header("binary_little_endian", 3, 1);
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  text.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
  text.push_back(char(corners));
  for (int i : {0, 1, index}) text.append(reinterpret_cast<const char*>(&i), 4);
  return text;
}

TEST(BadInput, PlyThatCrashedOrHungOpenMesh) {
  expect_input_error(write_file("property_first.ply", "ply\nformat ascii 1.0\nproperty float x\nelement vertex 1\nend_header\n0\n"),
                     {":3:", "a property before any element"});
  expect_input_error(write_file("version.ply", "ply\nformat ascii 1.0.\nelement vertex 1\nproperty float x\nend_header\n0\n"),
                     {":2:", "format <kind> 1.0"});
  expect_input_error(write_file("wrapped.ply", binary_ply_header("binary_little_endian", 4294967297ll, 0) + std::string(36, '\0')),
                     {"declares 4294967297 vertex records", "can hold"});
  expect_input_error(write_file("two_billion.ply", binary_ply_header("binary_little_endian", 3, 2000000000) + std::string(36, '\0')),
                     {"declares 2000000000 face records"});
  // A list count of -1 read as a signed char, as 255 unsigned: past the bytes either way.
  std::string minus_one = binary_triangle_ply(-1, 2);
  expect_input_error(write_file("minus_one.ply", minus_one), {"face 0", "a list of 255 is corrupt"});
  std::string text = binary_triangle_ply(3, 7);
  expect_input_error(write_file("index.ply", text), {"face 0 uses vertex index 7"});
  EXPECT_EQ(read_mesh(write_file("triangle.ply", binary_triangle_ply(3, 2))).n_faces(), 1u) << "the good one reads";
  // Found by scripts/fuzz: OpenMesh read for ever past an "end_header1" line, and past header bytes
  // that are not text (tests/fuzz/corpus/mesh_reader/ply_*).
  std::string end_header1 = binary_triangle_ply(3, 2);
  end_header1.replace(end_header1.find("end_header\n"), 11, "end_header1\n");
  expect_input_error(write_file("end_header1.ply", end_header1), {"no end_header line"});
  std::string bytes = binary_triangle_ply(3, 2);
  bytes[bytes.find("element face")] = '\0';
  expect_input_error(write_file("header_bytes.ply", bytes), {":7:", "not text in the PLY header"});
  expect_input_error(write_file("keyword.ply", "ply\nformat ascii 1.0\nelemant vertex 1\nend_header\n0 0 0\n"),
                     {":3:", "'elemant' is no PLY header keyword"});
}

TEST(BadInput, CountsThatAskForMoreThanTheFileHolds) {
  expect_input_error(write_file("huge.off", "OFF\n1099511627776 1 0\n0 0 0\n3 0 0 0\n"), {":2:", "1099511627776 vertices"});
  expect_input_error(write_file("llong.off", "OFF\n9223372036854775807 9223372036854775807 0\n0 0 0\n"), {":2:"});
}

TEST(BadInput, BinaryStlWithATrailingByteKeepsItsFaces) {
  // OpenMesh took a binary STL one byte longer than its triangles for ASCII and read no faces.
  const Mesh cube = read_mesh(write_file("cube_for_stl.off", kCube));
  const auto stl = test::output_dir("bad_input") / "cube.stl";
  write_mesh(cube, stl);
  std::string bytes = read_text(stl);
  const Mesh plain = read_mesh(stl);
  bytes.push_back('\n');
  const Mesh padded = read_mesh(write_file("padded.stl", bytes));
  EXPECT_EQ(plain.n_faces(), 12u);
  EXPECT_EQ(plain.n_vertices(), 8u) << "corners at one position are one vertex";
  EXPECT_EQ(padded.n_faces(), 12u);
  EXPECT_EQ(padded.n_vertices(), 8u);
}

TEST(BadInput, StlSoupsKeepEveryTriangleWithArea) {
  // Three triangles on one edge (a complex edge: OpenMesh's reader gives the third copies of its
  // corners, and so does ours) and one with a repeated corner (no area: left out, said).
  auto binary_stl = [](const std::vector<std::array<float, 9>>& triangles) {
    std::string bytes(80, ' ');
    const std::uint32_t n = std::uint32_t(triangles.size());
    bytes.append(reinterpret_cast<const char*>(&n), 4);
    for (const auto& t : triangles) {
      bytes.append(12, '\0');
      bytes.append(reinterpret_cast<const char*>(t.data()), 36);
      bytes.append(2, '\0');
    }
    return bytes;
  };
  const Mesh fan = read_mesh(write_file("fan.stl", binary_stl({{0, 0, 0, 1, 0, 0, 0, 1, 0},
                                                              {0, 0, 0, 1, 0, 0, 0, -1, 0},
                                                              {0, 0, 0, 1, 0, 0, 0, 0, 1},
                                                              {0, 0, 0, 0, 0, 0, 5, 5, 5}})));
  EXPECT_EQ(fan.n_faces(), 3u);
  // The second and third triangle use the first's edge the same way round: each gets copies of its
  // three corners, and no vertex is left without a face (the degenerate one's, the originals only
  // those two used).
  EXPECT_EQ(fan.n_vertices(), 3u + 3u + 3u);
}

TEST(BadInput, ADeviceIsNotReadAsAMesh) {
  const auto link = test::output_dir("bad_input") / "zero.off";
  std::filesystem::remove(link);
  std::filesystem::create_symlink("/dev/zero", link);
  expect_input_error(link, {"not a regular file"});
}

TEST(LaxHeaders, CountsOnTheMagicLine) {
  std::string text = kCube;
  text.replace(0, 10, "OFF 8 6 0\n");
  const Mesh mesh = read_mesh(write_file("one_line_header.off", text));
  EXPECT_EQ(mesh.n_vertices(), 8u);
  EXPECT_EQ(mesh.n_faces(), 6u);
}

TEST(LaxHeaders, CommentsBetweenSections) {
  const Mesh mesh = read_mesh(test::cgal("cube_poly.off"));
  EXPECT_EQ(mesh.n_vertices(), 8u);
  EXPECT_EQ(mesh.n_faces(), 7u);
}

}  // namespace
}  // namespace airclay
