#pragma once
// How far two meshes are apart (e.g. a simplified simulation copy from its
// original): distances from points of each mesh to the other mesh, both ways.
// The maximum over these points is a sampled, symmetric Hausdorff distance: a
// lower bound of the true one that tightens with the sample count (all
// vertices are included, where simplification errors peak).

#include <cstddef>
#include <cstdint>

#include "core/json_io.h"
#include "core/mesh.h"

namespace tg {

struct DeviationOptions {
  // Area-weighted surface samples drawn on each mesh, in addition to its vertices.
  std::size_t samples = 200000;
  // Seed of the sampling.
  std::uint64_t seed = 1;

  // Throws InputError for more than 10^8 samples.
  void check() const;
};

class OptionList;
// The one declaration of the options above (object_mesh_options.cpp).
void declare_options(OptionList& list, DeviationOptions& options);

// Distances from the points of one mesh to the other mesh (m).
struct DirectedDeviation {
  std::size_t points = 0;
  double max = 0.0;
  double mean = 0.0;
  double rms = 0.0;
};

struct MeshDeviation {
  DirectedDeviation a_to_b;   // points of the first mesh to the second
  DirectedDeviation b_to_a;
  double hausdorff() const { return a_to_b.max > b_to_a.max ? a_to_b.max : b_to_a.max; }
};

MeshDeviation measure_deviation(const TriangleMesh& a, const TriangleMesh& b, const DeviationOptions& options = {});

// {"a_to_b": {...}, "b_to_a": {...}, "hausdorff": h}
Json to_json(const MeshDeviation& deviation);

}  // namespace tg
