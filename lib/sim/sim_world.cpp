#include "sim/sim_world.h"

#include <ode/ode.h>

#include <type_traits>

namespace tg {

static_assert(std::is_same_v<dReal, double>, "sim_world.h declares ODE's vectors as double: ODE must be built with dDOUBLE");

Eigen::Isometry3d to_isometry(const double* position, const double* rotation) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(position[0], position[1], position[2]);
  // ODE stores a 3x4 row-major rotation.
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = rotation[r * 4 + c];
  }
  return X;
}

void to_ode_rotation(const Eigen::Matrix3d& R, double rotation[12]) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) rotation[r * 4 + c] = R(r, c);
    rotation[r * 4 + 3] = 0.0;
  }
}

SimModel::~SimModel() {
  if (contact_group != nullptr) dJointGroupDestroy(contact_group);
  for (dGeomID geom : geoms) dGeomDestroy(geom);
  if (object_geom != nullptr) dGeomDestroy(object_geom);
  if (object_data != nullptr) dGeomTriMeshDataDestroy(object_data);
  if (ground != nullptr) dGeomDestroy(ground);
  if (robot_space != nullptr) dSpaceDestroy(robot_space);
  if (world != nullptr) dWorldDestroy(world);   // destroys bodies and joints
}

const GeomInfo& SimModel::info(dGeomID geom) const {
  return geom_info[reinterpret_cast<std::uintptr_t>(dGeomGetData(geom)) - 1];
}

Eigen::Isometry3d SimModel::body_pose(int body) const {
  return to_isometry(dBodyGetPosition(bodies[body]), dBodyGetRotation(bodies[body]));
}

double SimModel::joint_angle(int dof) const { return dJointGetHingeAngle(hinges[dof]); }

Eigen::Vector3d SimModel::rcp_position(Rcp rcp) const {
  const RobotControlPoint& point = robot.control_point(rcp);
  return link_pose(point.link) * point.offset_L;
}

Eigen::Vector3d SimModel::rcp_velocity(Rcp rcp) const {
  const RobotControlPoint& point = robot.control_point(rcp);
  const dBodyID body = link_ode_body(point.link);
  if (body == nullptr) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d p = rcp_position(rcp);
  dVector3 velocity;
  dBodyGetPointVel(body, p.x(), p.y(), p.z(), velocity);
  return to_vector(velocity);
}

Eigen::Vector3d SimModel::sensor_normal(Sensor sensor) const {
  const RobotSensor& area = robot.sensor(sensor);
  return link_pose(area.link).linear() * area.pad_normal_L;
}

}  // namespace tg
