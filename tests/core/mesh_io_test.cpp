#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>

#include "core/error.h"
#include "core/mesh.h"
#include "core/mesh_io.h"
#include "core/ply_io.h"
#include "support/expect_throw.h"
#include "support/temp_folder.h"

namespace tg {
namespace {

// A unit cube's eight corners and twelve outward triangles.
TriangleMesh unit_cube() {
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i) mesh.vertices.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return mesh;
}

// The pyramid of the polygon tests (a square base 0-3 as one polygon, the
// apex 4 in a triangle), each polygon fanned from its first corner.
void expect_fanned_pyramid(const TriangleMesh& mesh) {
  ASSERT_EQ(mesh.vertex_count(), 5u);
  EXPECT_EQ(mesh.triangles, (std::vector<std::array<int, 3>>{{0, 3, 2}, {0, 2, 1}, {0, 1, 4}}));
}

// Every triangle's normal points away from the centre.
void expect_outward(const TriangleMesh& mesh) {
  Eigen::Vector3d low, high;
  bounding_box(mesh, low, high);
  const Eigen::Vector3d centre = 0.5 * (low + high);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Eigen::Vector3d& a = mesh.vertices[mesh.triangles[t][0]];
    EXPECT_GT(triangle_normal(mesh, t).dot(a - centre), 0.0) << "triangle " << t;
  }
}

TEST(CoreMesh, Helpers) {
  const TriangleMesh cube = unit_cube();
  EXPECT_DOUBLE_EQ(surface_area(cube), 6.0);
  EXPECT_DOUBLE_EQ(triangle_area(cube, 0), 0.5);
  EXPECT_EQ(triangle_normal(cube, 0), Eigen::Vector3d(0, 0, -1));
  expect_outward(cube);
  Eigen::Vector3d low, high;
  bounding_box(cube, low, high);
  EXPECT_EQ(low, Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(high, Eigen::Vector3d(1, 1, 1));
  TriangleMesh degenerate;
  degenerate.vertices = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(2, 2, 2)};
  degenerate.triangles = {{0, 1, 2}};
  EXPECT_EQ(triangle_normal(degenerate, 0), Eigen::Vector3d::Zero());
  EXPECT_EQ(triangle_area(degenerate, 0), 0.0);
  bounding_box(TriangleMesh{}, low, high);
  EXPECT_EQ(low, Eigen::Vector3d::Zero());
  EXPECT_EQ(high, Eigen::Vector3d::Zero());
}

TEST(CoreMesh, SensorNames) {
  for (int i = 0; i < kSensorCount; ++i) {
    const auto sensor = static_cast<Sensor>(i);
    EXPECT_EQ(sensor_from_name(sensor_name(sensor)), sensor);
  }
  EXPECT_STREQ(sensor_name(Sensor::pinkie), "pinkie");
  EXPECT_EQ(sensor_from_name("little"), std::nullopt);
  OrientedCloud cloud;
  cloud.positions.resize(2);
  EXPECT_TRUE(cloud.consistent());
  cloud.sensors.resize(1);
  EXPECT_FALSE(cloud.consistent());
}

TEST(CoreMeshPly, RoundTripsWithFacePropertiesAndColours) {
  const TriangleMesh cube = unit_cube();
  std::vector<double> area(cube.triangle_count(), 0.5);
  VertexColors colors;
  for (std::size_t i = 0; i < cube.vertex_count(); ++i) colors.rgb.push_back({std::uint8_t(i), 128, 255});
  for (const PlyEncoding encoding : {PlyEncoding::ascii, PlyEncoding::binary_little_endian}) {
    const std::string bytes = format_mesh_ply(cube, encoding, {{"area", area}}, colors);
    EXPECT_NE(bytes.find("property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 12\n"
                         "property list uchar int vertex_indices\nproperty float area\nend_header\n"),
              std::string::npos);
    const TriangleMesh read = parse_mesh(bytes, "cube.ply");
    EXPECT_EQ(read.vertices, cube.vertices);
    EXPECT_EQ(read.triangles, cube.triangles);
  }
  testing::TempFolder folder;
  write_mesh_ply(cube, folder.file("cube.ply"));
  const TriangleMesh read = read_mesh(folder.file("cube.ply"));
  EXPECT_EQ(read.triangles, cube.triangles);
  EXPECT_EQ(read_mesh_ply(folder.file("cube.ply")).vertices, cube.vertices);
}

TEST(CoreMeshPly, FansPolygonsAndAcceptsOtherIndexTypes) {
  const std::string text =
      "ply\nformat ascii 1.0\nelement vertex 5\nproperty double x\nproperty double y\nproperty double z\n"
      "property uchar red\nelement face 2\nproperty uchar flags\nproperty list uint ushort vertex_index\n"
      "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n"
      "0 0 0 1\n1 0 0 1\n1 1 0 1\n0 1 0 1\n0.5 0.5 1 1\n"
      "0 4 0 3 2 1\n7 3 0 1 4\n"
      "0 1\n";
  expect_fanned_pyramid(parse_mesh_ply(text, "poly.ply"));
}

TEST(CoreMeshPly, PointsOnlyIsAValidPlyButNotAMesh) {
  const std::string text = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                           "property float z\nend_header\n0 0 0\n";
  EXPECT_EQ(parse_mesh_ply(text, "points.ply").vertex_count(), 1u);
  TG_EXPECT_THROW_WITH(parse_mesh(text, "points.ply"), InputError, "points.ply: empty mesh");
}

TEST(CoreOff, ReadsCommentsCountVariantsPolygonsAndColours) {
  const std::string text =
      "# a comment before the keyword\n"
      "OFF\n"
      "# counts on their own line\n"
      "5 2 0\n"
      "0 0 0\n1 0 0   # trailing comment\n\n1 1 0\n0 1 0\n0.5 0.5 1.0\n"
      "4 0 3 2 1 255 0 0\n"
      "3 0 1 4 0.5 0.5 0.5 1.0\n";
  const TriangleMesh mesh = parse_mesh(text, "pyramid.off");
  ASSERT_NO_FATAL_FAILURE(expect_fanned_pyramid(mesh));
  EXPECT_EQ(mesh.vertices[4], Eigen::Vector3d(0.5, 0.5, 1.0));

  const TriangleMesh same_line = parse_mesh("OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "one.off");
  EXPECT_EQ(same_line.triangle_count(), 1u);
  const TriangleMesh two_counts = parse_mesh("COFF\n3 1\n0 0 0 9 9 9 9\n1 0 0 9 9 9 9\n0 1 0 9 9 9 9\n3 0 1 2\n", "c.off");
  EXPECT_EQ(two_counts.vertices[1], Eigen::Vector3d(1, 0, 0));
}

TEST(CoreOff, CubeFromTextIsOutward) {
  std::string text = "OFF\n8 12 0\n";
  const TriangleMesh cube = unit_cube();
  for (const auto& v : cube.vertices) text += std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
  for (const auto& t : cube.triangles) text += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  const TriangleMesh read = parse_mesh(text, "cube.off");
  EXPECT_EQ(read.vertices, cube.vertices);
  EXPECT_EQ(read.triangles, cube.triangles);
  expect_outward(read);
}

std::string binary_stl(const TriangleMesh& mesh, const char* header_text) {
  std::string bytes(80, ' ');
  std::memcpy(bytes.data(), header_text, std::strlen(header_text));
  const auto count = static_cast<std::uint32_t>(mesh.triangle_count());
  bytes.append(reinterpret_cast<const char*>(&count), 4);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    float values[12];
    const Eigen::Vector3d n = triangle_normal(mesh, t);
    for (int k = 0; k < 3; ++k) values[k] = static_cast<float>(n[k]);
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < 3; ++k) values[3 + 3 * c + k] = static_cast<float>(mesh.vertices[mesh.triangles[t][c]][k]);
    }
    bytes.append(reinterpret_cast<const char*>(values), sizeof values);
    bytes.append(2, '\0');
  }
  return bytes;
}

std::string ascii_stl(const TriangleMesh& mesh) {
  std::string text = "solid cube\n";
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    text += "  facet normal 0 0 0\n    outer loop\n";
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d& v = mesh.vertices[mesh.triangles[t][c]];
      text += "      vertex " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
    }
    text += "    endloop\n  endfacet\n";
  }
  return text + "endsolid cube\n";
}

// STL repeats the corners: reading merges them back into the cube's 8
// vertices (in order of first appearance), with the same triangles.
void expect_same_cube(const TriangleMesh& read) {
  const TriangleMesh cube = unit_cube();
  ASSERT_EQ(read.vertex_count(), 8u);
  ASSERT_EQ(read.triangle_count(), 12u);
  for (std::size_t t = 0; t < 12; ++t) {
    for (int c = 0; c < 3; ++c) EXPECT_EQ(read.vertices[read.triangles[t][c]], cube.vertices[cube.triangles[t][c]]);
  }
  EXPECT_DOUBLE_EQ(surface_area(read), 6.0);
}

TEST(CoreStl, BinaryAndAsciiMergeIdenticalVertices) {
  expect_same_cube(parse_mesh(binary_stl(unit_cube(), "binary cube"), "cube.stl"));
  // A binary file whose header starts with "solid" is still binary.
  expect_same_cube(parse_mesh(binary_stl(unit_cube(), "solid but binary"), "cube.stl"));
  expect_same_cube(parse_mesh(ascii_stl(unit_cube()), "cube.stl"));
  testing::TempFolder folder;
  testing::write_bytes(folder.file("cube.stl"), binary_stl(unit_cube(), "x"));
  expect_same_cube(read_mesh(folder.file("cube.stl")));
}

TEST(CoreStl, NegativeZeroMergesWithZero) {
  const std::string text = "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\n"
                           "endfacet\nfacet normal 0 0 1\nouter loop\nvertex -0 -0 0\nvertex 0 1 0\nvertex 1 1 0\n"
                           "endloop\nendfacet\nendsolid s\n";
  const TriangleMesh mesh = parse_mesh(text, "zero.stl");
  EXPECT_EQ(mesh.vertex_count(), 4u);
  EXPECT_EQ(mesh.triangles[1][0], 0);
}

struct MalformedMesh {
  const char* name;
  std::string source;
  std::string bytes;
  const char* expected;
};

class CoreMalformedMeshTest : public ::testing::TestWithParam<MalformedMesh> {};

TEST_P(CoreMalformedMeshTest, IsRefusedWithFileAndPlace) {
  const MalformedMesh& c = GetParam();
  TG_EXPECT_THROW_WITH(parse_mesh(c.bytes, c.source), InputError, c.source + ": " + c.expected);
}

std::string truncated_binary_stl() {
  std::string bytes = binary_stl(unit_cube(), "x");
  bytes.resize(bytes.size() - 10);
  return bytes;
}

std::string lying_binary_stl() {
  std::string bytes = binary_stl(unit_cube(), "x");
  const std::uint32_t count = 0xffffffffu;
  std::memcpy(bytes.data() + 80, &count, 4);
  return bytes;
}

std::string nan_binary_stl() {
  std::string bytes = binary_stl(unit_cube(), "x");
  const float nan = std::nanf("");
  std::memcpy(bytes.data() + 84 + 50 * 3 + 12 + 4, &nan, 4);
  return bytes;
}

const std::string kTri = "0 0 0\n1 0 0\n0 1 0\n";

INSTANTIATE_TEST_SUITE_P(CoreCases, CoreMalformedMeshTest,
    ::testing::Values(
        MalformedMesh{"unknown", "m.xyz", "0 0 0\n", "unknown mesh format"},
        MalformedMesh{"obj_index_range", "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "line 4: face corner 3: vertex index 4 out of range (3 read so far)"},
        MalformedMesh{"obj_negative_range", "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n", "line 4: face corner 3: vertex index -4 out of range"},
        MalformedMesh{"obj_forward_reference", "m.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n", "line 3: face corner 3: vertex index 3 out of range"},
        MalformedMesh{"obj_zero_index", "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "line 4: face corner 1: \"0\": \"0\" is not a vertex index"},
        MalformedMesh{"obj_nan", "m.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n", "line 2: vertex 2: non-finite coordinate"},
        MalformedMesh{"obj_word", "m.obj", "v 0 0 0\nv 1 x 0\nv 0 1 0\nf 1 2 3\n", "line 2: vertex 2: \"x\" is not a number"},
        MalformedMesh{"obj_short_vertex", "m.obj", "v 0 0\n", "line 1: expected \"v x y z\""},
        MalformedMesh{"obj_two_corners", "m.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n", "line 3: a face needs at least 3 corners, found 2"},
        MalformedMesh{"obj_texcoord_range", "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n", "line 5: face corner 2: texture coordinate index 2 out of range (1 read so far)"},
        MalformedMesh{"obj_normal_range", "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n", "line 4: face corner 1: normal index 1 out of range (0 read so far)"},
        MalformedMesh{"obj_four_parts", "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n", "line 4: face corner 1: \"1/1/1/1\" has more than three parts"},
        MalformedMesh{"obj_trailing_slash", "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1/ 2/1 3/1\n", "line 5: face corner 1: \"1/1/\": \"\" is not a normal index"},
        MalformedMesh{"obj_bad_normal", "m.obj", "vn 0 inf 1\n", "line 1: \"inf\" is not a finite number"},
        MalformedMesh{"obj_no_faces", "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\n", "empty mesh"},
        MalformedMesh{"empty_off", "m.off", "", "line 1: expected the keyword OFF"},
        MalformedMesh{"four_d", "m.off", "4OFF\n", "line 1: expected the keyword OFF"},
        MalformedMesh{"binary_off", "m.off", "OFF BINARY\n", "line 1: binary OFF"},
        MalformedMesh{"no_counts", "m.off", "OFF\n", "line 1: unexpected end of file"},
        MalformedMesh{"bad_counts", "m.off", "OFF\n3 x 0\n" + kTri, "line 2: expected non-negative"},
        MalformedMesh{"negative_counts", "m.off", "OFF\n-3 1 0\n" + kTri, "line 2: expected non-negative"},
        MalformedMesh{"lying_counts", "m.off", "OFF\n1000000000 1 0\n" + kTri + "3 0 1 2\n", "line 2: the counts 1000000000 vertices"},
        MalformedMesh{"short_vertex", "m.off", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "line 4: vertex 1: expected x y z"},
        MalformedMesh{"nan_vertex", "m.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", "line 4: vertex 1: non-finite"},
        MalformedMesh{"word_vertex", "m.off", "OFF\n3 1 0\n0 0 0\n1 one 0\n0 1 0\n3 0 1 2\n", "line 4: vertex 1: \"one\" is not a number"},
        MalformedMesh{"index_range", "m.off", "OFF\n3 1 0\n" + kTri + "3 0 1 3\n", "line 6: face 0: vertex index 3 out of range"},
        MalformedMesh{"negative_index", "m.off", "OFF\n3 1 0\n" + kTri + "3 0 -1 2\n", "line 6: face 0: vertex index -1 out of range"},
        MalformedMesh{"two_corners", "m.off", "OFF\n3 1 0\n" + kTri + "2 0 1\n", "line 6: face 0: expected a corner count of at least 3"},
        MalformedMesh{"missing_index", "m.off", "OFF\n3 1 0\n" + kTri + "4 0 1 2\n", "line 6: face 0: expected 4 vertex indices, found 3"},
        MalformedMesh{"truncated_faces", "m.off", "OFF\n3 2 0\n" + kTri + "3 0 1 2\n3 0 1", "line 7: face 1: expected 3 vertex indices, found 2"},
        MalformedMesh{"missing_faces", "m.off", "OFF\n3 2 0\n" + kTri + "3 0 1 2\n            \n", "line 7: unexpected end of file at face 1"},
        MalformedMesh{"extra_faces", "m.off", "OFF\n3 1 0\n" + kTri + "3 0 1 2\n3 0 1 2\n", "line 7: content after the last face"},
        MalformedMesh{"no_faces", "m.off", "OFF\n3 0 0\n" + kTri, "empty mesh"},
        MalformedMesh{"ply_index_range", "m.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" + kTri + "3 0 1 7\n", "face 0 (line 13): vertex index 7 out of range"},
        MalformedMesh{"ply_float_indices", "m.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar float vertex_indices\nend_header\n" + kTri + "3 0 1 2\n", "header line 8: property vertex_indices: expected a list of integer"},
        MalformedMesh{"ply_no_indices", "m.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty uchar n\nend_header\n" + kTri + "3\n", "header line 7: element face has no property vertex_indices"},
        MalformedMesh{"ply_two_corners", "m.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n" + kTri + "2 0 1\n", "face 0 (line 13): a face with 2 corners"},
        MalformedMesh{"ply_nan", "m.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 inf\n0 1 0\n3 0 1 2\n", "vertex 1 (line 11): non-finite position"},
        MalformedMesh{"ply_lying", "m.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 100000000000\nproperty list uchar int vertex_indices\nend_header\n" + std::string(36, '\0'), "header line 7: element face claims 100000000000"},
        MalformedMesh{"stl_truncated", "m.stl", truncated_binary_stl(), "byte offset 80: the header announces 12 triangles"},
        MalformedMesh{"stl_lying", "m.stl", lying_binary_stl(), "byte offset 80: the header announces 4294967295 triangles"},
        MalformedMesh{"stl_short", "m.stl", "tiny", "byte offset 0: 4 bytes are too short"},
        MalformedMesh{"stl_nan", "m.stl", nan_binary_stl(), "triangle 3 (byte offset 234): non-finite"},
        MalformedMesh{"stl_empty", "m.stl", std::string(80, ' ') + std::string(4, '\0'), "empty mesh"},
        MalformedMesh{"ascii_stl_truncated", "m.stl", ascii_stl(unit_cube()).substr(0, ascii_stl(unit_cube()).find("endfacet\n", ascii_stl(unit_cube()).find("endfacet\n") + 1) + 9), "line 15: unexpected end of file (expected \"facet normal\" or \"endsolid\")"},
        MalformedMesh{"ascii_stl_no_endsolid", "m.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n", "line 8: unexpected end of file (expected \"facet normal\" or \"endsolid\")"},
        MalformedMesh{"ascii_stl_bad_keyword", "m.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertx 1 0 0\n", "line 5: expected \"vertex x y z\""},
        MalformedMesh{"ascii_stl_two_vertices", "m.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid\n", "line 2: facet with 2 vertices"},
        MalformedMesh{"ascii_stl_nan", "m.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 nan 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid\n", "line 5: non-finite coordinate"},
        MalformedMesh{"ascii_stl_empty", "m.stl", "solid x\nendsolid x\n", "empty mesh"}),
    [](const ::testing::TestParamInfo<MalformedMesh>& info) { return std::string(info.param.name); });

// ---------------------------------------------------------------- OBJ

const std::string kObjCubeVertices =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n";

// The unit cube as six outward quads (1-based corners of unit_cube()).
const std::string kObjCubeQuads = "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";

void expect_closed_unit_cube(const TriangleMesh& mesh) {
  EXPECT_EQ(mesh.vertex_count(), 8u);
  EXPECT_EQ(mesh.triangle_count(), 12u);
  EXPECT_DOUBLE_EQ(surface_area(mesh), 6.0);
  expect_outward(mesh);
}

TEST(CoreObj, QuadsAreTriangulatedOutward) {
  expect_closed_unit_cube(parse_mesh(kObjCubeVertices + kObjCubeQuads, "cube.obj"));
}

TEST(CoreObj, NegativeIndicesCountBackFromTheLastVertex) {
  // Each face written right after its own four vertices, with -4..-1.
  std::string text;
  const std::array<std::array<int, 4>, 6> quads{{{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}};
  for (const auto& quad : quads) {
    for (int corner : quad) text += "v " + std::to_string(corner & 1) + " " + std::to_string((corner >> 1) & 1) + " " + std::to_string((corner >> 2) & 1) + "\n";
    text += "f -4 -3 -2 -1\n";
  }
  const TriangleMesh mesh = parse_mesh(text, "cube.obj");
  EXPECT_EQ(mesh.vertex_count(), 24u);  // OBJ vertices are kept as written, not merged
  EXPECT_EQ(mesh.triangle_count(), 12u);
  EXPECT_DOUBLE_EQ(surface_area(mesh), 6.0);
  expect_outward(mesh);
}

TEST(CoreObj, CornerFormsWithTextureCoordinatesAndNormals) {
  const std::string text = kObjCubeVertices + "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 -1\nvn 0 0 1\n" +
                           "f 1/1/1 3/2/1 4/3/1 2/4/1\nf 5//2 6//2 8//2 7//2\nf 1/1 2/2 6/3 5/4\n" +
                           "f 3/1 7/2 8/3 4/4\nf 1 5 7 3\nf 2/1/1 4/2/1 8/3/2 6/4/2\n";
  expect_closed_unit_cube(parse_mesh(text, "cube.obj"));
}

TEST(CoreObj, NGonsAreTriangulatedWithTheirArea) {
  // A regular hexagon (area 3 sqrt(3) / 2 for unit radius), and a concave L-shaped hexagon (area 3).
  std::string hexagon;
  for (int k = 0; k < 6; ++k) hexagon += "v " + std::to_string(std::cos(k * M_PI / 3)) + " " + std::to_string(std::sin(k * M_PI / 3)) + " 0\n";
  const TriangleMesh regular = parse_mesh(hexagon + "f 1 2 3 4 5 6\n", "hexagon.obj");
  EXPECT_EQ(regular.triangle_count(), 4u);
  EXPECT_NEAR(surface_area(regular), 3.0 * std::sqrt(3.0) / 2.0, 1e-5);
  const TriangleMesh l_shape = parse_mesh("v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 1 2 3 4 5 6\n", "l.obj");
  EXPECT_EQ(l_shape.triangle_count(), 4u);
  EXPECT_NEAR(surface_area(l_shape), 3.0, 1e-12);  // ear clipping, not a fan over the reflex corner
  for (std::size_t t = 0; t < l_shape.triangle_count(); ++t) EXPECT_GT(triangle_normal(l_shape, t).z(), 0.0);
}

TEST(CoreObj, CrlfCommentsGroupsAndMaterialsAreReadAsGeometry) {
  std::string text = "# exported\nmtllib cube.mtl\no cube\ng\ng empty_group\ns off\nusemtl red\n" + kObjCubeVertices +
                     "# the faces\ng sides\n" + kObjCubeQuads + "g\n";
  std::string crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  expect_closed_unit_cube(parse_mesh(text, "cube.obj"));
  expect_closed_unit_cube(parse_mesh(crlf, "cube.obj"));
  // Found by content too (no extension).
  expect_closed_unit_cube(parse_mesh(kObjCubeVertices + kObjCubeQuads, "cube"));
}

TEST(CoreObj, AMissingMaterialFileIsANoteNotAnError) {
  testing::TempFolder folder;
  testing::write_bytes(folder.file("cube.obj"), "mtllib missing.mtl\n" + kObjCubeVertices + kObjCubeQuads);
  ::testing::internal::CaptureStderr();
  const TriangleMesh mesh = read_mesh(folder.file("cube.obj"));
  const std::string note = ::testing::internal::GetCapturedStderr();
  expect_closed_unit_cube(mesh);
  EXPECT_NE(note.find("cube.obj: line 1: material file \"missing.mtl\" not found; ignored"), std::string::npos) << note;
  // A material file that is there gets no note.
  testing::write_bytes(folder.file("missing.mtl"), "newmtl red\n");
  ::testing::internal::CaptureStderr();
  read_mesh(folder.file("cube.obj"));
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

TEST(CoreReadMesh, MissingFileNamesIt) {
  TG_EXPECT_THROW_WITH(read_mesh("/nonexistent/box.off"), InputError, "/nonexistent/box.off: cannot read");
}

}  // namespace
}  // namespace tg
