// Tactile sensing (docs/robot.md, "Tactile sensing"): the reading of a
// contact between a sensor geometry and the object, through the scene's
// TactileSensorModel, final once the step's solve has given the contact's
// normal force.

#include <ode/ode.h>

#include <cmath>

#include "sim/sensor_surface.h"
#include "sim/sim_world.h"
#include "object_mesh/mesh_distance.h"

namespace tg {

namespace {

// Ideal sensing only (the ablation; it reads the object's mesh, which no
// sensor can): where a contact touches the object's surface. ODE's contact
// point lies inside the object by up to the penetration (measured: 2-5 mm
// for 0.4-2 % of the contacts on the receiver and the bunny, at fast
// impacts); it is moved to the nearest point of the touched triangle (the
// physics keeps ODE's point).
Eigen::Vector3d on_touched_triangle(const SimModel& model, const dContact& contact, bool object_is_first) {
  const Eigen::Vector3d p_W = to_vector(contact.geom.pos);
  const int triangle = model.touched_triangle(contact, object_is_first);
  if (triangle < 0) return p_W;
  // The trimesh's vertices are in the geom frame G (the COM frame for a dynamic object).
  const Eigen::Isometry3d X_WG =
      to_isometry(dGeomGetPosition(model.object_geom), dGeomGetRotation(model.object_geom));
  Eigen::Vector3d corners_W[3];
  for (int k = 0; k < 3; ++k) {
    const std::size_t v = model.object_indices[3 * static_cast<std::size_t>(triangle) + k];
    const float* vertex = &model.object_vertices[3 * v];
    corners_W[k] = X_WG * Eigen::Vector3d(vertex[0], vertex[1], vertex[2]);
  }
  return closest_point_on_triangle(p_W, corners_W[0], corners_W[1], corners_W[2]);
}

}  // namespace

// The tactile reading of one contact point of a sensor geometry (the
// scene's TactileSensorModel). Ideal: the nearest point of the touched
// triangle, sensed at once. Otherwise ODE's contact point (between the two
// surfaces, by the penetration) projected onto the sensor's own surface and
// its taxel, with the model's noise; sensed in finish_readings() after the
// solve, when its normal force reaches the activation threshold. Every
// contact point draws the same numbers from the model's stream, so the
// threshold and the dropout do not shift later draws.
void sense(const SimModel& model, SimData& data, dGeomID sensor_geom, const GeomInfo& info, const dContact& contact,
           bool object_is_first) {
  const TactileSensorModel& sensor_model = model.scene.sensor_model;
  const Sensor sensor = *info.sensor;
  // The sensor's geometry where ODE collided it (the shape's frame).
  const Eigen::Isometry3d X_WS = to_isometry(dGeomGetPosition(sensor_geom), dGeomGetRotation(sensor_geom));
  TactileContact reading{sensor, Eigen::Vector3d::Zero(), model.sensor_normal(sensor), data.physics_steps};
  if (sensor_model.ideal) {
    reading.p_W = on_touched_triangle(model, contact, object_is_first);
    const std::optional<SensorSurfacePoint> touched = sensor_surface_point(*info.shape, X_WS, reading.p_W);
    reading.surface_normal_W = touched ? touched->normal_W : reading.pad_normal_W;
    data.contacts.push_back(reading);
    data.touching[static_cast<int>(sensor)] = true;
    return;
  }
  // ODE's normal points into the first geom.
  const Eigen::Vector3d out_of_object_W = (object_is_first ? -1.0 : 1.0) * to_vector(contact.geom.normal);
  // A point on the capsule's axis (the object 9 mm deep in the finger) has
  // no direction: that candidate is not sensed, but draws like the others.
  const std::optional<SensorSurfacePoint> touched =
      sensor_surface_point(*info.shape, X_WS, to_vector(contact.geom.pos), sensor_model.taxel_pitch);
  const SensorSurfacePoint pressed = touched ? *touched : SensorSurfacePoint{X_WS.translation(), reading.pad_normal_W};
  const bool dropped = data.sensor_random.uniform() < sensor_model.dropout || !touched;
  // One draw per statement: the order of a call's arguments is unspecified
  // (z, y, x is the order GCC gave the recorded runs).
  Eigen::Vector3d offset;
  offset.z() = data.sensor_random.normal();
  offset.y() = data.sensor_random.normal();
  offset.x() = data.sensor_random.normal();
  const double tilt_1 = data.sensor_random.normal();
  const double tilt_2 = data.sensor_random.normal();
  reading.p_W = pressed.p_W + sensor_model.position_noise * offset;
  const Eigen::Vector3d tangent_1 = pressed.normal_W.unitOrthogonal();
  const Eigen::Vector3d tangent_2 = pressed.normal_W.cross(tangent_1);
  const double sd = sensor_model.orientation_noise_deg * M_PI / 180.0;
  reading.surface_normal_W = (pressed.normal_W + sd * (tilt_1 * tangent_1 + tilt_2 * tangent_2)).normalized();
  data.pending_readings.push_back(SimData::PendingReading{reading, data.object_contacts.size() - 1, out_of_object_W, dropped});
}

// After the solve: the readings whose contact pressed the sensor with at
// least the activation force (the normal part of the contact joint's force
// on the robot) and were not dropped are sensed.
void finish_readings(const SimModel& model, SimData& data) {
  for (const SimData::PendingReading& pending : data.pending_readings) {
    const double normal_force = -data.object_contacts[pending.contact].force_on_object_W.dot(pending.out_of_object_W);
    if (pending.dropped || !(normal_force >= model.scene.sensor_model.activation_force)) continue;
    data.contacts.push_back(pending.reading);
    data.touching[static_cast<int>(pending.reading.sensor)] = true;
  }
  data.pending_readings.clear();
}

}  // namespace tg
