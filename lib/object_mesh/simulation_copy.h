#pragma once
// The simulation copy of a large mesh (a scan of 10^4 to 10^6 triangles):
// simplified once (object_mesh/simplify.h), its deviation from the original
// measured, and both cached by content so the next run, of any tool, reads
// them back instead of simplifying again. The simplified mesh is keyed by a
// hash of the mesh (vertices and triangles, as scaled) and the target, so
// every seed shares it; its deviation also by the sampling's count and seed.
// Entries store doubles exactly, so a cached copy is the copy a fresh run
// makes, byte for byte.

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/mesh.h"

namespace tg {

struct SimulationCopy {
  TriangleMesh mesh;            // the simplified copy; the original when it could not be simplified
  double hausdorff = 0.0;       // m, sampled symmetric Hausdorff distance to the original
  bool simplified = false;
  bool from_cache = false;       // the mesh and its deviation both read from the cache
  bool mesh_from_cache = false;  // the simplified mesh read from the cache (the deviation perhaps measured)
  std::string note;             // one line for the user: what was done, the deviation, where it is cached
};

// The folder of the cache: none when $TOUCHGRASP_NO_CACHE is set (not empty),
// else $TOUCHGRASP_CACHE_DIR, else $XDG_CACHE_HOME/touchgrasp, else
// $HOME/.cache/touchgrasp; empty (no cache) when none is set.
std::string simulation_cache_directory();

// A copy of `mesh` with at most target_triangles triangles, the deviation
// measured with `deviation_seed`. A mesh that is not an oriented 2-manifold
// cannot be simplified: it is returned as it is, and the note says why.
// Cache files that cannot be written or read are skipped (the copy is then
// made afresh), never an error.
SimulationCopy simulation_copy(const TriangleMesh& mesh, std::size_t target_triangles, const std::string& source,
                               std::uint64_t deviation_seed);

// simplify_mesh(mesh, {target_triangles}, source), the same bits, read from
// the cache entry simulation_copy keeps for the same mesh and target when
// there is one, cached otherwise: for the tools that draw a large scan
// (view-run, render-scene) and would simplify it again in every call.
// InputError as simplify_mesh.
TriangleMesh cached_simplification(const TriangleMesh& mesh, std::size_t target_triangles, const std::string& source);

}  // namespace tg
