#include "compare/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <unordered_map>

#include "core/error.h"
#include "core/file_io.h"
#include "core/mesh_io.h"
#include "core/option_list.h"
#include "core/ply_io.h"

namespace tg {

namespace {

// The shortest text that reads back as the same double (4.0512, not 4.0511999999999997).
std::string exact_number_text(double value) {
  char buffer[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

std::string vector_text(const Eigen::Vector3d& v) {
  return "(" + exact_number_text(v.x()) + ", " + exact_number_text(v.y()) + ", " + exact_number_text(v.z()) + ")";
}

// Collects differences: counts them all, keeps the first few.
class Differences {
 public:
  Differences(CompareKind kind, std::size_t keep) : keep_(keep) { result_.kind = kind; }
  void add(const std::string& where, const std::string& what) {
    ++result_.difference_count;
    if (result_.differences.size() < keep_) result_.differences.push_back(where + ": " + what);
  }
  bool any() const { return result_.difference_count > 0; }
  // True once further differences are only counted, not kept.
  bool full() const { return result_.differences.size() >= keep_; }
  Comparison take() { return std::move(result_); }

 private:
  std::size_t keep_;
  Comparison result_;
};

// Cell of a uniform hash grid over point positions.
struct CellKey {
  std::int64_t x, y, z;
  bool operator==(const CellKey& other) const { return x == other.x && y == other.y && z == other.z; }
};
struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(k.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(k.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};

class PointGrid {
 public:
  PointGrid(const std::vector<Eigen::Vector3d>& points, double cell) : points_(points), cell_(cell) {
    for (std::size_t i = 0; i < points.size(); ++i) cells_[key(points[i])].push_back(i);
  }
  // Indices of points in the 27 cells around p (a superset of those within one cell size).
  template <typename Visit>
  void visit_near(const Eigen::Vector3d& p, Visit visit) const {
    const CellKey center = key(p);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto found = cells_.find({center.x + dx, center.y + dy, center.z + dz});
          if (found == cells_.end()) continue;
          for (std::size_t i : found->second) visit(i);
        }
  }

 private:
  CellKey key(const Eigen::Vector3d& p) const {
    return {static_cast<std::int64_t>(std::floor(p.x() / cell_)), static_cast<std::int64_t>(std::floor(p.y() / cell_)),
            static_cast<std::int64_t>(std::floor(p.z() / cell_))};
  }
  const std::vector<Eigen::Vector3d>& points_;
  double cell_;
  std::unordered_map<CellKey, std::vector<std::size_t>, CellHash> cells_;
};

// What differs between golden point g and actual point a besides position ("" = nothing).
std::string point_property_difference(const OrientedCloud& golden, std::size_t g, const OrientedCloud& actual,
                                      std::size_t a, const CompareOptions& options) {
  if (golden.has_normals()) {
    const double d = (golden.normals[g] - actual.normals[a]).norm();
    if (!(d <= options.tolerance_normal))
      return "normal " + vector_text(golden.normals[g]) + " vs " + vector_text(actual.normals[a]) + " (distance " +
             exact_number_text(d) + " > " + exact_number_text(options.tolerance_normal) + ")";
  }
  if (golden.has_sensors() && golden.sensors[g] != actual.sensors[a])
    return "sensor " + std::to_string(golden.sensors[g]) + " vs " + std::to_string(actual.sensors[a]);
  if (golden.has_steps() && golden.steps[g] != actual.steps[a])
    return "step " + std::to_string(golden.steps[g]) + " vs " + std::to_string(actual.steps[a]);
  return "";
}

// --- JSON -------------------------------------------------------------------

std::vector<std::string> split_pointer(const std::string& pointer) {
  std::vector<std::string> tokens;
  if (pointer.empty()) return tokens;
  std::size_t start = 1;
  while (true) {
    const std::size_t slash = pointer.find('/', start);
    std::string token = pointer.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    // RFC 6901 unescaping: ~1 is '/', ~0 is '~'.
    std::string unescaped;
    for (std::size_t i = 0; i < token.size(); ++i) {
      if (token[i] == '~' && i + 1 < token.size() && (token[i + 1] == '0' || token[i + 1] == '1')) {
        unescaped += token[i + 1] == '0' ? '~' : '/';
        ++i;
      } else {
        unescaped += token[i];
      }
    }
    tokens.push_back(unescaped);
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return tokens;
}

std::string escape_token(const std::string& token) {
  std::string escaped;
  for (char c : token) {
    if (c == '~')
      escaped += "~0";
    else if (c == '/')
      escaped += "~1";
    else
      escaped += c;
  }
  return escaped;
}

class JsonComparer {
 public:
  JsonComparer(const CompareOptions& options, Differences& differences)
      : options_(options), differences_(differences) {
    for (const std::string& pointer : options.ignore) ignore_.push_back(split_pointer(pointer));
  }

  void compare(const Json& golden, const Json& actual, std::vector<std::string>& path) {
    if (ignored(path)) return;
    const std::string where = pointer(path);
    if (golden.is_number() && actual.is_number()) {
      compare_numbers(golden, actual, where);
      return;
    }
    if (golden.type() != actual.type()) {
      differences_.add(where, std::string("type ") + golden.type_name() + " vs " + actual.type_name());
      return;
    }
    if (golden.is_object()) {
      for (auto it = golden.begin(); it != golden.end(); ++it) {
        path.push_back(it.key());
        if (!actual.contains(it.key())) {
          if (!ignored(path)) differences_.add(pointer(path), "missing key in actual");
        } else {
          compare(*it, actual.at(it.key()), path);
        }
        path.pop_back();
      }
      for (auto it = actual.begin(); it != actual.end(); ++it) {
        if (golden.contains(it.key())) continue;
        path.push_back(it.key());
        if (!ignored(path)) differences_.add(pointer(path), "unexpected key in actual");
        path.pop_back();
      }
    } else if (golden.is_array()) {
      if (golden.size() != actual.size()) {
        differences_.add(where, "array length " + std::to_string(golden.size()) + " vs " + std::to_string(actual.size()));
        return;
      }
      for (std::size_t i = 0; i < golden.size(); ++i) {
        path.push_back(std::to_string(i));
        compare(golden[i], actual[i], path);
        path.pop_back();
      }
    } else if (golden != actual) {
      differences_.add(where, golden.dump() + " vs " + actual.dump());
    }
  }

 private:
  void compare_numbers(const Json& golden, const Json& actual, const std::string& where) {
    const bool integers = !golden.is_number_float() && !actual.is_number_float();
    if (integers) {
      // Counts, ids, steps: any change is a difference.
      if (golden != actual) differences_.add(where, golden.dump() + " vs " + actual.dump());
      return;
    }
    const double g = golden.get<double>();
    const double a = actual.get<double>();
    const double allowed = options_.tolerance_absolute + options_.tolerance_relative * std::max(std::abs(g), std::abs(a));
    if (!(std::abs(g - a) <= allowed))
      differences_.add(where, exact_number_text(g) + " vs " + exact_number_text(a) + " (difference " + exact_number_text(std::abs(g - a)) +
                                  " > " + exact_number_text(allowed) + ")");
  }

  bool ignored(const std::vector<std::string>& path) const {
    for (const auto& pattern : ignore_) {
      // A pattern ignores the field it names and everything below it.
      if (pattern.size() > path.size()) continue;
      bool match = true;
      for (std::size_t i = 0; i < pattern.size() && match; ++i) match = pattern[i] == "*" || pattern[i] == path[i];
      if (match) return true;
    }
    return false;
  }

  static std::string pointer(const std::vector<std::string>& path) {
    if (path.empty()) return "/";
    std::string text;
    for (const std::string& token : path) text += "/" + escape_token(token);
    return text;
  }

  const CompareOptions& options_;
  Differences& differences_;
  std::vector<std::vector<std::string>> ignore_;
};

}  // namespace

const char* compare_kind_name(CompareKind kind) {
  switch (kind) {
    case CompareKind::cloud: return "PLY cloud";
    case CompareKind::mesh: return "mesh";
    case CompareKind::json: return "JSON";
    case CompareKind::bytes: return "file";
  }
  return "file";
}

void declare_options(OptionList& list, CompareOptions& o) {
  list.add("--tolerance-position", o.tolerance_position,
           "largest distance (m) between a golden point or vertex and its match")
      .non_negative();
  list.add("--tolerance-normal", o.tolerance_normal, "largest distance between matched unit normals (about radians)")
      .non_negative();
  list.add("--tolerance-relative", o.tolerance_relative, "JSON numbers with a fraction: relative tolerance")
      .non_negative();
  list.add("--tolerance-absolute", o.tolerance_absolute, "JSON numbers with a fraction: absolute tolerance")
      .non_negative();
  list.add("--ordered", o.ordered, "clouds: compare point i with point i (default: nearest-neighbour matching)").flag();
  // --ignore (several values) is registered by compare-outputs itself.
  list.add("--max-differences", o.max_differences, "differences listed on stderr");
}

void CompareOptions::check() const {
  check_declared(*this, "compare options");
  for (const std::string& pointer : ignore) {
    if (pointer.empty() || pointer[0] != '/') {
      throw InputError("option --ignore: must be a JSON pointer starting with '/', got " + pointer);
    }
  }
}

CompareKind detect_kind(const std::string& bytes, const std::string& path) {
  if (has_ply_magic(bytes)) return parse_ply_layout(bytes, path).count("face") > 0 ? CompareKind::mesh : CompareKind::cloud;
  if (bytes.compare(0, 3, "OFF") == 0 || lower_extension(path) == "off" || lower_extension(path) == "stl")
    return CompareKind::mesh;
  const std::size_t first = bytes.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && (bytes[first] == '{' || bytes[first] == '[')) return CompareKind::json;
  return CompareKind::bytes;
}

Comparison compare_clouds(const OrientedCloud& golden, const OrientedCloud& actual, const CompareOptions& options) {
  Differences differences(CompareKind::cloud, options.max_differences);
  // Counts and properties first: past a mismatch there, per-point reports are noise.
  if (golden.size() != actual.size())
    differences.add("point count", std::to_string(golden.size()) + " vs " + std::to_string(actual.size()));
  const auto property = [&](const char* name, bool g, bool a) {
    if (g != a)
      differences.add(std::string("property ") + name,
                      std::string(g ? "present" : "absent") + " vs " + (a ? "present" : "absent"));
  };
  property("normals", golden.has_normals(), actual.has_normals());
  property("sensor", golden.has_sensors(), actual.has_sensors());
  property("step", golden.has_steps(), actual.has_steps());
  if (differences.any()) return differences.take();

  if (options.ordered) {
    for (std::size_t i = 0; i < golden.size(); ++i) {
      const double d = (golden.positions[i] - actual.positions[i]).norm();
      if (!(d <= options.tolerance_position)) {
        differences.add("point " + std::to_string(i),
                        "position " + vector_text(golden.positions[i]) + " vs " + vector_text(actual.positions[i]) +
                            " (distance " + exact_number_text(d) + " > " + exact_number_text(options.tolerance_position) + ")");
        continue;
      }
      const std::string other = point_property_difference(golden, i, actual, i, options);
      if (!other.empty()) differences.add("point " + std::to_string(i), other);
    }
    return differences.take();
  }

  // Order-insensitive: each golden point takes the nearest unused actual point
  // within the position tolerance whose other properties match too. Greedy,
  // which is exact while points lie farther apart than the tolerance.
  const double cell = std::max(options.tolerance_position, 1e-12);
  const PointGrid grid(actual.positions, cell);
  std::vector<char> used(actual.size(), 0);
  for (std::size_t g = 0; g < golden.size(); ++g) {
    const Eigen::Vector3d& p = golden.positions[g];
    std::size_t best = actual.size();
    double best_distance = std::numeric_limits<double>::infinity();
    std::size_t near = actual.size();  // nearest within tolerance regardless of properties
    double near_distance = std::numeric_limits<double>::infinity();
    grid.visit_near(p, [&](std::size_t a) {
      if (used[a]) return;
      const double d = (actual.positions[a] - p).norm();
      if (!(d <= options.tolerance_position)) return;
      if (d < near_distance || (d == near_distance && a < near)) {
        near_distance = d;
        near = a;
      }
      if (!point_property_difference(golden, g, actual, a, options).empty()) return;
      if (d < best_distance || (d == best_distance && a < best)) {
        best_distance = d;
        best = a;
      }
    });
    if (best < actual.size()) {
      used[best] = 1;
      continue;
    }
    if (near < actual.size()) {
      differences.add("point " + std::to_string(g), point_property_difference(golden, g, actual, near, options) +
                                                        " (actual point " + std::to_string(near) + ")");
      continue;
    }
    // Report how far the nearest actual point is: a brute-force search, done
    // only for the differences that are kept for the report.
    std::string what = "position " + vector_text(p) + " has no actual point within " +
                       exact_number_text(options.tolerance_position);
    if (!differences.full()) {
      std::size_t nearest = 0;
      double nearest_distance = std::numeric_limits<double>::infinity();
      for (std::size_t a = 0; a < actual.size(); ++a) {
        const double d = (actual.positions[a] - p).norm();
        if (d < nearest_distance) {
          nearest_distance = d;
          nearest = a;
        }
      }
      if (!actual.empty())
        what += "; nearest is actual point " + std::to_string(nearest) + " " + vector_text(actual.positions[nearest]) +
                " at " + exact_number_text(nearest_distance);
    }
    differences.add("point " + std::to_string(g), what);
  }
  return differences.take();
}

Comparison compare_meshes(const TriangleMesh& golden, const TriangleMesh& actual, const CompareOptions& options) {
  Differences differences(CompareKind::mesh, options.max_differences);
  if (golden.vertex_count() != actual.vertex_count())
    differences.add("vertex count", std::to_string(golden.vertex_count()) + " vs " + std::to_string(actual.vertex_count()));
  if (golden.triangle_count() != actual.triangle_count())
    differences.add("face count",
                    std::to_string(golden.triangle_count()) + " vs " + std::to_string(actual.triangle_count()));
  if (differences.any()) return differences.take();
  for (std::size_t i = 0; i < golden.vertex_count(); ++i) {
    const double d = (golden.vertices[i] - actual.vertices[i]).norm();
    if (!(d <= options.tolerance_position))
      differences.add("vertex " + std::to_string(i), vector_text(golden.vertices[i]) + " vs " +
                                                         vector_text(actual.vertices[i]) + " (distance " +
                                                         exact_number_text(d) + " > " +
                                                         exact_number_text(options.tolerance_position) + ")");
  }
  for (std::size_t t = 0; t < golden.triangle_count(); ++t) {
    const auto& g = golden.triangles[t];
    const auto& a = actual.triangles[t];
    if (g != a)
      differences.add("face " + std::to_string(t), "vertices [" + std::to_string(g[0]) + " " + std::to_string(g[1]) +
                                                       " " + std::to_string(g[2]) + "] vs [" + std::to_string(a[0]) +
                                                       " " + std::to_string(a[1]) + " " + std::to_string(a[2]) + "]");
  }
  return differences.take();
}

Comparison compare_json(const Json& golden, const Json& actual, const CompareOptions& options) {
  Differences differences(CompareKind::json, options.max_differences);
  JsonComparer comparer(options, differences);
  std::vector<std::string> path;
  comparer.compare(golden, actual, path);
  return differences.take();
}

Comparison compare_bytes(const std::string& golden, const std::string& actual, const CompareOptions& options) {
  Differences differences(CompareKind::bytes, options.max_differences);
  if (golden == actual) return differences.take();
  std::size_t offset = 0;
  while (offset < golden.size() && offset < actual.size() && golden[offset] == actual[offset]) ++offset;
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(golden.begin(), golden.begin() + offset, '\n'));
  differences.add("byte " + std::to_string(offset) + " (line " + std::to_string(line) + ")",
                  "files differ (sizes " + std::to_string(golden.size()) + " and " + std::to_string(actual.size()) +
                      " bytes)");
  return differences.take();
}

Comparison compare_files(const std::string& golden_path, const std::string& actual_path, const CompareOptions& options) {
  options.check();
  const std::string golden_bytes = read_file(golden_path);
  const std::string actual_bytes = read_file(actual_path);
  const CompareKind kind = detect_kind(golden_bytes, golden_path);
  const CompareKind actual_kind = detect_kind(actual_bytes, actual_path);
  if (kind != actual_kind) {
    Differences differences(kind, options.max_differences);
    differences.add("kind", std::string(compare_kind_name(kind)) + " vs " + compare_kind_name(actual_kind));
    return differences.take();
  }
  switch (kind) {
    case CompareKind::cloud:
      return compare_clouds(parse_cloud_ply(golden_bytes, golden_path), parse_cloud_ply(actual_bytes, actual_path),
                            options);
    case CompareKind::mesh:
      return compare_meshes(parse_mesh(golden_bytes, golden_path), parse_mesh(actual_bytes, actual_path), options);
    case CompareKind::json:
      return compare_json(JsonDocument::parse_plain(golden_bytes, golden_path).json(),
                          JsonDocument::parse_plain(actual_bytes, actual_path).json(), options);
    case CompareKind::bytes:
      return compare_bytes(golden_bytes, actual_bytes, options);
  }
  return compare_bytes(golden_bytes, actual_bytes, options);
}

}  // namespace tg
