// The centroid of a point set's convex hull; see grasp/mass_centre.h.
#include "grasp/mass_centre.h"

#include <cmath>

#include <Eigen/Geometry>

#include "core/qhull_hull.h"

namespace tg {

std::optional<Eigen::Vector3d> hull_centroid(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) return std::nullopt;
  std::vector<coordT> coordinates;
  coordinates.reserve(points.size() * 3);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) {
    for (int k = 0; k < 3; ++k) coordinates.push_back(p(k));
    mean += p;
  }
  // The mean of the points lies inside their hull: every hull facet with it
  // spans a tetrahedron of the hull's solid, none overlapping.
  mean /= static_cast<double>(points.size());
  double volume = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for_each_hull_facet(3, coordinates, [&](const facetT& facet) {
    Eigen::Vector3d corner[3];
    int count = 0;
    vertexT* vertex;
    vertexT** vertexp;
    FOREACHvertex_(facet.vertices) {
      if (count < 3) corner[count] = Eigen::Vector3d(vertex->point[0], vertex->point[1], vertex->point[2]);
      ++count;
    }
    if (count != 3) return;
    const double tetrahedron = std::abs((corner[0] - mean).dot((corner[1] - mean).cross(corner[2] - mean))) / 6.0;
    volume += tetrahedron;
    moment += tetrahedron * (mean + corner[0] + corner[1] + corner[2]) / 4.0;
  });
  if (!(volume > 0.0)) return std::nullopt;
  return Eigen::Vector3d(moment / volume);
}

double pinch_axis_lever(const Eigen::Vector3d& grasp_centre, const Eigen::Vector3d& pinch_axis,
                        const Eigen::Vector3d& mass_centre) {
  const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(pinch_axis);
  if (across.norm() < 1e-9) return 0.0;
  return std::abs((mass_centre - grasp_centre).dot(across.normalized()));
}

}  // namespace tg
