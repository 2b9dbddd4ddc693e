#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "core/error.h"
#include "core/file_io.h"
#include "core/ply_io.h"
#include "support/expect_throw.h"
#include "support/temp_folder.h"

namespace tg {
namespace {

OrientedCloud sample_cloud(bool normals, bool sensors, bool steps) {
  OrientedCloud cloud;
  // Values that are not exact in decimal, so a lossy ascii writer shows.
  const double values[][3] = {{0.1, -0.2, 0.3}, {1.0 / 3.0, 2.0 / 7.0, -5.0 / 11.0}, {1e-7, 123.456, -0.0}, {0, 0, 0}};
  for (int i = 0; i < 4; ++i) {
    cloud.positions.emplace_back(values[i][0], values[i][1], values[i][2]);
    if (normals) cloud.normals.push_back(Eigen::Vector3d(values[i][2], values[i][0], 1.0).normalized());
    if (sensors) cloud.sensors.push_back(static_cast<std::uint8_t>(i % kSensorCount + 2 * (i == 3)));
    if (steps) cloud.steps.push_back(static_cast<std::uint32_t>(i == 3 ? 4294967295u : 17 * i));
  }
  return cloud;
}

// What a float-precision file holds for `cloud`.
// Not inlined on purpose: GCC 12.2 at -O2/-O3 (SLP vectorizer) drops the
// double -> float -> double rounding of two of three packed components
// (Eigen::Vector3d(float(a), float(b), float(c)) keeps a and b unrounded).
__attribute__((noinline)) double round_to_float(double x) { return static_cast<float>(x); }
Eigen::Vector3d as_float(const Eigen::Vector3d& v) {
  return Eigen::Vector3d(round_to_float(v.x()), round_to_float(v.y()), round_to_float(v.z()));
}

void expect_same_as_float(const OrientedCloud& written, const OrientedCloud& read) {
  ASSERT_EQ(read.size(), written.size());
  ASSERT_EQ(read.has_normals(), written.has_normals());
  ASSERT_EQ(read.has_sensors(), written.has_sensors());
  ASSERT_EQ(read.has_steps(), written.has_steps());
  for (std::size_t i = 0; i < written.size(); ++i) {
    EXPECT_EQ(read.positions[i], as_float(written.positions[i])) << "point " << i;
    if (written.has_normals()) {
      EXPECT_EQ(read.normals[i], as_float(written.normals[i])) << "normal " << i;
    }
  }
  EXPECT_EQ(read.sensors, written.sensors);
  EXPECT_EQ(read.steps, written.steps);
}

struct RoundTripCase {
  PlyEncoding encoding;
  bool normals, sensors, steps;
};

class CoreCloudRoundTrip : public ::testing::TestWithParam<RoundTripCase> {};

TEST_P(CoreCloudRoundTrip, ReadsBackWhatWasWritten) {
  const RoundTripCase c = GetParam();
  const OrientedCloud cloud = sample_cloud(c.normals, c.sensors, c.steps);
  const std::string bytes = format_cloud_ply(cloud, c.encoding);
  const OrientedCloud read = parse_cloud_ply(bytes, "round.ply");
  expect_same_as_float(cloud, read);
  // Writing what was read gives the same bytes: nothing is lost in a second trip.
  EXPECT_EQ(format_cloud_ply(read, c.encoding), bytes);
}

INSTANTIATE_TEST_SUITE_P(CoreAllEncodingsAndProperties, CoreCloudRoundTrip,
                         ::testing::Values(RoundTripCase{PlyEncoding::ascii, false, false, false},
                                           RoundTripCase{PlyEncoding::ascii, true, false, false},
                                           RoundTripCase{PlyEncoding::ascii, true, true, true},
                                           RoundTripCase{PlyEncoding::ascii, false, true, true},
                                           RoundTripCase{PlyEncoding::binary_little_endian, false, false, false},
                                           RoundTripCase{PlyEncoding::binary_little_endian, true, false, false},
                                           RoundTripCase{PlyEncoding::binary_little_endian, true, true, true},
                                           RoundTripCase{PlyEncoding::binary_little_endian, false, false, true}));

TEST(CoreCloudPly, WritesTheDocumentedHeader) {
  const std::string bytes = format_cloud_ply(sample_cloud(true, true, true), PlyEncoding::binary_little_endian);
  const std::string expected_header =
      "ply\nformat binary_little_endian 1.0\ncomment touchgrasp ";
  ASSERT_EQ(bytes.compare(0, expected_header.size(), expected_header), 0) << bytes.substr(0, 80);
  const std::string rest =
      "\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
      "property float nx\nproperty float ny\nproperty float nz\nproperty uchar sensor\nproperty uint step\n"
      "end_header\n";
  const std::size_t at = bytes.find(rest);
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(bytes.size(), at + rest.size() + 4 * (24 + 1 + 4));
}

TEST(CoreCloudPly, AsciiIsOneLinePerPointWithShortestFloats) {
  OrientedCloud cloud;
  cloud.positions = {Eigen::Vector3d(0.1, 2.0, -3.5)};
  cloud.sensors = {5};
  const std::string bytes = format_cloud_ply(cloud, PlyEncoding::ascii);
  EXPECT_NE(bytes.find("end_header\n0.1 2 -3.5 5\n"), std::string::npos) << bytes;
}

TEST(CoreCloudPly, EmptyCloudIsValid) {
  for (const PlyEncoding encoding : {PlyEncoding::ascii, PlyEncoding::binary_little_endian}) {
    const OrientedCloud read = parse_cloud_ply(format_cloud_ply(OrientedCloud{}, encoding), "empty.ply");
    EXPECT_TRUE(read.empty());
    EXPECT_FALSE(read.has_normals());
  }
}

TEST(CoreCloudPly, ReadsNormalXNamesDoublesAnyOrderAndIgnoresOtherProperties) {
  const std::string text =
      "ply\r\nformat ascii 1.0\r\ncomment from another tool\r\nobj_info whatever\r\n"
      "element vertex 2\r\n"
      "property double normal_z\r\nproperty uchar red\r\nproperty double z\r\nproperty list uchar int junk\r\n"
      "property float64 x\r\nproperty double normal_x\r\nproperty float y\r\nproperty double normal_y\r\n"
      "property int16 quality\r\n"
      "element face 1\r\nproperty list uchar int vertex_indices\r\n"
      "element camera 1\r\nproperty float view_x\r\n"
      "end_header\r\n"
      "1 255 0.30000000000000004 2 7 8 0.1 0 0.25 0 -12\r\n"
      "\r\n"
      "0 0 3 0 -1e300 1 -0.5 0 -7\r\n"
      "3 0 1 1\r\n"
      "+1.5\r\n";
  const OrientedCloud cloud = parse_cloud_ply(text, "mixed.ply");
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(cloud.positions[0], Eigen::Vector3d(0.1, 0.25, 0.30000000000000004));
  EXPECT_EQ(cloud.positions[1], Eigen::Vector3d(-1e300, double(-0.5f), 3.0));
  ASSERT_TRUE(cloud.has_normals());
  EXPECT_EQ(cloud.normals[0], Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(cloud.normals[1], Eigen::Vector3d(1, 0, 0));
  EXPECT_FALSE(cloud.has_sensors());
  EXPECT_FALSE(cloud.has_steps());
}

// Binary with every scalar type among the ignored properties, a list on the
// vertex and elements before and after it.
TEST(CoreCloudPly, BinarySkipsUnknownPropertiesAndOtherElements) {
  std::string bytes =
      "ply\nformat binary_little_endian 1.0\n"
      "element material 2\nproperty uchar a\nproperty list int uint b\n"
      "element vertex 1\nproperty char c\nproperty float x\nproperty short s\nproperty ushort us\n"
      "property float y\nproperty int i\nproperty uint u\nproperty double d\nproperty float z\n"
      "property list ushort float l\nproperty uchar sensor\nproperty int step\n"
      "element face 1\nproperty list uchar int vertex_indices\nproperty float area\n"
      "end_header\n";
  const auto put = [&bytes](const auto value) {
    char buffer[sizeof value];
    std::memcpy(buffer, &value, sizeof value);
    bytes.append(buffer, sizeof value);
  };
  // material 0: a, b = [7, 8]; material 1: a, b = []
  put(std::uint8_t(1)), put(std::int32_t(2)), put(std::uint32_t(7)), put(std::uint32_t(8));
  put(std::uint8_t(1)), put(std::int32_t(0));
  // vertex
  put(std::int8_t(-1)), put(1.25f), put(std::int16_t(-3)), put(std::uint16_t(4)), put(-2.5f), put(std::int32_t(-5)),
      put(std::uint32_t(6)), put(7.0), put(0.125f), put(std::uint16_t(2)), put(1.0f), put(2.0f), put(std::uint8_t(5)),
      put(std::int32_t(1234));
  // face
  put(std::uint8_t(3)), put(std::int32_t(0)), put(std::int32_t(0)), put(std::int32_t(0)), put(0.5f);
  const OrientedCloud cloud = parse_cloud_ply(bytes, "binary.ply");
  ASSERT_EQ(cloud.size(), 1u);
  EXPECT_EQ(cloud.positions[0], Eigen::Vector3d(1.25, -2.5, 0.125));
  EXPECT_EQ(cloud.sensors, std::vector<std::uint8_t>{5});
  EXPECT_EQ(cloud.steps, std::vector<std::uint32_t>{1234});
  EXPECT_FALSE(cloud.has_normals());
}

TEST(CoreCloudPly, WriteAndReadFileAtomically) {
  testing::TempFolder folder;
  const OrientedCloud cloud = sample_cloud(true, true, false);
  write_cloud_ply(cloud, folder.file("c.ply"));
  expect_same_as_float(cloud, read_cloud_ply(folder.file("c.ply")));
  write_cloud_ply(cloud, folder.file("a.ply"), PlyEncoding::ascii);
  expect_same_as_float(cloud, read_cloud_ply(folder.file("a.ply")));
  EXPECT_EQ(folder.entries(), (std::vector<std::string>{"a.ply", "c.ply"}));
}

TEST(CoreCloudPly, WriterRefusesValuesTheFileCannotHold) {
  testing::TempFolder folder;
  OrientedCloud cloud;
  cloud.positions = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1e39, 0, 0)};
  TG_EXPECT_THROW_WITH(write_cloud_ply(cloud, folder.file("big.ply")), WorkError, "big.ply: cannot write vertex 1");
  cloud.positions[1].x() = std::numeric_limits<double>::quiet_NaN();
  TG_EXPECT_THROW_WITH(format_cloud_ply(cloud, PlyEncoding::ascii), WorkError, "vertex 1");
  cloud.positions[1].x() = 0;
  cloud.sensors = {0, 6};
  TG_EXPECT_THROW_WITH(format_cloud_ply(cloud, PlyEncoding::ascii), WorkError, "sensor 6");
  EXPECT_TRUE(folder.entries().empty());
}

// ------------------------------------------------------------ malformed input

const std::string kAsciiHeader = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n";

struct MalformedCase {
  const char* name;
  std::string bytes;
  const char* expected;  // part of the message after "bad.ply: "
};

class CoreMalformedCloud : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(CoreMalformedCloud, IsRefusedWithFileAndPlace) {
  const MalformedCase& c = GetParam();
  TG_EXPECT_THROW_WITH(parse_cloud_ply(c.bytes, "bad.ply"), InputError, std::string("bad.ply: ") + c.expected);
}

std::string binary_cloud(std::uint32_t declared, std::uint32_t actual) {
  std::string bytes = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(declared) +
                      "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  bytes.append(12 * actual, '\0');
  return bytes;
}

INSTANTIATE_TEST_SUITE_P(CoreCases, CoreMalformedCloud,
    ::testing::Values(
        MalformedCase{"empty", "", "header line 1: expected the magic"},
        MalformedCase{"no_magic", "PLY\nformat ascii 1.0\n", "header line 1: expected the magic"},
        MalformedCase{"off_file", "OFF\n3 1 0\n", "header line 1"},
        MalformedCase{"big_endian", "ply\nformat binary_big_endian 1.0\nend_header\n", "header line 2: binary_big_endian"},
        MalformedCase{"unknown_format", "ply\nformat utf8 1.0\nend_header\n", "header line 2: unknown format"},
        MalformedCase{"bad_format_version", "ply\nformat ascii 2.0\nend_header\n", "header line 2: expected \"format"},
        MalformedCase{"no_format", "ply\nelement vertex 0\nend_header\n", "header line 2: element before the format"},
        MalformedCase{"no_end_header", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n", "header: no end_header line"},
        MalformedCase{"unknown_keyword", "ply\nformat ascii 1.0\nelemnt vertex 0\nend_header\n", "header line 3: unknown header keyword"},
        MalformedCase{"unknown_type", "ply\nformat ascii 1.0\nelement vertex 0\nproperty int64 x\nend_header\n", "header line 4: unknown property type \"int64\""},
        MalformedCase{"unknown_list_type", "ply\nformat ascii 1.0\nelement vertex 0\nproperty list uchar long x\nend_header\n", "header line 4: unknown property type \"long\""},
        MalformedCase{"float_list_count", "ply\nformat ascii 1.0\nelement vertex 0\nproperty list float int x\nend_header\n", "header line 4: list count type"},
        MalformedCase{"property_first", "ply\nformat ascii 1.0\nproperty float x\nend_header\n", "header line 3: property before any element"},
        MalformedCase{"negative_count", "ply\nformat ascii 1.0\nelement vertex -1\nend_header\n", "header line 3: element count \"-1\""},
        MalformedCase{"duplicate", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float x\nend_header\n", "header line 5: duplicate property"},
        MalformedCase{"nx_and_normal_x", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float normal_x\nproperty float ny\nproperty float nz\nend_header\n", "header line 8: property normal_x: given twice"},
        MalformedCase{"no_vertex", "ply\nformat ascii 1.0\nelement face 0\nend_header\n", "header: no vertex element"},
        MalformedCase{"missing_z", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nend_header\n", "header line 3: element vertex has no property z"},
        MalformedCase{"integer_x", "ply\nformat ascii 1.0\nelement vertex 0\nproperty int x\nproperty float y\nproperty float z\nend_header\n", "header line 4: property x: expected a float or double"},
        MalformedCase{"float_sensor", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nproperty float sensor\nend_header\n", "header line 7: property sensor: expected an integer"},
        MalformedCase{"two_normals", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\nend_header\n", "header line 3: element vertex has 2 of the 3 normal"},
        MalformedCase{"too_few_values", kAsciiHeader + "1.5 2.5 3.5\n4 5\n", "vertex 1 (line 9): too few values"},
        MalformedCase{"too_many_values", kAsciiHeader + "1 2 3\n4 5 6 7\n", "vertex 1 (line 9): more values on the line"},
        MalformedCase{"too_few_records", kAsciiHeader + "1.25 2.25 3.25\n", "vertex 1 (line 9): unexpected end of data"},
        MalformedCase{"extra_records", kAsciiHeader + "1 2 3\n4 5 6\n7 8 9\n", "line 10: data after the last element"},
        MalformedCase{"not_a_number", kAsciiHeader + "1 2 3\n4 five 6\n", "vertex 1 (line 9): \"five\" is not a float"},
        MalformedCase{"nan", kAsciiHeader + "1 2 3\n4 nan 6\n", "vertex 1 (line 9): non-finite position"},
        MalformedCase{"inf", kAsciiHeader + "1 2 inf\n4 5 6\n", "vertex 0 (line 8): non-finite position"},
        MalformedCase{"float_overflow", kAsciiHeader + "1 2 1e39\n4 5 6\n", "vertex 0 (line 8): \"1e39\" is not a float"},
        MalformedCase{"nan_normal", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\nproperty float nz\nend_header\n0 0 0 0 nan 1\n", "vertex 0 (line 11): non-finite normal"},
        MalformedCase{"sensor_range", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nproperty uchar sensor\nend_header\n0 0 0 6\n", "vertex 0 (line 9): sensor 6 is not a sensor"},
        MalformedCase{"uchar_range", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nproperty uchar sensor\nend_header\n0 0 0 256\n", "vertex 0 (line 9): \"256\" is not a whole number in [0, 255]"},
        MalformedCase{"negative_step", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nproperty int step\nend_header\n0 0 0 -3\n", "vertex 0 (line 9): negative step"},
        MalformedCase{"binary_truncated", "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nproperty list uchar float junk\nend_header\n" + std::string(12, '\0') + "\x03" + std::string(8, '\0'), "vertex 0 (byte offset "},
        MalformedCase{"binary_trailing", binary_cloud(2, 3), "byte offset 139: 12 bytes after the last element"},
        MalformedCase{"binary_short_header_count", binary_cloud(4, 2), "header line 3: element vertex claims 4 records"},
        MalformedCase{"lying_huge_count", binary_cloud(0, 1).replace(binary_cloud(0, 1).find("vertex 0"), 8, "vertex 1000000000000"), "header line 3: element vertex claims 1000000000000 records"},
        MalformedCase{"lying_ascii_count", "ply\nformat ascii 1.0\nelement vertex 18446744073709551615\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n", "header line 3: element vertex claims 18446744073709551615"},
        MalformedCase{"count_overflow", "ply\nformat ascii 1.0\nelement vertex 18446744073709551616\nend_header\n", "header line 3: element count"},
        MalformedCase{"lying_face_count", "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nelement face 999999999\nproperty list uchar int vertex_indices\nend_header\n", "header line 7: element face claims 999999999"},
        MalformedCase{"lying_list_length", "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nproperty list uint float junk\nend_header\n" + std::string(12, '\0') + std::string("\xff\xff\xff\xff", 4) + std::string(8, '\0'), "vertex 0 (byte offset"}),
    [](const ::testing::TestParamInfo<MalformedCase>& info) { return std::string(info.param.name); });

TEST(CoreCloudPly, HugeLyingCountIsRefusedBeforeAllocating) {
  // 10^12 points of 24 bytes would be 24 TB: reaching the size check (and
  // not std::bad_alloc or the OOM killer) is the point of this test.
  std::string bytes = "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty double x\n"
                      "property double y\nproperty double z\nproperty double nx\nproperty double ny\n"
                      "property double nz\nend_header\n";
  bytes.append(48 * 1000, '\0');
  TG_EXPECT_THROW_WITH(parse_cloud_ply(bytes, "huge.ply"), InputError, "huge.ply: header line 3: element vertex claims");
}

TEST(CoreCloudPly, MissingFileNamesTheFile) {
  TG_EXPECT_THROW_WITH(read_cloud_ply("/nonexistent/folder/cloud.ply"), InputError,
                       "/nonexistent/folder/cloud.ply: cannot read");
}

}  // namespace
}  // namespace tg
