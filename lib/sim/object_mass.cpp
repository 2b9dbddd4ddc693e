#include "sim/object_mass.h"

#include <Eigen/Geometry>

#include "core/error.h"
#include "object_mesh/mesh_topology.h"
#include "object_mesh/simplify.h"

namespace tg {

MassProperties mass_properties(const TriangleMesh& mesh, double density) {
  // Integrals of 1, x, y, z, x^2, y^2, z^2, xy, yz, zx over the solid (Eberly,
  // "Polyhedral Mass Properties (Revisited)").
  double integral[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  auto subexpressions = [](double w0, double w1, double w2, double& f1, double& f2, double& f3, double& g0,
                           double& g1, double& g2) {
    const double temp0 = w0 + w1;
    f1 = temp0 + w2;
    const double temp1 = w0 * w0;
    const double temp2 = temp1 + w1 * temp0;
    f2 = temp2 + w2 * f1;
    f3 = w0 * temp1 + w1 * temp2 + w2 * f2;
    g0 = f2 + w0 * (f1 + w0);
    g1 = f2 + w1 * (f1 + w1);
    g2 = f2 + w2 * (f1 + w2);
  };
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& p0 = mesh.vertices[t[0]];
    const Eigen::Vector3d& p1 = mesh.vertices[t[1]];
    const Eigen::Vector3d& p2 = mesh.vertices[t[2]];
    const Eigen::Vector3d d = (p1 - p0).cross(p2 - p0);
    double f1x, f2x, f3x, g0x, g1x, g2x, f1y, f2y, f3y, g0y, g1y, g2y, f1z, f2z, f3z, g0z, g1z, g2z;
    subexpressions(p0.x(), p1.x(), p2.x(), f1x, f2x, f3x, g0x, g1x, g2x);
    subexpressions(p0.y(), p1.y(), p2.y(), f1y, f2y, f3y, g0y, g1y, g2y);
    subexpressions(p0.z(), p1.z(), p2.z(), f1z, f2z, f3z, g0z, g1z, g2z);
    integral[0] += d.x() * f1x;
    integral[1] += d.x() * f2x;
    integral[2] += d.y() * f2y;
    integral[3] += d.z() * f2z;
    integral[4] += d.x() * f3x;
    integral[5] += d.y() * f3y;
    integral[6] += d.z() * f3z;
    integral[7] += d.x() * (p0.y() * g0x + p1.y() * g1x + p2.y() * g2x);
    integral[8] += d.y() * (p0.z() * g0y + p1.z() * g1y + p2.z() * g2y);
    integral[9] += d.z() * (p0.x() * g0z + p1.x() * g1z + p2.x() * g2z);
  }
  const double scale[10] = {1.0 / 6, 1.0 / 24, 1.0 / 24, 1.0 / 24, 1.0 / 60,
                            1.0 / 60, 1.0 / 60, 1.0 / 120, 1.0 / 120, 1.0 / 120};
  for (int i = 0; i < 10; ++i) integral[i] *= scale[i];

  MassProperties result;
  result.volume = integral[0];
  if (!(result.volume > 0.0)) return result;
  result.mass = density * result.volume;
  result.com = Eigen::Vector3d(integral[1], integral[2], integral[3]) / result.volume;
  const Eigen::Vector3d& c = result.com;
  const double v = result.volume;
  const double xx = integral[4] - v * c.x() * c.x();
  const double yy = integral[5] - v * c.y() * c.y();
  const double zz = integral[6] - v * c.z() * c.z();
  const double xy = integral[7] - v * c.x() * c.y();
  const double yz = integral[8] - v * c.y() * c.z();
  const double zx = integral[9] - v * c.z() * c.x();
  result.inertia << yy + zz, -xy, -zx, -xy, zz + xx, -yz, -zx, -yz, xx + yy;
  result.inertia *= density;
  return result;
}

ObjectMass object_mass(const TriangleMesh& scaled_mesh, const SceneObject& object) {
  ObjectMass result;
  const MeshTopology topology = mesh_topology(scaled_mesh);
  if (topology.outward()) {
    result.basis = "mesh";
    result.properties = mass_properties(scaled_mesh, object.density);
  } else {
    result.basis = "convex hull";
    result.properties = mass_properties(convex_hull(scaled_mesh), object.density);
    result.warnings.push_back(object.mesh + ": " + topology_problems(topology) +
                              "; its mass, centre of mass and inertia are the convex hull's" +
                              (object.mass ? std::string(" shape, scaled to the scene's mass") : std::string(" at the scene's density")));
  }
  if (!(result.properties.mass > 0.0)) {
    throw InputError(object.mesh + ": neither the object mesh nor its convex hull encloses a volume (flat or empty), so "
                     "it cannot be a dynamic body for execution");
  }
  if (object.mass) {
    const double factor = *object.mass / result.properties.mass;
    result.properties.mass = *object.mass;
    result.properties.inertia *= factor;
  }
  return result;
}

}  // namespace tg
