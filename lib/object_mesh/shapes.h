#pragma once
// Procedural hand-sized object models for the development set
// (docs/objects.md): superquadrics, rounded boxes, surfaces of revolution
// (cylinders, cones, capsules, bottles, prisms), tori and extruded L/T/U
// outlines. Every mesh is closed, manifold and outward-wound (the topology
// of a sphere, a torus or a voxel solid), centred on its bounding box, in
// metres, and modest in size (< 5000 triangles). The dimensions of a shape
// are drawn from its kind's range by a seed: the same kind and seed give
// the same mesh, byte for byte.

#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace tg {

// The kinds make_shape knows, in a fixed order (for --help and tests).
const std::vector<std::string>& shape_kinds();

// A shape of `kind` with dimensions drawn from `seed`; the description says
// which (e.g. "superquadric 0.081 x 0.064 x 0.052 m, exponents 0.3 0.3").
struct Shape {
  TriangleMesh mesh;
  std::string description;
};

// Throws InputError for an unknown kind (naming the known ones).
Shape make_shape(const std::string& kind, std::uint64_t seed);

}  // namespace tg
