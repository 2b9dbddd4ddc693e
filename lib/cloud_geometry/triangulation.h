#pragma once
// Triangulation of a sparse, irregular contact cloud (Sec. IV-A): large
// triangles mark sparsely explored regions, so the explorer puts attractive
// sources at the centres of the largest ones every K control steps.
//
// Algorithm: CGAL's Advancing Front Surface Reconstruction (Cohen-Steiner and
// Da, 2004) on the 3D Delaunay triangulation of the points. It interpolates
// the points (every triangle corner is a contact), needs no normals, works on
// a few dozen points, and keeps a gap between explored patches as a few large
// triangles instead of smoothing it away or dropping it — exactly the signal
// the explorer needs. Poisson or scale-space reconstruction need dense,
// evenly sampled input and would smooth or fill gaps with new vertices.
// Coplanar clouds (one face touched) get a 2D Delaunay triangulation in
// their plane instead, whose large triangles mark the same gaps. Degenerate
// input (fewer than 4 distinct points, all points on one line) gives an
// empty mesh and a reason, never an exception.

#include <cstddef>
#include <string>
#include <vector>

#include "core/cloud.h"
#include "core/json_io.h"
#include "core/mesh.h"

namespace tg {

struct TriangulationOptions {
  // Advancing front: candidates outside the beta-wedge are discarded when
  // their radius exceeds this multiple of the radius of the surface triangle
  // they would join (CGAL's radius_ratio_bound).
  double radius_ratio_bound = 5.0;
  // Advancing front: half the angle (rad) of the wedge in which only the
  // radius of a candidate triangle counts for its plausibility (CGAL's beta).
  double beta = 0.52;
  // Points closer than this (m, per axis on a grid) are merged into the first
  // of them before triangulating; 0 merges only exact duplicates.
  double merge_distance = 1e-6;
  // A cloud whose RMS distance to its best-fit plane is below this (m) is
  // coplanar and is triangulated in 2D in that plane; a cloud whose spread
  // across its main line is below it is collinear and gives no mesh.
  double planar_tolerance = 1e-5;

  // Throws InputError naming the option.
  void check() const;
  Json to_json() const;
};

class OptionList;
// The one declaration of the options above (triangulation.cpp).
void declare_options(OptionList& list, TriangulationOptions& options);

// What triangulate_cloud did.
struct TriangulationInfo {
  std::string method;           // "advancing_front", "delaunay_2d" or "none"
  std::string reason;           // why the mesh is empty; empty when it is not
  std::size_t input_points = 0;
  std::size_t distinct_points = 0;  // after merging duplicates
};

// Triangulates the cloud's positions. The mesh's vertices are the distinct
// points (first occurrence kept, in input order); unused points are outliers.
// Triangles are oriented so that their normal agrees with the mean normal of
// their corners when the cloud has normals, else so that they face away from
// the cloud's centroid. Never throws for any cloud; `options` must pass check().
TriangleMesh triangulate_cloud(const OrientedCloud& cloud, const TriangulationOptions& options,
                               TriangulationInfo* info = nullptr);

// Area of every triangle, in triangle order (the PLY "area" face property).
std::vector<double> triangle_areas(const TriangleMesh& mesh);

struct TriangleCentre {
  std::size_t triangle = 0;             // index in the mesh
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // centroid of the corners
  double area = 0.0;                    // m^2
};

// The `count` largest triangles (fewer when the mesh has fewer), by
// decreasing area, equal areas by increasing triangle index.
std::vector<TriangleCentre> largest_triangles(const TriangleMesh& mesh, std::size_t count);

// The "triangle-centres" document (docs/planning.md, "triangle-centres").
Json triangle_centres_to_json(const std::vector<TriangleCentre>& centres, const TriangleMesh& mesh,
                              const TriangulationInfo& info, const std::string& source,
                              const Json& options);

}  // namespace tg
