#pragma once
// Area-weighted random points on a triangle mesh with the mesh's true outward
// normals (the face normal of the triangle each point lies on), optionally
// disturbed like a real tactile sensor would report them. Used to make test
// clouds (tools/sample-surface) and to measure mesh deviations.

#include <cstddef>
#include <vector>

#include "core/cloud.h"
#include "core/mesh.h"
#include "core/random.h"

namespace tg {

struct SurfaceSamplingOptions {
  // Number of points drawn.
  std::size_t count = 1000;
  // Standard deviation (m) of a Gaussian offset of each point ALONG ITS TRUE
  // NORMAL (a depth error: the point leaves the surface, it does not slide
  // along it). 0 = exact surface points.
  double position_noise = 0.0;
  // Standard deviation (degrees) of the tilt of each normal: the normal is
  // rotated by |g| degrees, g ~ N(0, normal_noise_deg^2), about an axis drawn
  // uniformly in the tangent plane. 0 = exact face normals.
  double normal_noise_deg = 0.0;

  // Throws InputError for a negative or non-finite noise or a count of zero.
  void check() const;
};

class OptionList;
// The one declaration of the options above (object_mesh_options.cpp).
void declare_options(OptionList& list, SurfaceSamplingOptions& options);

struct SurfaceSamples {
  OrientedCloud cloud;             // positions and unit normals, in the mesh frame
  std::vector<int> triangles;      // triangle each point was drawn on, one per point
};

// Draws options.count points. Each point lies on a triangle chosen with
// probability proportional to its area, uniformly within it (the square-root
// barycentric map). Positions are drawn first for all points, noise after,
// so a run with noise perturbs exactly the points of the same run without.
// Throws InputError naming `source` when the mesh has no area.
SurfaceSamples sample_surface(const TriangleMesh& mesh, const SurfaceSamplingOptions& options, Random& random,
                              const std::string& source = "mesh");

// Rotates unit vector `normal` by `angle` (rad) about the unit `axis`, which
// must be perpendicular to it (Rodrigues for the perpendicular case).
Eigen::Vector3d tilt_normal(const Eigen::Vector3d& normal, const Eigen::Vector3d& axis, double angle);

}  // namespace tg
