#pragma once
// Planar polygon helpers used by face extraction (boundary and area of a
// face) and by the mutual-visibility filter (intersection of two projected
// faces). Polygons are vertex lists in counter-clockwise order, without the
// closing repetition of the first vertex.

#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace tg {

using Polygon2 = std::vector<Eigen::Vector2d>;

// An orthonormal frame of a plane: p_3d = origin + x * u + y * v, with
// u x v = normal. The same normal always gives the same u and v.
struct PlaneFrame {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d u = Eigen::Vector3d::UnitX();
  Eigen::Vector3d v = Eigen::Vector3d::UnitY();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();

  // Orthogonal projection into the plane, in plane coordinates.
  Eigen::Vector2d to_plane(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d d = p - origin;
    return {d.dot(u), d.dot(v)};
  }
  Eigen::Vector3d to_world(const Eigen::Vector2d& q) const { return origin + q.x() * u + q.y() * v; }
};

// Frame of the plane through `origin` with unit normal `normal` (normalised
// here; TG_DEMAND that it is not zero).
PlaneFrame make_plane_frame(const Eigen::Vector3d& origin, const Eigen::Vector3d& normal);

// Convex hull (Andrew's monotone chain), counter-clockwise, collinear points
// on the hull left out. Fewer than 3 distinct or all collinear points give a
// hull of 1 or 2 vertices (area 0); no points give an empty polygon.
Polygon2 convex_hull(std::vector<Eigen::Vector2d> points);

// Signed area (shoelace): positive for counter-clockwise vertices.
double signed_area(const Polygon2& polygon);
double polygon_area(const Polygon2& polygon);

// Intersection of two convex counter-clockwise polygons (Sutherland-Hodgman
// clipping of `subject` by every edge of `clip`). Empty when they do not
// overlap or when either has fewer than 3 vertices.
Polygon2 intersect_convex(const Polygon2& subject, const Polygon2& clip);
// Working space of intersect_convex, reused between calls.
struct ClipBuffers {
  Polygon2 input, output;
};
// A region known to contain a polygon: the ellipse about `centre` with
// semi-axes `major` along the unit `axis` and `minor` across it, widened
// across the axis by `slab` on each side. A disc of radius r is
// {centre, any axis, r, r, 0}.
struct PolygonBound {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  Eigen::Vector2d axis = Eigen::Vector2d::UnitX();
  double major = 0.0, minor = 0.0, slab = 0.0;
  // Whether `distance` is beyond the region's extent along `direction` from
  // the centre, times |direction|, plus `extra` (no square root taken).
  // Inline: intersect_convex asks it for every clip edge.
  bool beyond(double distance, const Eigen::Vector2d& direction, double extra) const {
    const double along = direction.dot(axis);
    const double across = direction.x() * -axis.y() + direction.y() * axis.x();
    // distance > sqrt(ellipse) + linear, without the square root.
    const double excess = distance - slab * std::abs(across) - extra;
    return excess > 0.0 && excess * excess > major * major * along * along + minor * minor * across * across;
  }
};
// The same intersection, bit for bit, written into `output` with `buffers` as
// working space: no allocation once they have grown, for callers that clip
// many pairs (the mutual-visibility filter clips every face pair). A clip
// edge whose line has the whole `subject_bound` (default: the subject's
// bounding disc) on one side is decided without visiting the vertices.
void intersect_convex(const Polygon2& subject, const Polygon2& clip, Polygon2& output, ClipBuffers& buffers,
                      const PolygonBound* subject_bound = nullptr);

// True when p lies inside or on the boundary of a convex counter-clockwise
// polygon (within `tolerance` metres of an edge line). A polygon of fewer
// than 3 vertices contains nothing.
bool convex_contains(const Polygon2& polygon, const Eigen::Vector2d& p, double tolerance = 1e-12);

}  // namespace tg
