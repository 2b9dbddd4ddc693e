// Damaged files (cut short, bytes changed) must give an InputError, never a
// crash, a hang, another exception or a huge allocation. Run under
// -DTOUCHGRASP_SANITIZE=ON this also checks every read stays in bounds.

#include <gtest/gtest.h>

#include <cstring>

#include "core/error.h"
#include "core/json_io.h"
#include "core/mesh_io.h"
#include "core/ply_io.h"
#include "core/random.h"

namespace tg {
namespace {

OrientedCloud small_cloud() {
  Random random(5);
  OrientedCloud cloud;
  for (int i = 0; i < 6; ++i) {
    cloud.positions.push_back(Eigen::Vector3d(random.uniform(), random.uniform(), random.uniform()));
    cloud.normals.push_back(random.unit_vector());
    cloud.sensors.push_back(static_cast<std::uint8_t>(i % kSensorCount));
    cloud.steps.push_back(static_cast<std::uint32_t>(i));
  }
  return cloud;
}

TriangleMesh tetrahedron() {
  TriangleMesh mesh;
  mesh.vertices = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1)};
  mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return mesh;
}

// Parses and returns true when it succeeded, false on InputError; anything
// else fails the test.
template <typename Parse>
bool parses(const Parse& parse, const std::string& bytes) {
  try {
    parse(bytes);
    return true;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("damaged: ", 0), 0u) << e.what();
    return false;
  }
}

const auto parse_cloud = [](const std::string& bytes) { return parse_cloud_ply(bytes, "damaged"); };
const auto parse_any_mesh = [](const std::string& bytes) { return parse_mesh(bytes, "damaged"); };
const auto parse_mesh_as_ply = [](const std::string& bytes) { return parse_mesh_ply(bytes, "damaged"); };

TEST(CoreParserRobustness, EveryTruncationOfABinaryCloudIsRefused) {
  const std::string bytes = format_cloud_ply(small_cloud(), PlyEncoding::binary_little_endian);
  for (std::size_t n = 0; n < bytes.size(); ++n) EXPECT_FALSE(parses(parse_cloud, bytes.substr(0, n))) << n;
  EXPECT_TRUE(parses(parse_cloud, bytes));
}

TEST(CoreParserRobustness, EveryTruncationOfAnAsciiCloudIsSafe) {
  const std::string bytes = format_cloud_ply(small_cloud(), PlyEncoding::ascii);
  for (std::size_t n = 0; n < bytes.size(); ++n) parses(parse_cloud, bytes.substr(0, n));
}

TEST(CoreParserRobustness, EveryTruncationOfMeshFilesIsSafe) {
  const TriangleMesh mesh = tetrahedron();
  for (const PlyEncoding encoding : {PlyEncoding::ascii, PlyEncoding::binary_little_endian}) {
    const std::string bytes = format_mesh_ply(mesh, encoding, {{"area", {1, 2, 3, 4}}});
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      const bool ok = parses(parse_mesh_as_ply, bytes.substr(0, n));
      if (encoding == PlyEncoding::binary_little_endian) {
        EXPECT_FALSE(ok) << n;
      }
    }
  }
  const std::string off = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  for (std::size_t n = 0; n < off.size(); ++n) parses(parse_any_mesh, off.substr(0, n));
}

// Random byte changes, many seeds: only success or InputError.
TEST(CoreParserRobustness, RandomByteChangesAreSafe) {
  const std::vector<std::string> samples = {
      format_cloud_ply(small_cloud(), PlyEncoding::binary_little_endian),
      format_cloud_ply(small_cloud(), PlyEncoding::ascii),
      format_mesh_ply(tetrahedron(), PlyEncoding::binary_little_endian),
      format_mesh_ply(tetrahedron(), PlyEncoding::ascii),
      "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n4 1 2 3 0\n",
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n",
  };
  // Bytes that matter to the parsers: digits, separators, signs, keywords' letters, 0xff.
  const char interesting[] = "0123456789 \n\r\t-+.e#x\xff\x00";
  Random random(2024);
  for (const std::string& sample : samples) {
    for (int trial = 0; trial < 3000; ++trial) {
      std::string bytes = sample;
      const int changes = 1 + static_cast<int>(random.index(4));
      for (int c = 0; c < changes; ++c) {
        const std::size_t at = random.index(bytes.size());
        bytes[at] = random.index(2) == 0 ? static_cast<char>(random.index(256))
                                         : interesting[random.index(sizeof interesting - 1)];
      }
      parses(parse_cloud, bytes);
      parses(parse_any_mesh, bytes);
    }
  }
}

TEST(CoreParserRobustness, DamagedJsonIsAnInputError) {
  const std::string sample = R"({"format": "scene", "version": 1, "object": {"mesh": "box.off", "position": [0.4, 0, 0.2]}})";
  const char interesting[] = "{}[]\",:0123456789-.e \\";
  Random random(7);
  for (int trial = 0; trial < 5000; ++trial) {
    std::string text = sample;
    const std::size_t at = random.index(text.size());
    text[at] = random.index(2) == 0 ? static_cast<char>(random.index(256)) : interesting[random.index(sizeof interesting - 1)];
    try {
      JsonDocument::parse(text, "damaged", "scene", 1);
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("damaged: ", 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace tg
