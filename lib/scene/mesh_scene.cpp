#include "scene/mesh_scene.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace tg {

namespace {

Eigen::Vector3d surface_centroid(const TriangleMesh& mesh) {
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  double area = 0.0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const double a = triangle_area(mesh, t);
    const auto& tri = mesh.triangles[t];
    weighted += a * (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3.0;
    area += a;
  }
  return area > 0.0 ? Eigen::Vector3d(weighted / area) : Eigen::Vector3d::Zero();
}

std::string centimetres(double metres) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f cm", 100.0 * metres);
  return buffer;
}

}  // namespace

void MeshPlacement::check() const {
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    throw InputError("option --scale: must be > 0, got " + number_text(scale));
  }
  if (!(longest_side >= 0.0) || !std::isfinite(longest_side)) {
    throw InputError("option --size: must be >= 0, got " + number_text(longest_side));
  }
  if (!position.allFinite() || !std::isfinite(yaw)) throw InputError("options --position and --yaw-deg: must be finite");
}

MeshScene scene_from_mesh(const TriangleMesh& mesh_M, const std::string& mesh_path, const MeshPlacement& placement,
                          double hand_span) {
  placement.check();
  Eigen::Vector3d low, high;
  bounding_box(mesh_M, low, high);
  const Eigen::Vector3d raw_extent = high - low;
  double scale = placement.scale;
  if (placement.longest_side > 0.0) {
    if (!(raw_extent.maxCoeff() > 0.0)) throw InputError(mesh_path + ": the mesh has no extent to scale");
    scale = placement.longest_side / raw_extent.maxCoeff();
  }
  const Eigen::Vector3d centre_M =
      placement.centre == MeshCentre::bounding_box ? Eigen::Vector3d(0.5 * (low + high)) : surface_centroid(mesh_M);

  MeshScene result;
  // Every other field as a scene file that names only the mesh would have it.
  const Json minimal = {{"format", "scene"}, {"version", 1}, {"object", {{"mesh", mesh_path}, {"position", {0, 0, 0}}}}};
  result.scene = parse_scene(minimal.dump(), mesh_path, "");
  Scene& scene = result.scene;
  scene.object.scale = scale;
  scene.object.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(placement.yaw, Eigen::Vector3d::UnitZ()));
  // p_W = R (s p_M) + t puts the centre at the position.
  scene.object.position = placement.position - scene.object.orientation.toRotationMatrix() * (scale * centre_M);
  result.extent = scale * raw_extent;

  const Eigen::Vector3d& e = result.extent;
  const std::string extent_text = centimetres(e.x()) + " x " + centimetres(e.y()) + " x " + centimetres(e.z());
  if (e.minCoeff() > hand_span) {
    result.warnings.push_back("no extent of the object (" + extent_text + ") fits the hand's span d_max " +
                              centimetres(hand_span) + ": no face pair can pass the distance filter");
  }
  const Eigen::Vector2d horizontal = (placement.position - scene.robot.base_position).head<2>();
  const double distance = horizontal.norm();
  if (distance < kReachFromAboveMin || distance > kReachFromAboveMax) {
    result.warnings.push_back("the object centre is " + centimetres(distance) +
                              " from the arm base, outside the reach for grasps from above (" +
                              centimetres(kReachFromAboveMin) + " to " + centimetres(kReachFromAboveMax) +
                              ", docs/robot.md)");
  } else if (distance < kReachAllSidesMin || distance > kReachAllSidesMax) {
    result.warnings.push_back("the object centre is " + centimetres(distance) +
                              " from the arm base, outside the reach from all sides (" +
                              centimetres(kReachAllSidesMin) + " to " + centimetres(kReachAllSidesMax) +
                              ", docs/robot.md): exploration will not get around it");
  }
  const double bottom_z = placement.position.z() - scale * (centre_M.z() - low.z());
  if (bottom_z < 0.0) {
    result.warnings.push_back("the object reaches " + centimetres(-bottom_z) + " below the ground (z = 0)");
  }
  return result;
}

}  // namespace tg
