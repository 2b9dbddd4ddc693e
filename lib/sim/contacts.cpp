// Collision and contact joints of one physics step: which geometry pairs
// collide, the surface parameters of their contacts (friction, softness,
// compliant fingertips), the normal of a robot-object contact, and the
// bookkeeping of robot-object contacts (their forces after the solve, their
// tactile readings).

#include <ode/ode.h>

#include <cmath>

#include "sim/sim_world.h"

namespace tg {

namespace {

// What dSpaceCollide hands the near callback.
struct CollisionPass {
  const SimModel& model;
  SimData& data;
};

// Whether a pair of geometries may collide at all.
bool may_collide(const SimModel& model, const GeomInfo& info_a, const GeomInfo& info_b, dBodyID body_a,
                 dBodyID body_b) {
  if (body_a == nullptr && body_b == nullptr) return false;  // static against static
  if (info_a.kind == GeomKind::robot && info_b.kind == GeomKind::robot) {
    if (info_a.body < 0 || info_b.body < 0 || info_a.body == info_b.body) return false;
    if (!model.options.hand_self_collision || !model.hand_body[info_a.body] || !model.hand_body[info_b.body]) {
      return false;
    }
    if (model.adjacent[info_a.body][info_b.body]) return false;
  }
  if (info_a.kind == GeomKind::robot && info_a.body < 0 && info_b.kind == GeomKind::ground) return false;
  if (info_b.kind == GeomKind::robot && info_b.body < 0 && info_a.kind == GeomKind::ground) return false;
  return true;
}

// ODE's capsule-trimesh collider returns contact normals that can be tens of
// degrees off the touched surface (measured on the 5120-triangle sphere: 30-70
// degrees at the fingertips while grasping), so a pressing fingertip pushed
// the object sideways and a pinched sphere squirted out of the hand. A
// fingertip (convex) on the object's surface touches a triangle: that
// triangle's normal is the contact normal. ODE's convention: the normal points
// out of the second geom into the first.
//
// A link's box (any robot geometry but a sensor pad) also meets the object's
// edges and corners, and there the touched triangle's normal is not the
// direction that separates the two: ODE's is. Measured on the receiver (seed
// 103): the thumb base pressed on its edge got triangle normals 80-86 degrees
// off ODE's, nearly tangent to the penetration; the contact then pushed the
// thumb base sideways instead of out, every step's penetration correction
// along that normal added speed, and the thumb rotation joint spun up from 5
// to 60 rad/s in 8 steps until the watchdog stopped the run. So a box keeps
// ODE's normal when the triangle's is more than kBoxContactNormalMaxDeviationDeg
// off it (a face contact agrees within a few degrees).
constexpr double kBoxContactNormalMaxDeviationDeg = 60.0;

void use_surface_normal(const SimModel& model, dContact& contact, bool object_is_first, bool sensor_pad) {
  const int triangle = model.touched_triangle(contact, object_is_first);
  if (triangle < 0) return;
  const Eigen::Vector3d& n_O = model.object_triangle_normals_O[triangle];
  if (n_O.squaredNorm() == 0.0) return;
  const Eigen::Vector3d n_W =
      to_isometry(dGeomGetPosition(model.object_geom), dGeomGetRotation(model.object_geom)).linear() * n_O;
  // Out of the object into the robot.
  Eigen::Vector3d out_of_object_W = n_W;
  // An open or inconsistently wound mesh has no outside: take the side ODE chose.
  if (!model.object_normals_outward) {
    const Eigen::Vector3d ode_out_of_object_W = (object_is_first ? -1.0 : 1.0) * to_vector(contact.geom.normal);
    if (n_W.dot(ode_out_of_object_W) < 0.0) out_of_object_W = -n_W;
  }
  const Eigen::Vector3d normal_W = object_is_first ? Eigen::Vector3d(-out_of_object_W) : out_of_object_W;
  if (!sensor_pad &&
      normal_W.dot(to_vector(contact.geom.normal)) < std::cos(kBoxContactNormalMaxDeviationDeg * M_PI / 180.0)) {
    return;
  }
  for (int k = 0; k < 3; ++k) contact.geom.normal[k] = normal_W[k];
}

// Friction and softness of a contact; a fingertip sensor on the object is a
// spring-damper when SimulationOptions::fingertip_contact_stiffness is set.
void set_surface(const SimModel& model, dContact& contact, bool fingertip_on_object) {
  const SimulationOptions& options = model.options;
  contact.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
  contact.surface.mu = model.scene.physics.friction;
  contact.surface.soft_erp = options.contact_erp;
  contact.surface.soft_cfm = options.contact_cfm;
  if (fingertip_on_object && options.fingertip_contact_stiffness > 0.0) {
    const double h = model.scene.physics.time_step;
    const double spring = h * options.fingertip_contact_stiffness + options.fingertip_contact_damping;
    contact.surface.soft_erp = h * options.fingertip_contact_stiffness / spring;
    contact.surface.soft_cfm = 1.0 / spring;
  }
}

void handle_pair(const SimModel& model, SimData& data, dGeomID a, dGeomID b) {
  const GeomInfo& info_a = model.info(a);
  const GeomInfo& info_b = model.info(b);
  const dBodyID body_a = dGeomGetBody(a);
  const dBodyID body_b = dGeomGetBody(b);
  if (!may_collide(model, info_a, info_b, body_a, body_b)) return;

  const int n = dCollide(a, b, model.options.max_contacts_per_geom_pair, &data.contact_buffer[0].geom, sizeof(dContact));
  if (n <= 0) return;
  const bool robot_object = (info_a.kind == GeomKind::robot && info_b.kind == GeomKind::object) ||
                            (info_b.kind == GeomKind::robot && info_a.kind == GeomKind::object);
  const bool object_is_first = info_a.kind == GeomKind::object;
  const GeomInfo& robot_info = info_a.kind == GeomKind::robot ? info_a : info_b;
  const dGeomID robot_geom = info_a.kind == GeomKind::robot ? a : b;
  const bool fingertip_on_object = robot_object && robot_info.sensor && *robot_info.sensor != Sensor::palm;
  for (int i = 0; i < n; ++i) {
    dContact& contact = data.contact_buffer[i];
    if (robot_object) use_surface_normal(model, contact, object_is_first, robot_info.sensor.has_value());
    set_surface(model, contact, fingertip_on_object);
    dJointID joint = dJointCreateContact(model.world, model.contact_group, &contact);
    dJointAttach(joint, body_a, body_b);
    if (robot_object) {
      data.object_contacts.push_back(
          RobotObjectContact{robot_info.link, robot_info.sensor, to_vector(contact.geom.pos), data.physics_steps});
      dJointSetFeedback(joint, &data.contact_feedback.emplace_back());
      // ODE reports forces per internal body slot: a joint with one body
      // (the static object) always has it in the first slot.
      const dBodyID object_body_here = object_is_first ? body_a : body_b;
      const bool robot_is_first = object_body_here == nullptr || info_a.kind == GeomKind::robot;
      data.pending_forces.push_back(SimData::PendingForce{data.object_contacts.size() - 1, robot_is_first});
      if (robot_info.sensor) sense(model, data, robot_geom, robot_info, contact, object_is_first);
    } else if (info_a.kind == GeomKind::robot || info_b.kind == GeomKind::robot) {
      ++data.other_contacts;
    }
  }
}

void near_callback(void* pass, dGeomID a, dGeomID b) {
  CollisionPass& collision = *static_cast<CollisionPass*>(pass);
  handle_pair(collision.model, collision.data, a, b);
}

}  // namespace

int SimModel::touched_triangle(const dContact& contact, bool object_is_first) const {
  const int triangle = object_is_first ? contact.geom.side1 : contact.geom.side2;
  return triangle >= 0 && triangle < static_cast<int>(object_triangle_normals_O.size()) ? triangle : -1;
}

void collide(const SimModel& model, SimData& data) {
  dJointGroupEmpty(model.contact_group);
  data.contact_feedback.clear();
  data.pending_forces.clear();
  data.pending_readings.clear();
  data.touching.fill(false);
  CollisionPass pass{model, data};
  dSpaceCollide(model.robot_space, &pass, &near_callback);
  dSpaceCollide2(reinterpret_cast<dGeomID>(model.robot_space), model.object_geom, &pass, &near_callback);
  if (model.ground != nullptr) {
    dSpaceCollide2(reinterpret_cast<dGeomID>(model.robot_space), model.ground, &pass, &near_callback);
    if (model.object_body != nullptr) handle_pair(model, data, model.object_geom, model.ground);
  }
}

}  // namespace tg
