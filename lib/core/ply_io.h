#pragma once
// PLY reading and writing for oriented clouds and triangle meshes
// (docs/formats/cloud-ply.md, docs/formats/mesh.md). Readers accept ascii and
// binary_little_endian, refuse everything else with an InputError
// "<file>: <where>: <what>" (where: "header line N", "vertex 12 (line 20)",
// "face 3 (byte offset 96)"), and never allocate more than the file could
// hold: counts are checked against the file size before anything is reserved.

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/cloud.h"
#include "core/mesh.h"

namespace tg {

enum class PlyEncoding { ascii, binary_little_endian };
// The word of the header's format line: "ascii", "binary_little_endian".
const char* ply_encoding_name(PlyEncoding encoding);

// True when the bytes start with the PLY magic line ("ply", LF or CRLF).
bool has_ply_magic(const std::string& bytes);

// What a PLY header declares, without reading the data: for tools that
// classify or describe a file (inspect, compare-outputs). The header is
// parsed by the readers' own parser, so the checks and messages are theirs.
struct PlyLayoutElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<std::string> properties;  // names, in header order
};
struct PlyLayout {
  PlyEncoding encoding = PlyEncoding::ascii;
  std::vector<PlyLayoutElement> elements;
  // The count of the first element of that name, 0 when there is none.
  std::uint64_t count(const std::string& element) const;
};
PlyLayout parse_ply_layout(const std::string& bytes, const std::string& source);

// Reads an oriented cloud: vertex properties x y z (required, float or
// double), nx ny nz or normal_x normal_y normal_z (optional, all three or
// none), sensor (integer 0..5), step (integer 0..2^32-1) (optional); other
// vertex properties and other elements (e.g. face) are read past and ignored.
// A zero-vertex cloud is valid. path "-" reads stdin.
OrientedCloud read_cloud_ply(const std::string& path);
// Same, from bytes already in memory; `source` names them in messages.
OrientedCloud parse_cloud_ply(const std::string& bytes, const std::string& source);

// Writes x y z as float, nx ny nz when present, uchar sensor and uint step when
// present, after "comment touchgrasp <version>". Ascii floats are written in
// the shortest form that reads back as the same float. Atomic (see
// core/file_io.h); path "-" writes stdout. WorkError "<file>: cannot write
// vertex N: ..." for a value a float cannot hold or a sensor beyond 5.
void write_cloud_ply(const OrientedCloud& cloud, const std::string& path,
                     PlyEncoding encoding = PlyEncoding::binary_little_endian);
std::string format_cloud_ply(const OrientedCloud& cloud, PlyEncoding encoding);

// A per-face float property written after vertex_indices (e.g. "area").
struct FaceProperty {
  std::string name;
  std::vector<double> values;  // one per triangle
};
// Per-vertex colour (uchar red green blue), for pictures of robot and object.
struct VertexColors {
  std::vector<std::array<unsigned char, 3>> rgb;  // one per vertex, or empty
};

// Reads a mesh: vertex x y z (float or double), face vertex_indices (or
// vertex_index) as a list of any integer type; polygons are fanned into
// triangles; other properties and elements are ignored. Unlike read_mesh
// (core/mesh_io.h), a mesh without faces is accepted (e.g. the surface of a
// cloud too sparse to triangulate).
TriangleMesh parse_mesh_ply(const std::string& bytes, const std::string& source);
TriangleMesh read_mesh_ply(const std::string& path);
// vertex float x y z [uchar red green blue], face list uchar int
// vertex_indices [float <name>...]. Atomic; "-" writes stdout.
void write_mesh_ply(const TriangleMesh& mesh, const std::string& path,
                    PlyEncoding encoding = PlyEncoding::binary_little_endian,
                    const std::vector<FaceProperty>& face_properties = {},
                    const VertexColors& colors = {});
std::string format_mesh_ply(const TriangleMesh& mesh, PlyEncoding encoding,
                            const std::vector<FaceProperty>& face_properties = {},
                            const VertexColors& colors = {});

}  // namespace tg
