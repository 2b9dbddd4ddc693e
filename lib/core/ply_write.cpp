// Writing oriented clouds and meshes as PLY (core/ply_io.h).
#include <charconv>
#include <cmath>
#include <cstring>
#include <functional>
#include <string>

#include "core/error.h"
#include "core/file_io.h"
#include "core/ply_io.h"

#ifndef TOUCHGRASP_VERSION_STRING
#error "TOUCHGRASP_VERSION_STRING must be defined by the build (lib/core/CMakeLists.txt)"
#endif

// Binary PLY values are copied with memcpy, which is only little-endian on a
// little-endian machine (every machine we build for).
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the binary PLY code assumes a little-endian host");

namespace tg {

namespace {

void append_float_ascii(std::string& out, float value) {
  // The shortest text that reads back as exactly this float.
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  TG_DEMAND(error == std::errc());
  out.append(buffer, end);
}

template <typename T>
void append_binary(std::string& out, T value) {
  char buffer[sizeof(T)];
  std::memcpy(buffer, &value, sizeof(T));
  out.append(buffer, sizeof(T));
}

// The first values of a vertex record: ascii separated by spaces, binary packed.
void append_floats(std::string& out, PlyEncoding encoding, const float* values, int count) {
  for (int k = 0; k < count; ++k) {
    if (encoding == PlyEncoding::binary_little_endian) {
      append_binary(out, values[k]);
      continue;
    }
    if (k > 0) out += ' ';
    append_float_ascii(out, values[k]);
  }
}

// Positions and normals are written as float: refuse what float cannot hold.
float finite_float(double value, const char* what, std::size_t index) {
  const auto f = static_cast<float>(value);
  if (!std::isfinite(f)) {
    throw WorkError("cannot write " + std::string(what) + " " + std::to_string(index) +
                    ": non-finite or out-of-float-range value " + std::to_string(value));
  }
  return f;
}

std::string header_start(PlyEncoding encoding) {
  std::string header = "ply\n";
  header += encoding == PlyEncoding::ascii ? "format ascii 1.0\n" : "format binary_little_endian 1.0\n";
  header += "comment touchgrasp " TOUCHGRASP_VERSION_STRING "\n";
  return header;
}

// Writes what `format` makes to `path` atomically; its WorkError names the file.
void write_formatted(const std::string& path, const std::function<std::string()>& format) {
  std::string bytes;
  try {
    bytes = format();
  } catch (const WorkError& e) {
    throw WorkError(output_name(path) + ": " + e.what());
  }
  write_file_atomically(path, bytes);
}

}  // namespace

std::string format_cloud_ply(const OrientedCloud& cloud, PlyEncoding encoding) {
  TG_DEMAND(cloud.consistent());
  const std::size_t n = cloud.size();
  std::string out = header_start(encoding);
  out += "element vertex " + std::to_string(n) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  if (cloud.has_normals()) out += "property float nx\nproperty float ny\nproperty float nz\n";
  if (cloud.has_sensors()) out += "property uchar sensor\n";
  if (cloud.has_steps()) out += "property uint step\n";
  out += "end_header\n";

  const std::size_t record_bytes = 12 + (cloud.has_normals() ? 12 : 0) + (cloud.has_sensors() ? 1 : 0) +
                                   (cloud.has_steps() ? 4 : 0);
  out.reserve(out.size() + n * (encoding == PlyEncoding::ascii ? 4 * record_bytes : record_bytes));
  for (std::size_t i = 0; i < n; ++i) {
    float values[6];
    for (int k = 0; k < 3; ++k) values[k] = finite_float(cloud.positions[i][k], "vertex", i);
    if (cloud.has_normals()) {
      for (int k = 0; k < 3; ++k) values[3 + k] = finite_float(cloud.normals[i][k], "normal of vertex", i);
    }
    if (cloud.has_sensors() && cloud.sensors[i] >= kSensorCount) {
      throw WorkError("cannot write vertex " + std::to_string(i) + ": sensor " + std::to_string(cloud.sensors[i]) +
                      " is not a sensor (0..5)");
    }
    append_floats(out, encoding, values, cloud.has_normals() ? 6 : 3);
    if (encoding == PlyEncoding::ascii) {
      if (cloud.has_sensors()) out += " " + std::to_string(cloud.sensors[i]);
      if (cloud.has_steps()) out += " " + std::to_string(cloud.steps[i]);
      out += '\n';
    } else {
      if (cloud.has_sensors()) append_binary(out, cloud.sensors[i]);
      if (cloud.has_steps()) append_binary(out, cloud.steps[i]);
    }
  }
  return out;
}

void write_cloud_ply(const OrientedCloud& cloud, const std::string& path, PlyEncoding encoding) {
  write_formatted(path, [&] { return format_cloud_ply(cloud, encoding); });
}

std::string format_mesh_ply(const TriangleMesh& mesh, PlyEncoding encoding,
                            const std::vector<FaceProperty>& face_properties, const VertexColors& colors) {
  const std::size_t vertex_count = mesh.vertices.size();
  const std::size_t triangle_count = mesh.triangles.size();
  TG_DEMAND(colors.rgb.empty() || colors.rgb.size() == vertex_count);
  for (const FaceProperty& property : face_properties) {
    TG_DEMAND(property.values.size() == triangle_count);
    TG_DEMAND(!property.name.empty() && property.name.find_first_of(" \t\n") == std::string::npos);
  }
  const bool has_colors = !colors.rgb.empty();
  std::string out = header_start(encoding);
  out += "element vertex " + std::to_string(vertex_count) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  if (has_colors) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "element face " + std::to_string(triangle_count) + "\n";
  out += "property list uchar int vertex_indices\n";
  for (const FaceProperty& property : face_properties) out += "property float " + property.name + "\n";
  out += "end_header\n";

  for (std::size_t i = 0; i < vertex_count; ++i) {
    float p[3];
    for (int k = 0; k < 3; ++k) p[k] = finite_float(mesh.vertices[i][k], "vertex", i);
    append_floats(out, encoding, p, 3);
    if (encoding == PlyEncoding::ascii) {
      if (has_colors) {
        for (int k = 0; k < 3; ++k) out += " " + std::to_string(colors.rgb[i][k]);
      }
      out += '\n';
    } else if (has_colors) {
      for (int k = 0; k < 3; ++k) append_binary(out, colors.rgb[i][k]);
    }
  }
  for (std::size_t t = 0; t < triangle_count; ++t) {
    const auto& triangle = mesh.triangles[t];
    for (const int index : triangle) {
      if (index < 0 || static_cast<std::size_t>(index) >= vertex_count) {
        throw WorkError("cannot write triangle " + std::to_string(t) + ": vertex index " + std::to_string(index) +
                        " out of range");
      }
    }
    if (encoding == PlyEncoding::ascii) {
      out += "3 " + std::to_string(triangle[0]) + " " + std::to_string(triangle[1]) + " " +
             std::to_string(triangle[2]);
      for (const FaceProperty& property : face_properties) {
        out += ' ';
        append_float_ascii(out, static_cast<float>(property.values[t]));
      }
      out += '\n';
    } else {
      append_binary(out, static_cast<std::uint8_t>(3));
      for (const int index : triangle) append_binary(out, static_cast<std::int32_t>(index));
      for (const FaceProperty& property : face_properties) {
        append_binary(out, static_cast<float>(property.values[t]));
      }
    }
  }
  return out;
}

void write_mesh_ply(const TriangleMesh& mesh, const std::string& path, PlyEncoding encoding,
                    const std::vector<FaceProperty>& face_properties, const VertexColors& colors) {
  write_formatted(path, [&] { return format_mesh_ply(mesh, encoding, face_properties, colors); });
}

}  // namespace tg
