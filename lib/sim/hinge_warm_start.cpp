// Warm start of the hinges (SimulationOptions::hinge_warm_start): the force
// each hinge carried in the last step, applied before the next.

#include <ode/ode.h>

#include "sim/sim_world.h"

namespace tg {

// QuickStep starts every step's constraint forces from zero, and 40
// iterations do not carry them through the arm and finger chains: the hinges
// twisted off their axes. A hinge's five bilateral rows (anchor and axis
// direction) take any force, so the force they carried in the last step can
// be applied beforehand as an equal and opposite pair on the two bodies; the
// solver then finds only the change, and the total is the same solution.
// ODE's feedback reports the solver's share only, so the pair accumulates.
void warm_start_hinges(const SimModel& model, SimData& data) {
  if (model.options.hinge_warm_start <= 0.0) return;
  for (int dof = 0; dof < model.robot.dof_count(); ++dof) {
    const dJointID hinge = model.hinges[dof];
    const dBodyID child = dJointGetBody(hinge, 0);
    const dBodyID parent = dJointGetBody(hinge, 1);
    dVector3 anchor_child, anchor_parent, axis_ode;
    dJointGetHingeAnchor(hinge, anchor_child);
    dJointGetHingeAnchor2(hinge, anchor_parent);
    dJointGetHingeAxis(hinge, axis_ode);
    const Eigen::Vector3d p_child = to_vector(anchor_child), p_parent = to_vector(anchor_parent);
    const Eigen::Vector3d axis = to_vector(axis_ode);
    // The last step's force on the child: f at the anchor plus a torque t
    // about the child's centre of mass. Without the moment of f, t is the
    // angular rows' torque (perpendicular to the axis) plus the stop's (along
    // it, one-sided: not carried over).
    const dJointFeedback& feedback = data.hinge_feedback[dof];
    const Eigen::Vector3d f = to_vector(feedback.f1);
    const Eigen::Vector3d r = p_child - to_vector(dBodyGetPosition(child));
    const Eigen::Vector3d t = to_vector(feedback.t1) - r.cross(f);
    Eigen::Vector3d& F = data.preload_force_W[dof];
    Eigen::Vector3d& T = data.preload_torque_W[dof];
    F = model.options.hinge_warm_start * (F + f);
    T = model.options.hinge_warm_start * (T + t);
    T -= T.dot(axis) * axis;
    dBodyAddForceAtPos(child, F.x(), F.y(), F.z(), p_child.x(), p_child.y(), p_child.z());
    dBodyAddTorque(child, T.x(), T.y(), T.z());
    if (parent != nullptr) {
      dBodyAddForceAtPos(parent, -F.x(), -F.y(), -F.z(), p_parent.x(), p_parent.y(), p_parent.z());
      dBodyAddTorque(parent, -T.x(), -T.y(), -T.z());
    }
  }
}
}  // namespace tg
