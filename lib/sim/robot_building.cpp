// The robot in the ODE world: links grouped into rigid bodies, the hinges with
// their stops and joint motors, the virtual actuators, the collision geometry.
// The order of creation is part of the physics (ODE's constraint rows follow
// it): bodies in link order, per DoF its hinge then its motor, then the RCP
// motors, the palm motor; geometry in link and shape order.

#include <ode/ode.h>

#include "core/error.h"
#include "robot/kinematics.h"
#include "sim/sim_world.h"

namespace tg {

namespace {

// Mass properties of the robot's bodies at the zero configuration, before
// they exist in ODE.
struct BodyLayout {
  std::vector<double> mass;
  std::vector<Eigen::Isometry3d> X_WBody;     // body frame: the group root's axes at the lumped centre of mass
  std::vector<Eigen::Matrix3d> inertia_B;     // about the centre of mass, body axes
};

// Links joined by fixed joints share one body; the root's group is welded to
// the world (link_body -1). Fills model.link_body and model.body_names, and
// model.bodies with one empty slot per body. Returns each link's group root.
std::vector<int> group_links_into_bodies(SimModel& model) {
  const std::vector<RobotLink>& links = model.robot.links();
  const int link_count = static_cast<int>(links.size());
  model.link_body.assign(link_count, -1);
  std::vector<int> group_root(link_count, 0);
  for (int link = 1; link < link_count; ++link) {
    const RobotJoint& joint = model.robot.joints()[links[link].parent_joint];
    group_root[link] = joint.type == JointType::fixed ? group_root[joint.parent_link] : link;
  }
  // Bodies in link order.
  std::vector<int> body_of_root(link_count, -1);
  for (int link = 0; link < link_count; ++link) {
    const int root = group_root[link];
    if (root == model.robot.root_link()) continue;
    if (body_of_root[root] < 0) {
      body_of_root[root] = static_cast<int>(model.bodies.size());
      model.bodies.push_back(nullptr);
      model.body_names.push_back(links[root].name);
    }
    model.link_body[link] = body_of_root[root];
  }
  return group_root;
}

// Lumped mass of each body about its centre of mass, in the group root's
// axes, from the links at their poses X_WL; fills model.X_BodyLink.
BodyLayout lump_link_masses(SimModel& model, const std::vector<int>& group_root,
                            const std::vector<Eigen::Isometry3d>& X_WL) {
  const std::vector<RobotLink>& links = model.robot.links();
  const int link_count = static_cast<int>(links.size());
  const int body_count = static_cast<int>(model.bodies.size());
  BodyLayout layout;
  layout.mass.assign(body_count, 0.0);
  std::vector<Eigen::Vector3d> com_W(body_count, Eigen::Vector3d::Zero());
  for (int link = 0; link < link_count; ++link) {
    const int body = model.link_body[link];
    if (body < 0) continue;
    layout.mass[body] += links[link].mass;
    com_W[body] += links[link].mass * (X_WL[link] * links[link].com_L);
  }
  layout.X_WBody.assign(body_count, Eigen::Isometry3d::Identity());
  for (int link = 0; link < link_count; ++link) {
    const int body = model.link_body[link];
    if (body < 0 || group_root[link] != link) continue;
    if (!(layout.mass[body] > 0.0)) {
      throw InputError(model.robot.urdf_path() + ": link \"" + links[link].name +
                       "\" moves on a revolute joint but has no mass (nor any link welded to it)");
    }
    layout.X_WBody[body].linear() = X_WL[link].linear();
    layout.X_WBody[body].translation() = com_W[body] / layout.mass[body];
  }
  model.X_BodyLink.assign(link_count, Eigen::Isometry3d::Identity());
  layout.inertia_B.assign(body_count, Eigen::Matrix3d::Zero());
  for (int link = 0; link < link_count; ++link) {
    const int body = model.link_body[link];
    if (body < 0) {
      model.X_BodyLink[link] = X_WL[link];
      continue;
    }
    model.X_BodyLink[link] = layout.X_WBody[body].inverse() * X_WL[link];
    const Eigen::Matrix3d R_BL = model.X_BodyLink[link].linear();
    const Eigen::Vector3d d = model.X_BodyLink[link] * links[link].com_L;   // link COM relative to the body COM
    layout.inertia_B[body] += R_BL * links[link].inertia_L * R_BL.transpose() +
                              links[link].mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return layout;
}

// Which bodies belong to the hand: the palm's and everything below it.
void mark_hand_bodies(SimModel& model) {
  const std::vector<RobotLink>& links = model.robot.links();
  model.hand_body.assign(model.bodies.size(), false);
  const int palm = model.robot.palm_link();
  for (int link = 0; link < static_cast<int>(links.size()); ++link) {
    for (int up = link; up >= 0;) {
      if (up == palm) {
        if (model.link_body[link] >= 0) model.hand_body[model.link_body[link]] = true;
        break;
      }
      const int joint = links[up].parent_joint;
      up = joint < 0 ? -1 : model.robot.joints()[joint].parent_link;
    }
  }
}

// Inertia the URDF does not list but the solve needs (SimulationOptions
// joint_armature, finger_inertia, arm_inertia).
void add_conditioning_inertia(const SimModel& model, BodyLayout& layout) {
  // Armature: the rotor inertia a joint drive reflects onto its link, about
  // the joint axis. It also keeps the light finger links from being
  // ill-conditioned against the heavy arm in the iterative solve.
  for (int dof = 0; dof < model.robot.dof_count(); ++dof) {
    const RobotJoint& joint = model.robot.dof_joint(dof);
    const int body = model.link_body[joint.child_link];
    const Eigen::Vector3d axis_B = model.X_BodyLink[joint.child_link].linear() * joint.axis_J;
    layout.inertia_B[body] += model.options.joint_armature * axis_B * axis_B.transpose();
  }
  // Finger inertia: a 20 g distal link has ~4e-6 kg m^2 about its centre of
  // mass (at the fingertip), two orders of magnitude less than the palm.
  // Against the heavy arm such links make ODE's iterative solve converge
  // badly (QuickStep has no warm start): the hinges twist off their axes and
  // the stops are overrun. An inertia added about every axis of each finger
  // body conditions the solve (docs/robot.md, "Joint stops").
  const int palm_body = model.link_body[model.robot.palm_link()];
  for (int body = 0; body < static_cast<int>(model.bodies.size()); ++body) {
    if (model.hand_body[body] && body != palm_body) {
      layout.inertia_B[body] += model.options.finger_inertia * Eigen::Matrix3d::Identity();
    }
    // The light wrist links, likewise (SimulationOptions::arm_inertia).
    if (!model.hand_body[body]) layout.inertia_B[body] += model.options.arm_inertia * Eigen::Matrix3d::Identity();
  }
}

void create_bodies(SimModel& model, const BodyLayout& layout) {
  for (std::size_t body = 0; body < model.bodies.size(); ++body) {
    dBodyID id = dBodyCreate(model.world);
    dMass m;
    dMassSetZero(&m);
    const Eigen::Matrix3d& I = layout.inertia_B[body];
    dMassSetParameters(&m, layout.mass[body], 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
    dBodySetMass(id, &m);
    const Eigen::Vector3d p = layout.X_WBody[body].translation();
    dBodySetPosition(id, p.x(), p.y(), p.z());
    dMatrix3 rotation;
    to_ode_rotation(layout.X_WBody[body].linear(), rotation);
    dBodySetRotation(id, rotation);
    dBodySetAutoDisableFlag(id, 0);
    dBodySetGravityMode(id, model.options.robot_gravity_compensation ? 0 : 1);
    // Finite rotation mode keeps fast-spinning light fingers accurate.
    dBodySetFiniteRotationMode(id, 1);
    model.bodies[body] = id;
  }
}

void build_bodies(SimModel& model) {
  // Build at the zero configuration: ODE measures hinge angles from the
  // configuration at joint creation, so zero there means zero in the URDF.
  const std::vector<Eigen::Isometry3d> X_WL =
      link_poses(model.robot, model.X_WBase, Eigen::VectorXd::Zero(model.robot.dof_count()));
  const std::vector<int> group_root = group_links_into_bodies(model);
  BodyLayout layout = lump_link_masses(model, group_root, X_WL);
  mark_hand_bodies(model);
  add_conditioning_inertia(model, layout);
  create_bodies(model, layout);
}

// Per DoF the hinge with its stops (its feedback into data, for the warm
// start) and the joint motor for friction and direct control.
void build_hinges(SimModel& model, SimData& data) {
  const int body_count = static_cast<int>(model.bodies.size());
  const int dofs = model.robot.dof_count();
  model.adjacent.assign(body_count, std::vector<bool>(body_count, false));
  model.hinges.assign(dofs, nullptr);
  data.hinge_feedback.assign(dofs, dJointFeedback{});
  data.preload_force_W.assign(dofs, Eigen::Vector3d::Zero());
  data.preload_torque_W.assign(dofs, Eigen::Vector3d::Zero());
  model.joint_motors.assign(dofs, nullptr);
  for (int dof = 0; dof < dofs; ++dof) {
    const RobotJoint& joint = model.robot.dof_joint(dof);
    const int child = model.link_body[joint.child_link];
    const int parent = model.link_body[joint.parent_link];
    TG_DEMAND(child >= 0);
    dJointID hinge = dJointCreateHinge(model.world, nullptr);
    dJointAttach(hinge, model.bodies[child], parent < 0 ? nullptr : model.bodies[parent]);
    const Eigen::Isometry3d X_WC = model.link_pose(joint.child_link);
    const Eigen::Vector3d anchor = X_WC.translation();
    const Eigen::Vector3d axis = X_WC.linear() * joint.axis_J;
    dJointSetHingeAnchor(hinge, anchor.x(), anchor.y(), anchor.z());
    dJointSetHingeAxis(hinge, axis.x(), axis.y(), axis.z());
    dJointSetHingeParam(hinge, dParamLoStop, joint.lower);
    dJointSetHingeParam(hinge, dParamHiStop, joint.upper);
    dJointSetHingeParam(hinge, dParamStopERP, model.options.joint_stop_erp);
    dJointSetHingeParam(hinge, dParamStopCFM, model.options.joint_stop_cfm);
    dJointSetHingeParam(hinge, dParamBounce, 0.0);
    model.hinges[dof] = hinge;
    dJointSetFeedback(hinge, &data.hinge_feedback[dof]);
    dJointID motor = dJointCreateAMotor(model.world, nullptr);
    dJointAttach(motor, model.bodies[child], parent < 0 ? nullptr : model.bodies[parent]);
    dJointSetAMotorMode(motor, dAMotorUser);
    dJointSetAMotorNumAxes(motor, 1);
    dJointSetAMotorAxis(motor, 0, 1, axis.x(), axis.y(), axis.z());   // fixed in the child body
    dJointSetAMotorParam(motor, dParamVel, 0.0);
    dJointSetAMotorParam(motor, dParamFMax, joint.friction);
    model.joint_motors[dof] = motor;
    if (parent >= 0) {
      model.adjacent[child][parent] = true;
      model.adjacent[parent][child] = true;
    }
  }
}

// Virtual actuators (Virtual Model Control), enabled only while commanded: a
// linear motor per RCP, an angular motor for the palm's orientation.
void build_virtual_actuators(SimModel& model) {
  for (int r = 0; r < kRcpCount; ++r) {
    const Rcp rcp = static_cast<Rcp>(r);
    const int link = model.robot.control_point(rcp).link;
    const dBodyID body = model.link_ode_body(link);
    if (body == nullptr) {
      throw InputError(model.robot.urdf_path() + ": control point " + rcp_name(rcp) + " sits on link \"" +
                       model.robot.links()[link].name + "\", which is welded to the world");
    }
    dJointID motor = dJointCreateLMotor(model.world, nullptr);
    dJointAttach(motor, body, nullptr);
    dJointSetLMotorNumAxes(motor, 3);
    dJointSetLMotorAxis(motor, 0, 0, 1, 0, 0);
    dJointSetLMotorAxis(motor, 1, 0, 0, 1, 0);
    dJointSetLMotorAxis(motor, 2, 0, 0, 0, 1);
    const double force = default_rcp_max_force(model.options, rcp);
    dJointSetLMotorParam(motor, dParamFMax, force);
    dJointSetLMotorParam(motor, dParamFMax2, force);
    dJointSetLMotorParam(motor, dParamFMax3, force);
    dJointDisable(motor);
    model.rcp_motors[r] = motor;
  }
  model.palm_motor = dJointCreateAMotor(model.world, nullptr);
  dJointAttach(model.palm_motor, model.link_ode_body(model.robot.tcp_link()), nullptr);
  dJointSetAMotorMode(model.palm_motor, dAMotorUser);
  dJointSetAMotorNumAxes(model.palm_motor, 3);
  dJointSetAMotorAxis(model.palm_motor, 0, 0, 1, 0, 0);
  dJointSetAMotorAxis(model.palm_motor, 1, 0, 0, 1, 0);
  dJointSetAMotorAxis(model.palm_motor, 2, 0, 0, 0, 1);
  dJointSetAMotorParam(model.palm_motor, dParamFMax, model.options.palm_max_torque);
  dJointSetAMotorParam(model.palm_motor, dParamFMax2, model.options.palm_max_torque);
  dJointSetAMotorParam(model.palm_motor, dParamFMax3, model.options.palm_max_torque);
  dJointDisable(model.palm_motor);
}

dGeomID create_shape_geom(dSpaceID space, const RobotShape& shape) {
  switch (shape.kind) {
    case RobotShape::Kind::box:
      return dCreateBox(space, shape.box_size.x(), shape.box_size.y(), shape.box_size.z());
    case RobotShape::Kind::sphere:
      return dCreateSphere(space, shape.radius);
    case RobotShape::Kind::capsule:
      return dCreateCapsule(space, shape.radius, shape.length - 2.0 * shape.radius);
  }
  return nullptr;
}

// Every collision shape of every link, on its body (or posed in the world
// for a static link), and the ground plane.
void build_geoms(SimModel& model) {
  model.robot_space = dSimpleSpaceCreate(nullptr);
  const std::vector<RobotLink>& links = model.robot.links();
  for (std::size_t link = 0; link < links.size(); ++link) {
    for (const RobotShape& shape : links[link].shapes) {
      dGeomID geom = create_shape_geom(model.robot_space, shape);
      const int body = model.link_body[link];
      const Eigen::Isometry3d X = model.X_BodyLink[link] * shape.X_LS;   // in the body frame, or the world
      dMatrix3 rotation;
      to_ode_rotation(X.linear(), rotation);
      if (body >= 0) {
        dGeomSetBody(geom, model.bodies[body]);
        dGeomSetOffsetPosition(geom, X.translation().x(), X.translation().y(), X.translation().z());
        dGeomSetOffsetRotation(geom, rotation);
      } else {
        dGeomSetPosition(geom, X.translation().x(), X.translation().y(), X.translation().z());
        dGeomSetRotation(geom, rotation);
      }
      model.geom_info.push_back(GeomInfo{GeomKind::robot, static_cast<int>(link), body, shape.sensor, &shape});
      dGeomSetData(geom, reinterpret_cast<void*>(model.geom_info.size()));
      model.geoms.push_back(geom);
    }
  }
  if (model.options.ground) {
    model.ground = dCreatePlane(nullptr, 0, 0, 1, 0);
    model.geom_info.push_back(GeomInfo{GeomKind::ground, -1, -1, std::nullopt});
    dGeomSetData(model.ground, reinterpret_cast<void*>(model.geom_info.size()));
  }
}

}  // namespace

void build_robot(SimModel& model, SimData& data) {
  build_bodies(model);
  build_hinges(model, data);
  build_virtual_actuators(model);
  build_geoms(model);
}

void teleport_robot(const SimModel& model, SimData& data, const Eigen::VectorXd& q) {
  TG_DEMAND(q.size() == model.robot.dof_count());
  const std::vector<Eigen::Isometry3d> X_WL = link_poses(model.robot, model.X_WBase, q);
  for (std::size_t link = 0; link < X_WL.size(); ++link) {
    const int body = model.link_body[link];
    if (body < 0) continue;
    // Any link of the body fixes its pose; take each (they agree).
    const Eigen::Isometry3d X_WBody = X_WL[link] * model.X_BodyLink[link].inverse();
    const Eigen::Vector3d p = X_WBody.translation();
    dBodySetPosition(model.bodies[body], p.x(), p.y(), p.z());
    dMatrix3 rotation;
    to_ode_rotation(X_WBody.linear(), rotation);
    dBodySetRotation(model.bodies[body], rotation);
    dBodySetLinearVel(model.bodies[body], 0, 0, 0);
    dBodySetAngularVel(model.bodies[body], 0, 0, 0);
  }
  // At rest: no hinge force to carry over.
  for (int dof = 0; dof < model.robot.dof_count(); ++dof) {
    data.hinge_feedback[dof] = dJointFeedback{};
    data.preload_force_W[dof].setZero();
    data.preload_torque_W[dof].setZero();
  }
}

}  // namespace tg
