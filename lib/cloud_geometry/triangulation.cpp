// Everything of the triangulation that does not need CGAL (CGAL lives in
// triangulation_cgal.cpp alone: it is the expensive translation unit).
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/option_list.h"
#include "cloud_geometry/triangulation.h"

namespace tg {

void declare_options(OptionList& list, TriangulationOptions& o) {
  list.add("--radius-ratio-bound", o.radius_ratio_bound,
           "advancing front: radius ratio bound of candidates outside the beta-wedge")
      .positive();
  list.add("--beta", o.beta, "advancing front: half angle of the plausibility wedge (rad)")
      .range(0.0, 1.5707963267948966, true, true);
  list.add("--merge-distance", o.merge_distance,
           "points closer than this (m, grid cell) are merged; 0 merges exact duplicates only")
      .non_negative();
  list.add("--planar-tolerance", o.planar_tolerance,
           "RMS distance (m) to the best plane below which the cloud is treated as coplanar (and spread below "
           "which it is treated as collinear)")
      .non_negative();
}

void TriangulationOptions::check() const { check_declared(*this, "triangulation options"); }

Json TriangulationOptions::to_json() const { return declared_to_json(*this); }

std::vector<double> triangle_areas(const TriangleMesh& mesh) {
  std::vector<double> areas(mesh.triangle_count());
  for (std::size_t t = 0; t < areas.size(); ++t) areas[t] = triangle_area(mesh, t);
  return areas;
}

std::vector<TriangleCentre> largest_triangles(const TriangleMesh& mesh, std::size_t count) {
  std::vector<TriangleCentre> all(mesh.triangle_count());
  for (std::size_t t = 0; t < all.size(); ++t) {
    const auto& corners = mesh.triangles[t];
    all[t].triangle = t;
    all[t].centre = (mesh.vertices[static_cast<std::size_t>(corners[0])] +
                     mesh.vertices[static_cast<std::size_t>(corners[1])] +
                     mesh.vertices[static_cast<std::size_t>(corners[2])]) / 3.0;
    all[t].area = triangle_area(mesh, t);
  }
  const std::size_t kept = std::min(count, all.size());
  std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(kept), all.end(),
                    [](const TriangleCentre& a, const TriangleCentre& b) {
                      return a.area > b.area || (a.area == b.area && a.triangle < b.triangle);
                    });
  all.resize(kept);
  return all;
}

Json triangle_centres_to_json(const std::vector<TriangleCentre>& centres, const TriangleMesh& mesh,
                              const TriangulationInfo& info, const std::string& source,
                              const Json& options) {
  Json document = make_document("triangle-centres", 1);
  document["source"] = source;
  document["options"] = options;
  document["method"] = info.method;
  document["reason"] = info.reason;
  document["input_points"] = info.input_points;
  document["distinct_points"] = info.distinct_points;
  document["mesh_triangles"] = mesh.triangle_count();
  document["mesh_area"] = surface_area(mesh);
  Json triangles = Json::array();
  for (const TriangleCentre& c : centres) {
    triangles.push_back(Json{{"triangle", c.triangle}, {"centre", tg::to_json(c.centre)}, {"area", c.area}});
  }
  document["triangles"] = std::move(triangles);
  return document;
}

}  // namespace tg
