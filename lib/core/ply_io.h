#pragma once
// PLY reading and writing for oriented clouds and triangle meshes
// (docs/formats.md). Readers accept ascii and binary_little_endian, refuse
// everything else with an InputError naming the file and the line or element,
// and never allocate more than the file could hold.

#include <string>
#include <utility>
#include <vector>

#include "core/cloud.h"
#include "core/mesh.h"

namespace tg {

enum class PlyEncoding { ascii, binary_little_endian };

// Reads an oriented cloud: vertex properties x y z (required), nx ny nz or
// normal_x normal_y normal_z (optional), sensor, step (optional); others are
// ignored. Any `face` element is ignored. path "-" reads stdin.
OrientedCloud read_cloud_ply(const std::string& path);
// Same, from bytes already in memory; `source` names them in messages.
OrientedCloud parse_cloud_ply(const std::string& bytes, const std::string& source);

// Writes x y z as float, nx ny nz when present, uchar sensor and uint step when
// present. Atomic (see core/atomic_file.h); path "-" writes stdout.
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

TriangleMesh parse_mesh_ply(const std::string& bytes, const std::string& source);
void write_mesh_ply(const TriangleMesh& mesh, const std::string& path,
                    PlyEncoding encoding = PlyEncoding::binary_little_endian,
                    const std::vector<FaceProperty>& face_properties = {},
                    const VertexColors& colors = {});
std::string format_mesh_ply(const TriangleMesh& mesh, PlyEncoding encoding,
                            const std::vector<FaceProperty>& face_properties = {},
                            const VertexColors& colors = {});

}  // namespace tg
