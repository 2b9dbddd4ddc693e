#include "object_mesh/simulation_copy.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "core/file_io.h"
#include "object_mesh/deviation.h"
#include "object_mesh/mesh_topology.h"
#include "object_mesh/simplify.h"

namespace tg {

namespace {

// Bump when the simplification or the cache layout changes: old entries are then never read.
constexpr std::uint64_t kCacheVersion = 1;
constexpr std::size_t kDeviationSamples = 20000;
constexpr char kMagic[8] = {'t', 'g', 's', 'i', 'm', 'c', 'p', '1'};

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

// The cache entry: magic, hausdorff, vertex and triangle counts, then the
// raw doubles and ints (exact, unlike a float PLY).
std::string encode(const SimulationCopy& copy) {
  std::string bytes(kMagic, sizeof kMagic);
  const auto append = [&](const void* data, std::size_t size) { bytes.append(static_cast<const char*>(data), size); };
  const std::uint64_t vertices = copy.mesh.vertex_count(), triangles = copy.mesh.triangle_count();
  append(&copy.hausdorff, sizeof copy.hausdorff);
  append(&vertices, sizeof vertices);
  append(&triangles, sizeof triangles);
  for (const Eigen::Vector3d& v : copy.mesh.vertices) append(v.data(), 3 * sizeof(double));
  for (const auto& t : copy.mesh.triangles) append(t.data(), 3 * sizeof(int));
  return bytes;
}

bool decode(const std::string& bytes, SimulationCopy& copy) {
  constexpr std::size_t header = sizeof kMagic + sizeof(double) + 2 * sizeof(std::uint64_t);
  if (bytes.size() < header || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) return false;
  std::uint64_t vertices = 0, triangles = 0;
  std::memcpy(&copy.hausdorff, bytes.data() + sizeof kMagic, sizeof(double));
  std::memcpy(&vertices, bytes.data() + sizeof kMagic + sizeof(double), sizeof vertices);
  std::memcpy(&triangles, bytes.data() + sizeof kMagic + sizeof(double) + sizeof vertices, sizeof triangles);
  if (vertices > bytes.size() || triangles > bytes.size() ||
      bytes.size() != header + vertices * 3 * sizeof(double) + triangles * 3 * sizeof(int)) {
    return false;
  }
  const char* cursor = bytes.data() + header;
  copy.mesh.vertices.resize(vertices);
  for (Eigen::Vector3d& v : copy.mesh.vertices) {
    std::memcpy(v.data(), cursor, 3 * sizeof(double));
    cursor += 3 * sizeof(double);
  }
  copy.mesh.triangles.resize(triangles);
  for (auto& t : copy.mesh.triangles) {
    std::memcpy(t.data(), cursor, 3 * sizeof(int));
    cursor += 3 * sizeof(int);
    for (int index : t) {
      if (index < 0 || static_cast<std::uint64_t>(index) >= vertices) return false;
    }
  }
  return std::isfinite(copy.hausdorff);
}

std::string describe(const SimulationCopy& copy, std::size_t original_triangles) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "simulation copy %zu -> %zu triangles, deviation (Hausdorff) %.3g mm",
                original_triangles, copy.mesh.triangle_count(), 1000.0 * copy.hausdorff);
  return buffer;
}

}  // namespace

std::string simulation_cache_directory() {
  const auto environment = [](const char* name) {
    const char* value = std::getenv(name);
    return value != nullptr && *value != '\0' ? std::string(value) : std::string();
  };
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
  Hash hash;
  hash.add(kCacheVersion);
  hash.add(static_cast<std::uint64_t>(target_triangles));
  hash.add(static_cast<std::uint64_t>(kDeviationSamples));
  hash.add(deviation_seed);
  for (const Eigen::Vector3d& v : mesh.vertices) hash.add(v.data(), 3 * sizeof(double));
  for (const auto& t : mesh.triangles) hash.add(t.data(), 3 * sizeof(int));
  const std::string folder = simulation_cache_directory();
  const std::string entry = folder.empty() ? std::string() : folder + "/simulation-copy-" + hex(hash.value()) + ".bin";

  if (!entry.empty()) {
    try {
      if (std::filesystem::exists(entry) && decode(read_file(entry), copy)) {
        copy.simplified = copy.from_cache = true;
        copy.note = source + ": " + describe(copy, mesh.triangle_count()) + " (read from the cache " + entry + ")";
        return copy;
      }
    } catch (const std::exception&) {
      // An unreadable entry is made afresh below.
    }
    copy = SimulationCopy();
  }
  SimplifyOptions simplify;
  simplify.target_triangles = target_triangles;
  copy.mesh = simplify_mesh(mesh, simplify, source);
  DeviationOptions deviation;
  deviation.samples = kDeviationSamples;
  deviation.seed = deviation_seed;
  copy.hausdorff = measure_deviation(copy.mesh, mesh, deviation).hausdorff();
  copy.simplified = true;
  copy.note = source + ": " + describe(copy, mesh.triangle_count());
  if (!entry.empty()) {
    try {
      std::filesystem::create_directories(folder);
      write_file_atomically(entry, encode(copy));  // concurrent runs write the same bytes
      copy.note += " (cached in " + entry + ")";
    } catch (const std::exception&) {
      copy.note += " (not cached: " + folder + " is not writable)";
    }
  }
  return copy;
}

}  // namespace tg
