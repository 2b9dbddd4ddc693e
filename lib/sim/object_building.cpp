// The object in the ODE world: its collision mesh (scaled, a simplified copy
// when it has too many triangles), the triangle normals the contacts use, the
// trimesh geometry, and in fixture mode its body held by the virtual fixture.
// Also the check that it starts clear of the robot.

#include <ode/ode.h>

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>
#include <type_traits>

#include "core/error.h"
#include "sim/object_mass.h"
#include "sim/sim_world.h"
#include "object_mesh/mesh_topology.h"
#include "object_mesh/simulation_copy.h"

namespace tg {

static_assert(std::is_same_v<dTriIndex, std::uint32_t>, "SimModel::object_indices holds ODE's dTriIndex");

namespace {

// Generalised winding number of `mesh` at `p` (Jacobson et al. 2013): the sum
// of the triangles' signed solid angles over 4 pi. About +-1 inside a closed
// mesh (the sign is its orientation), 0 outside; for an open mesh a fraction.
double winding_number(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  double solid_angle = 0.0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]] - p;
    const Eigen::Vector3d b = mesh.vertices[t[1]] - p;
    const Eigen::Vector3d c = mesh.vertices[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    // Van Oosterom and Strackee: tan(omega / 2) = a.(b x c) / denominator.
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    solid_angle += 2.0 * std::atan2(numerator, denominator);
  }
  return solid_angle / (4.0 * M_PI);
}

// The mesh as collided (object frame, scaled; simplified when it has more
// than max_object_triangles) and its triangle normals, outward when the mesh
// is closed.
void build_collision_mesh(SimModel& model, const TriangleMesh& mesh_in) {
  TriangleMesh mesh = mesh_in;
  for (Eigen::Vector3d& v : mesh.vertices) v *= model.scene.object.scale;
  const int max_triangles = model.options.max_object_triangles;
  if (max_triangles > 0 && static_cast<int>(mesh.triangle_count()) > max_triangles) {
    SimulationCopy copy =
        simulation_copy(mesh, static_cast<std::size_t>(max_triangles), model.scene.object.mesh, model.scene.seed);
    model.simplification_error = copy.hausdorff;
    if (!copy.note.empty()) std::fprintf(stderr, "note: %s\n", copy.note.c_str());
    mesh = std::move(copy.mesh);
  }
  model.object_mesh_O = mesh;
  model.object_triangle_normals_O.clear();
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d n =
        (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    model.object_triangle_normals_O.push_back(n.norm() > 0.0 ? Eigen::Vector3d(n.normalized())
                                                             : Eigen::Vector3d::Zero());
  }
  const MeshTopology topology = mesh_topology(mesh);
  model.object_normals_outward = topology.closed();
  if (topology.closed() && topology.signed_volume < 0.0) {
    for (Eigen::Vector3d& n : model.object_triangle_normals_O) n = -n;
  }
}

// The trimesh geometry of model.object_mesh_O, its vertices shifted by
// `offset` into the geom frame.
void build_object_geom(SimModel& model, const Eigen::Vector3d& offset) {
  const TriangleMesh& mesh = model.object_mesh_O;
  model.object_vertices.clear();
  for (const Eigen::Vector3d& v : mesh.vertices) {
    for (int k = 0; k < 3; ++k) model.object_vertices.push_back(static_cast<float>(v[k] + offset[k]));
  }
  model.object_indices.clear();
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) model.object_indices.push_back(static_cast<std::uint32_t>(t[k]));
  }
  model.object_data = dGeomTriMeshDataCreate();
  dGeomTriMeshDataBuildSingle(model.object_data, model.object_vertices.data(), 3 * sizeof(float),
                              static_cast<int>(mesh.vertex_count()), model.object_indices.data(),
                              static_cast<int>(model.object_indices.size()), 3 * sizeof(dTriIndex));
  model.object_geom = dCreateTriMesh(nullptr, model.object_data, nullptr, nullptr, nullptr);
  model.geom_info.push_back(GeomInfo{GeomKind::object, -1, -1, std::nullopt});
  dGeomSetData(model.object_geom, reinterpret_cast<void*>(model.geom_info.size()));
}

// Fixture mode: the object's body at the scene's pose, held by a fixed joint.
void build_object_body(SimModel& model, SimData& data, const MassProperties& mass, const dMatrix3 rotation) {
  model.object_body = dBodyCreate(model.world);
  dMass m;
  dMassSetZero(&m);
  const Eigen::Matrix3d& I = mass.inertia;
  dMassSetParameters(&m, mass.mass, 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
  dBodySetMass(model.object_body, &m);
  const Eigen::Vector3d com_W = model.scene.object.position + model.scene.object.orientation.toRotationMatrix() * mass.com;
  dBodySetPosition(model.object_body, com_W.x(), com_W.y(), com_W.z());
  dBodySetRotation(model.object_body, rotation);
  dBodySetAutoDisableFlag(model.object_body, 0);
  dGeomSetBody(model.object_geom, model.object_body);
  data.fixture = dJointCreateFixed(model.world, nullptr);
  dJointAttach(data.fixture, model.object_body, nullptr);
  dJointSetFixed(data.fixture);
}

}  // namespace

Eigen::Isometry3d scene_object_pose(const Scene& scene) {
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.linear() = scene.object.orientation.toRotationMatrix();
  X_WO.translation() = scene.object.position;
  return X_WO;
}

void build_object(SimModel& model, SimData& data, const TriangleMesh& mesh) {
  build_collision_mesh(model, mesh);
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();   // vertex shift into the geom frame
  MassProperties mass;
  if (model.options.object_mode == ObjectMode::fixture) {
    const ObjectMass object = object_mass(model.object_mesh_O, model.scene.object);
    if (model.options.report_mass_warnings) {
      for (const std::string& warning : object.warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());
    }
    mass = object.properties;
    model.object_com_O = mass.com;
    offset = -mass.com;
  }
  build_object_geom(model, offset);
  dMatrix3 rotation;
  to_ode_rotation(model.scene.object.orientation.toRotationMatrix(), rotation);
  if (model.options.object_mode == ObjectMode::fixed) {
    const Eigen::Vector3d& p = model.scene.object.position;
    dGeomSetPosition(model.object_geom, p.x(), p.y(), p.z());
    dGeomSetRotation(model.object_geom, rotation);
    return;
  }
  build_object_body(model, data, mass, rotation);
}

// A scene whose object overlaps the robot at the start (a wrong position, or a
// mesh in the wrong unit: 100 times too large it surrounds the arm) would run
// without a single contact, or with the links stuck in the object: refused.
void check_object_clear_of_robot(const SimModel& model) {
  const std::string source = model.scene.source.empty() ? model.scene.object.mesh : model.scene.source;
  Eigen::Vector3d low_O, high_O;
  bounding_box(model.object_mesh_O, low_O, high_O);
  const Eigen::Vector3d size = high_O - low_O;
  std::ostringstream size_text;
  size_text << std::fixed << std::setprecision(2) << size.x() << " x " << size.y() << " x " << size.z() << " m";
  // The mesh frame as the scene places it (also the fixture's pose at the start).
  const Eigen::Isometry3d X_WO = scene_object_pose(model.scene);
  dContactGeom contact;
  for (const dGeomID geom : model.geoms) {
    const std::string link = "link " + model.robot.links()[model.info(geom).link].name;
    if (dCollide(model.object_geom, geom, 1, &contact, sizeof(dContactGeom)) > 0) {
      throw InputError(source + ": the object intersects the robot at its initial configuration (" + link +
                       "; object " + size_text.str() + ")");
    }
    // A link wholly inside the object touches no triangle: test its centre.
    const Eigen::Vector3d p_O = X_WO.inverse() * to_vector(dGeomGetPosition(geom));
    const bool in_box = (p_O.array() >= low_O.array()).all() && (p_O.array() <= high_O.array()).all();
    if (in_box && std::abs(winding_number(model.object_mesh_O, p_O)) > 0.5) {
      throw InputError(source + ": the object encloses the robot at its initial configuration (" + link + "; object " +
                       size_text.str() + ": a mesh in the wrong unit or scale?)");
    }
  }
}

}  // namespace tg
