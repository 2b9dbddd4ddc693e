#include "object_mesh/simulation_copy.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <utility>

#include "core/error.h"
#include "core/file_io.h"
#include "object_mesh/deviation.h"
#include "object_mesh/mesh_topology.h"
#include "object_mesh/simplify.h"

namespace tg {

namespace {

// Bump when the simplification or the cache layout changes: old entries are then never read.
constexpr std::uint64_t kCacheVersion = 2;
constexpr std::size_t kDeviationSamples = 20000;
constexpr char kMeshMagic[8] = {'t', 'g', 's', 'i', 'm', 'm', 's', '2'};
constexpr char kDeviationMagic[8] = {'t', 'g', 's', 'i', 'm', 'd', 'v', '2'};

// FNV-1a, 64 bit: deterministic across runs and machines of one byte order.
class Hash {
 public:
  void add(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) value_ = (value_ ^ bytes[i]) * 0x100000001b3ULL;
  }
  template <typename T>
  void add(const T& value) {
    add(&value, sizeof value);
  }
  std::uint64_t value() const { return value_; }

 private:
  std::uint64_t value_ = 0xcbf29ce484222325ULL;
};

std::string hex(std::uint64_t value) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(value));
  return buffer;
}

// The mesh entry: magic, vertex and triangle counts, then the raw doubles
// and ints (exact, unlike a float PLY). It does not depend on the
// deviation's seed, so every seed of a scene shares it.
std::string encode_mesh(const TriangleMesh& mesh) {
  std::string bytes(kMeshMagic, sizeof kMeshMagic);
  const auto append = [&](const void* data, std::size_t size) { bytes.append(static_cast<const char*>(data), size); };
  const std::uint64_t vertices = mesh.vertex_count(), triangles = mesh.triangle_count();
  append(&vertices, sizeof vertices);
  append(&triangles, sizeof triangles);
  for (const Eigen::Vector3d& v : mesh.vertices) append(v.data(), 3 * sizeof(double));
  for (const auto& t : mesh.triangles) append(t.data(), 3 * sizeof(int));
  return bytes;
}

bool decode_mesh(const std::string& bytes, TriangleMesh& mesh) {
  constexpr std::size_t header = sizeof kMeshMagic + 2 * sizeof(std::uint64_t);
  if (bytes.size() < header || std::memcmp(bytes.data(), kMeshMagic, sizeof kMeshMagic) != 0) return false;
  std::uint64_t vertices = 0, triangles = 0;
  std::memcpy(&vertices, bytes.data() + sizeof kMeshMagic, sizeof vertices);
  std::memcpy(&triangles, bytes.data() + sizeof kMeshMagic + sizeof vertices, sizeof triangles);
  if (vertices > bytes.size() || triangles > bytes.size() ||
      bytes.size() != header + vertices * 3 * sizeof(double) + triangles * 3 * sizeof(int)) {
    return false;
  }
  const char* cursor = bytes.data() + header;
  mesh.vertices.resize(vertices);
  for (Eigen::Vector3d& v : mesh.vertices) {
    std::memcpy(v.data(), cursor, 3 * sizeof(double));
    cursor += 3 * sizeof(double);
  }
  mesh.triangles.resize(triangles);
  for (auto& t : mesh.triangles) {
    std::memcpy(t.data(), cursor, 3 * sizeof(int));
    cursor += 3 * sizeof(int);
    for (int index : t) {
      if (index < 0 || static_cast<std::uint64_t>(index) >= vertices) return false;
    }
  }
  return true;
}

// The deviation entry: magic and the Hausdorff distance, exact.
std::string encode_deviation(double hausdorff) {
  std::string bytes(kDeviationMagic, sizeof kDeviationMagic);
  bytes.append(reinterpret_cast<const char*>(&hausdorff), sizeof hausdorff);
  return bytes;
}

bool decode_deviation(const std::string& bytes, double& hausdorff) {
  if (bytes.size() != sizeof kDeviationMagic + sizeof(double) ||
      std::memcmp(bytes.data(), kDeviationMagic, sizeof kDeviationMagic) != 0) {
    return false;
  }
  std::memcpy(&hausdorff, bytes.data() + sizeof kDeviationMagic, sizeof(double));
  return std::isfinite(hausdorff) && hausdorff >= 0.0;
}

// The entry's bytes when it exists and `decode` accepts them; an unreadable
// or damaged entry counts as missing (it is made afresh).
template <typename Decode>
bool read_entry(const std::string& entry, Decode decode) {
  if (entry.empty()) return false;
  try {
    return std::filesystem::exists(entry) && decode(read_file(entry));
  } catch (const std::exception&) {
    return false;
  }
}

// Writes an entry; false when the folder is not writable (the run then only
// loses the time next time, never its result). Concurrent runs write the same bytes.
bool write_entry(const std::string& folder, const std::string& entry, const std::string& bytes) {
  try {
    std::filesystem::create_directories(folder);
    write_file_atomically(entry, bytes);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

std::string describe(const SimulationCopy& copy, std::size_t original_triangles) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "simulation copy %zu -> %zu triangles, deviation (Hausdorff) %.3g mm",
                original_triangles, copy.mesh.triangle_count(), 1000.0 * copy.hausdorff);
  return buffer;
}

// The key of a simplified mesh: the mesh and the target (not the seed).
Hash simplification_key(const TriangleMesh& mesh, std::size_t target_triangles) {
  Hash key;
  key.add(kCacheVersion);
  key.add(static_cast<std::uint64_t>(target_triangles));
  for (const Eigen::Vector3d& v : mesh.vertices) key.add(v.data(), 3 * sizeof(double));
  for (const auto& t : mesh.triangles) key.add(t.data(), 3 * sizeof(int));
  return key;
}

std::string entry_path(const std::string& folder, const char* kind, const Hash& key) {
  return folder.empty() ? std::string() : folder + "/simulation-" + kind + "-" + hex(key.value()) + ".bin";
}

// The simplified mesh of `mesh`: read from its cache entry when there is
// one, else simplified and cached (written false: it could not be).
struct CachedMesh {
  TriangleMesh mesh;
  bool from_cache = false;
  bool written = false;
};
CachedMesh simplified_mesh(const TriangleMesh& mesh, std::size_t target_triangles, const std::string& source,
                           const std::string& folder, const std::string& entry) {
  CachedMesh result;
  result.from_cache = read_entry(entry, [&](const std::string& bytes) { return decode_mesh(bytes, result.mesh); });
  if (result.from_cache) return result;
  SimplifyOptions simplify;
  simplify.target_triangles = target_triangles;
  result.mesh = simplify_mesh(mesh, simplify, source);
  result.written = !folder.empty() && write_entry(folder, entry, encode_mesh(result.mesh));
  return result;
}

}  // namespace

std::string simulation_cache_directory() {
  const auto environment = [](const char* name) {
    const char* value = std::getenv(name);
    return value != nullptr && *value != '\0' ? std::string(value) : std::string();
  };
  if (!environment("TOUCHGRASP_NO_CACHE").empty()) return "";
  if (const std::string dir = environment("TOUCHGRASP_CACHE_DIR"); !dir.empty()) return dir;
  if (const std::string xdg = environment("XDG_CACHE_HOME"); !xdg.empty()) return xdg + "/touchgrasp";
  if (const std::string home = environment("HOME"); !home.empty()) return home + "/.cache/touchgrasp";
  return "";
}

SimulationCopy simulation_copy(const TriangleMesh& mesh, std::size_t target_triangles, const std::string& source,
                               std::uint64_t deviation_seed) {
  SimulationCopy copy;
  if (mesh.triangle_count() <= target_triangles) {
    copy.mesh = mesh;
    return copy;
  }
  const MeshTopology topology = mesh_topology(mesh);
  if (topology.non_manifold_edges > 0 || topology.inconsistent_edges > 0) {
    copy.mesh = mesh;
    copy.note = source + ": " + topology_problems(topology) + "; cannot be simplified, simulated with all " +
                std::to_string(mesh.triangle_count()) + " triangles";
    return copy;
  }
  // Two entries: the simplified mesh, keyed by the mesh and the target only
  // (the edge collapse, seconds for a scan, is then shared by every seed),
  // and its deviation, which also depends on the sampling's count and seed.
  const Hash mesh_key = simplification_key(mesh, target_triangles);
  Hash deviation_key = mesh_key;
  deviation_key.add(static_cast<std::uint64_t>(kDeviationSamples));
  deviation_key.add(deviation_seed);
  const std::string folder = simulation_cache_directory();
  const std::string mesh_entry = entry_path(folder, "copy", mesh_key);
  const std::string deviation_entry = entry_path(folder, "deviation", deviation_key);

  copy.simplified = true;
  CachedMesh simplified = simplified_mesh(mesh, target_triangles, source, folder, mesh_entry);
  copy.mesh = std::move(simplified.mesh);
  copy.mesh_from_cache = simplified.from_cache;
  copy.from_cache = copy.mesh_from_cache && read_entry(deviation_entry, [&](const std::string& bytes) {
                      return decode_deviation(bytes, copy.hausdorff);
                    });
  if (!copy.from_cache) {
    DeviationOptions deviation;
    deviation.samples = kDeviationSamples;
    deviation.seed = deviation_seed;
    copy.hausdorff = measure_deviation(copy.mesh, mesh, deviation).hausdorff();
  }
  copy.note = source + ": " + describe(copy, mesh.triangle_count());
  if (folder.empty()) return copy;
  if (copy.from_cache) {
    copy.note += " (read from the cache " + mesh_entry + ")";
    return copy;
  }
  const bool written = (copy.mesh_from_cache || simplified.written) &&
                       write_entry(folder, deviation_entry, encode_deviation(copy.hausdorff));
  if (!written) {
    copy.note += " (not cached: " + folder + " is not writable)";
  } else if (copy.mesh_from_cache) {
    copy.note += " (simplification read from the cache " + mesh_entry + ", deviation cached)";
  } else {
    copy.note += " (cached in " + mesh_entry + ")";
  }
  return copy;
}

TriangleMesh cached_simplification(const TriangleMesh& mesh, std::size_t target_triangles, const std::string& source) {
  SimplifyOptions simplify;
  simplify.target_triangles = target_triangles;
  simplify.check();  // as simplify_mesh, also for a mesh that needs no simplification
  if (mesh.triangle_count() <= target_triangles) return mesh;
  const std::string folder = simulation_cache_directory();
  const std::string entry = entry_path(folder, "copy", simplification_key(mesh, target_triangles));
  return simplified_mesh(mesh, target_triangles, source, folder, entry).mesh;
}

}  // namespace tg
