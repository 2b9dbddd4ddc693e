// Everything of the triangulation that does not need CGAL (CGAL lives in
// triangulation_cgal.cpp alone: it is the expensive translation unit).
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "geometry/triangulation.h"

namespace tg {

void TriangulationOptions::check() const {
  if (!(radius_ratio_bound > 0.0) || !std::isfinite(radius_ratio_bound)) {
    throw InputError("option radius-ratio-bound: must be a positive number");
  }
  if (!(beta > 0.0 && beta < 1.5707963267948966)) {
    throw InputError("option beta: must be an angle in (0, pi/2) radians");
  }
  if (!(merge_distance >= 0.0) || !std::isfinite(merge_distance)) {
    throw InputError("option merge-distance: must be >= 0 (m)");
  }
  if (!(planar_tolerance >= 0.0) || !std::isfinite(planar_tolerance)) {
    throw InputError("option planar-tolerance: must be >= 0 (m)");
  }
}

Json TriangulationOptions::to_json() const {
  return Json{{"radius_ratio_bound", radius_ratio_bound},
              {"beta", beta},
              {"merge_distance", merge_distance},
              {"planar_tolerance", planar_tolerance}};
}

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
