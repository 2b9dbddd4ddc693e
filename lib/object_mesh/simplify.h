#pragma once
// A lighter copy of a large mesh for the simulation (a static ODE trimesh of
// 75k triangles costs collision time for no visible gain): CGAL's edge-collapse
// with the Lindstrom-Turk cost and placement, whose placement is refused where
// it would flip a face normal. How far the copy moved from the original is
// measured with object_mesh/deviation.h, never assumed.

#include <cstddef>
#include <string>

#include "core/mesh.h"

namespace tg {

struct SimplifyOptions {
  // Collapse edges until the mesh has at most this many triangles (on a
  // closed mesh, triangles = 2/3 edges). A mesh already at or below it is
  // returned unchanged.
  std::size_t target_triangles = 6000;

  // Throws InputError when target_triangles < 4 (the smallest closed mesh).
  void check() const;
};

class OptionList;
// The one declaration of the options above (object_mesh_options.cpp).
void declare_options(OptionList& list, SimplifyOptions& options);

// Throws InputError naming `source` when the triangles do not form an
// oriented 2-manifold (an edge of three faces, inconsistent orientation),
// which edge collapse cannot work on. The result's vertices are renumbered
// 0..n-1 in CGAL's order; the same input always gives the same output.
TriangleMesh simplify_mesh(const TriangleMesh& mesh, const SimplifyOptions& options, const std::string& source = "mesh");

// The convex hull of the mesh's vertices, closed and outward (qhull, its
// triangulated output: the same vertices in the same order give the same
// hull, bit for bit, in every run); empty when the vertices span no volume
// (all on a plane).
// The solid that stands in for an open scan where a volume is needed.
TriangleMesh convex_hull(const TriangleMesh& mesh);

}  // namespace tg
