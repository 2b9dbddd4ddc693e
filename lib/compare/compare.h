#pragma once
// The golden-file comparator behind `compare-outputs` (tests/README.md): two
// files of one touchgrasp format are "the same" when their structure matches
// exactly and their numbers agree within stated tolerances.
//
//   PLY cloud   counts and properties first; then every point: position and
//               normal within tolerance, sensor and step exactly. Points are
//               matched order-insensitively (each golden point to an unused
//               actual point within tolerance, nearest first) unless `ordered`.
//   mesh        (PLY with faces, OFF, STL) vertex and triangle counts; vertex i
//               within tolerance of vertex i; triangle i the same indices.
//   JSON        same structure, keys and array lengths; strings, booleans and
//               integers exactly; numbers with a fraction within
//               |g - a| <= absolute + relative * max(|g|, |a|); fields named by
//               `ignore` (JSON pointers, `*` matching any key or index) skipped.
//   other       byte for byte.
// The kind is taken from the golden file's content.

#include <cstddef>
#include <string>
#include <vector>

#include "core/cloud.h"
#include "core/json_io.h"
#include "core/mesh.h"

namespace tg {

struct CompareOptions {
  // Largest distance (m) between a golden point or vertex and its match.
  double tolerance_position = 1e-6;
  // Largest distance between matched unit normals (about the angle in rad).
  double tolerance_normal = 1e-5;
  // JSON numbers with a fraction: relative part of the tolerance.
  double tolerance_relative = 1e-9;
  // JSON numbers with a fraction: absolute part of the tolerance.
  double tolerance_absolute = 1e-12;
  // Clouds: compare point i with point i instead of matching nearest neighbours.
  bool ordered = false;
  // JSON pointers not compared, e.g. "/timings" or "/grasps/*/planner_time".
  std::vector<std::string> ignore;
  // How many differences are kept for the report (all are counted).
  std::size_t max_differences = 10;

  // Throws InputError for a negative or non-finite tolerance, or a malformed pointer.
  void check() const;
};

class OptionList;
// The one declaration of the options above but `ignore` (compare.cpp).
void declare_options(OptionList& list, CompareOptions& options);

enum class CompareKind { cloud, mesh, json, bytes };
const char* compare_kind_name(CompareKind kind);

struct Comparison {
  CompareKind kind = CompareKind::bytes;
  std::size_t difference_count = 0;
  std::vector<std::string> differences;  // the first max_differences, "where: what"

  bool same() const { return difference_count == 0; }
};

// Reads both files (InputError names the file that cannot be read or parsed).
Comparison compare_files(const std::string& golden_path, const std::string& actual_path, const CompareOptions& options);

Comparison compare_clouds(const OrientedCloud& golden, const OrientedCloud& actual, const CompareOptions& options);
Comparison compare_meshes(const TriangleMesh& golden, const TriangleMesh& actual, const CompareOptions& options);
Comparison compare_json(const Json& golden, const Json& actual, const CompareOptions& options);
Comparison compare_bytes(const std::string& golden, const std::string& actual, const CompareOptions& options);

// What a file holds, from its content: "ply" magic with a non-empty face
// element = mesh, other PLY = cloud, OFF / STL = mesh, '{' or '[' = JSON.
// InputError (naming `path`) for a PLY file whose header cannot be parsed.
CompareKind detect_kind(const std::string& bytes, const std::string& path);

}  // namespace tg
