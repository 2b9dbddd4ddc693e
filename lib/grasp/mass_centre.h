#pragma once
// The robot's estimate of an object's centre of mass from its contact cloud
// (issue 16: grasps that hold). A pinch resists the moment of gravity about
// its contacts only by friction over a finger's width, so a grasp far from
// the centre of mass turns the object out of the hand when the fixture lets
// go. The distance between the grasp and the centre of mass is the quality
// measure Q_DCC of the grasp-quality literature (Roa and Suarez 2015,
// "Grasp quality measures: review and performance", distance between the
// contact polygon's centroid and the object's centre of mass); here only the
// part of it that is a lever of the weight about the pinch axis counts.
//
// The estimate is the centroid of the solid convex hull of the points: the
// centre of mass of a uniformly dense convex object whose surface they
// sample. The mean of the points would move towards wherever the sensors
// touched most (exploration leaves dense tracks on some faces and few
// points on others); the hull's volume does not depend on how many points
// lie on a face.

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace tg {

// Centroid of the solid convex hull of `points`; nullopt for fewer than four
// points or when they span no volume (collinear or coplanar within qhull's
// precision).
std::optional<Eigen::Vector3d> hull_centroid(const std::vector<Eigen::Vector3d>& points);

// Lever arm of the object's weight about the pinch axis of a grasp: the axis
// through `grasp_centre` along `pinch_axis` (the grasping plane's normal,
// thumb to fingers), the weight acting at `mass_centre` along -z (world).
// Its moment about that axis, m g times this distance, turns the object
// between the fingertips, the one rotation a pinch resists only by friction
// over the fingers' spacing and the pads' torsion; the weight's moment about
// the axes across the pinch is taken by the normal forces. The distance is
// |(mass_centre - grasp_centre) . normalise(z x pinch_axis)|: 0 for a vertical
// pinch, whose axis the weight is parallel to.
double pinch_axis_lever(const Eigen::Vector3d& grasp_centre, const Eigen::Vector3d& pinch_axis,
                        const Eigen::Vector3d& mass_centre);

}  // namespace tg
