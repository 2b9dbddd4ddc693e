// Reading oriented clouds and meshes from PLY (core/ply_io.h): which vertex
// and face properties mean what, then the records through PlyDataReader.
#include <array>
#include <climits>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/file_io.h"
#include "core/ply_data_reader.h"
#include "core/ply_header.h"
#include "core/ply_io.h"

namespace tg {

namespace {

// What a vertex property of an oriented cloud means.
enum Role { kX, kY, kZ, kNx, kNy, kNz, kSensor, kStep, kRoleCount, kIgnored = kRoleCount };

int cloud_role(const std::string& name) {
  if (name == "x") return kX;
  if (name == "y") return kY;
  if (name == "z") return kZ;
  if (name == "nx" || name == "normal_x") return kNx;
  if (name == "ny" || name == "normal_y") return kNy;
  if (name == "nz" || name == "normal_z") return kNz;
  if (name == "sensor") return kSensor;
  if (name == "step") return kStep;
  return kIgnored;
}

const PlyElement& require_vertex_element(const PlyHeader& header, const std::string& source, const char* what_needs) {
  const PlyElement* vertex = find_element(header, "vertex", source);
  if (!vertex) {
    throw InputError(source + ": header: no vertex element (" + std::string(what_needs) + " needs element vertex)");
  }
  return *vertex;
}

void require_xyz(const PlyElement& vertex, const bool (&present)[3], const std::string& source) {
  for (int axis = kX; axis <= kZ; ++axis) {
    if (!present[axis]) {
      throw InputError(source + ": header line " + std::to_string(vertex.header_line) +
                       ": element vertex has no property " + "xyz"[axis] + " (x, y and z are required)");
    }
  }
}

// ------------------------------------------------------------ cloud

// The role of each vertex property (cloud_role), checked: types, no role
// given twice, x y z present, normals all or none.
struct CloudLayout {
  std::vector<int> roles;  // per vertex property
  std::array<bool, kRoleCount> present{};
  bool has_normals() const { return present[kNx]; }
};

CloudLayout cloud_layout(const PlyElement& vertex, const std::string& source) {
  CloudLayout layout;
  for (const PlyProperty& property : vertex.properties) {
    const int role = cloud_role(property.name);
    if (role != kIgnored) {
      if (layout.present[role]) fail_property(source, property, "given twice (nx and normal_x name the same value)");
      layout.present[role] = true;
      if (role == kSensor || role == kStep) {
        require_integer_scalar(source, property);
      } else {
        require_float_scalar(source, property);
      }
    }
    layout.roles.push_back(role);
  }
  require_xyz(vertex, {layout.present[kX], layout.present[kY], layout.present[kZ]}, source);
  const int normal_count = int(layout.present[kNx]) + int(layout.present[kNy]) + int(layout.present[kNz]);
  if (normal_count != 0 && normal_count != 3) {
    throw InputError(source + ": header line " + std::to_string(vertex.header_line) + ": element vertex has " +
                     std::to_string(normal_count) +
                     " of the 3 normal properties (nx ny nz or normal_x normal_y normal_z: all or none)");
  }
  return layout;
}

// One vertex record of the cloud, checked and appended.
void read_cloud_vertex(PlyDataReader& reader, const PlyElement& vertex, const CloudLayout& layout,
                       OrientedCloud& cloud) {
  double values[kRoleCount] = {};
  for (std::size_t p = 0; p < vertex.properties.size(); ++p) {
    const double value = read_or_skip(reader, vertex.properties[p]);
    if (layout.roles[p] != kIgnored) values[layout.roles[p]] = value;
  }
  reader.end_record();
  const Eigen::Vector3d position(values[kX], values[kY], values[kZ]);
  if (!position.allFinite()) reader.fail("non-finite position (x, y and z must be finite)");
  cloud.positions.push_back(position);
  if (layout.has_normals()) {
    const Eigen::Vector3d normal(values[kNx], values[kNy], values[kNz]);
    if (!normal.allFinite()) reader.fail("non-finite normal");
    cloud.normals.push_back(normal);
  }
  if (layout.present[kSensor]) {
    const double sensor = values[kSensor];
    if (sensor < 0 || sensor >= kSensorCount) {
      reader.fail("sensor " + std::to_string(static_cast<long long>(sensor)) + " is not a sensor (expected 0..5: " +
                  "thumb index middle ring pinkie palm)");
    }
    cloud.sensors.push_back(static_cast<std::uint8_t>(sensor));
  }
  if (layout.present[kStep]) {
    const double step = values[kStep];
    if (step < 0) reader.fail("negative step " + std::to_string(static_cast<long long>(step)));
    cloud.steps.push_back(static_cast<std::uint32_t>(step));
  }
}

// ------------------------------------------------------------- mesh

// Per vertex property: the axis it holds (0 x, 1 y, 2 z), or -1; x y z checked.
std::vector<int> mesh_vertex_axes(const PlyElement& vertex, const std::string& source) {
  std::vector<int> axes;
  bool present[3] = {false, false, false};
  for (const PlyProperty& property : vertex.properties) {
    const int role = cloud_role(property.name);
    const int axis = role <= kZ ? role : -1;
    if (axis >= 0) {
      require_float_scalar(source, property);
      present[axis] = true;
    }
    axes.push_back(axis);
  }
  require_xyz(vertex, present, source);
  return axes;
}

// The index of the face's vertex index list among its properties.
int face_index_property(const PlyElement& face, const std::string& source) {
  int index_property = -1;
  for (std::size_t p = 0; p < face.properties.size(); ++p) {
    const PlyProperty& property = face.properties[p];
    if (property.name != "vertex_indices" && property.name != "vertex_index") continue;
    if (!property.is_list || !ply_type_is_integer(property.type)) {
      fail_property(source, property, "expected a list of integer vertex indices");
    }
    if (index_property >= 0) fail_property(source, property, "a second vertex index list");
    index_property = static_cast<int>(p);
  }
  if (index_property < 0) {
    throw InputError(source + ": header line " + std::to_string(face.header_line) +
                     ": element face has no property vertex_indices");
  }
  return index_property;
}

void read_mesh_vertex(PlyDataReader& reader, const PlyElement& vertex, const std::vector<int>& axes,
                      TriangleMesh& mesh) {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  for (std::size_t p = 0; p < vertex.properties.size(); ++p) {
    const double value = read_or_skip(reader, vertex.properties[p]);
    if (axes[p] >= 0) position[axes[p]] = value;
  }
  reader.end_record();
  if (!position.allFinite()) reader.fail("non-finite position (x, y and z must be finite)");
  mesh.vertices.push_back(position);
}

// One face record: its polygon fanned into triangles (append_triangle_fan).
// `corners` is scratch space.
void read_mesh_face(PlyDataReader& reader, const PlyElement& face, int index_property, long long vertex_count,
                    std::vector<int>& corners, TriangleMesh& mesh) {
  for (std::size_t p = 0; p < face.properties.size(); ++p) {
    const PlyProperty& property = face.properties[p];
    if (static_cast<int>(p) != index_property) {
      read_or_skip(reader, property);
      continue;
    }
    const std::uint64_t n = reader.list_count(property.count_type);
    corners.clear();
    for (std::uint64_t k = 0; k < n; ++k) {
      const auto index = static_cast<long long>(reader.scalar(property.type));
      if (index < 0 || index >= vertex_count) {
        reader.fail("vertex index " + std::to_string(index) + " out of range (the mesh has " +
                    std::to_string(vertex_count) + " vertices)");
      }
      corners.push_back(static_cast<int>(index));
    }
    if (corners.size() < 3) {
      reader.fail("a face with " + std::to_string(corners.size()) + " corners (at least 3 needed)");
    }
    append_triangle_fan(mesh, corners);
  }
  reader.end_record();
}

}  // namespace

OrientedCloud parse_cloud_ply(const std::string& bytes, const std::string& source) {
  const PlyHeader header = parse_checked_ply_header(bytes, source);
  const PlyElement& vertex = require_vertex_element(header, source, "an oriented cloud");
  const CloudLayout layout = cloud_layout(vertex, source);

  OrientedCloud cloud;
  const std::size_t count = static_cast<std::size_t>(vertex.count);  // fits: checked against the file size
  cloud.positions.reserve(count);
  if (layout.has_normals()) cloud.normals.reserve(count);
  if (layout.present[kSensor]) cloud.sensors.reserve(count);
  if (layout.present[kStep]) cloud.steps.reserve(count);

  PlyDataReader reader(bytes, header, source);
  for (const PlyElement& element : header.elements) {
    if (&element != &vertex) {
      skip_element(reader, element);
      continue;
    }
    for (std::uint64_t i = 0; i < element.count; ++i) {
      reader.begin_record(element, i);
      read_cloud_vertex(reader, element, layout, cloud);
    }
  }
  reader.finish();
  return cloud;
}

OrientedCloud read_cloud_ply(const std::string& path) { return parse_cloud_ply(read_file(path), input_name(path)); }

TriangleMesh parse_mesh_ply(const std::string& bytes, const std::string& source) {
  const PlyHeader header = parse_checked_ply_header(bytes, source);
  const PlyElement& vertex = require_vertex_element(header, source, "a mesh");
  if (vertex.count > static_cast<std::uint64_t>(INT_MAX)) {
    throw InputError(source + ": header line " + std::to_string(vertex.header_line) + ": too many vertices");
  }
  const PlyElement* face = find_element(header, "face", source);
  const std::vector<int> axes = mesh_vertex_axes(vertex, source);
  const int index_property = face ? face_index_property(*face, source) : -1;

  TriangleMesh mesh;
  const auto vertex_count = static_cast<long long>(vertex.count);
  mesh.vertices.reserve(static_cast<std::size_t>(vertex.count));
  PlyDataReader reader(bytes, header, source);
  std::vector<int> corners;
  for (const PlyElement& element : header.elements) {
    if (&element != &vertex && &element != face) {
      skip_element(reader, element);
      continue;
    }
    for (std::uint64_t i = 0; i < element.count; ++i) {
      reader.begin_record(element, i);
      if (&element == &vertex) {
        read_mesh_vertex(reader, element, axes, mesh);
      } else {
        read_mesh_face(reader, element, index_property, vertex_count, corners, mesh);
      }
    }
  }
  reader.finish();
  return mesh;
}

TriangleMesh read_mesh_ply(const std::string& path) { return parse_mesh_ply(read_file(path), input_name(path)); }

}  // namespace tg
