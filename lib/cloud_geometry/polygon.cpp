#include "cloud_geometry/polygon.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

#include "core/error.h"

namespace tg {
namespace {

// Twice the signed area of triangle (o, a, b): > 0 when b is left of o->a.
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

PlaneFrame make_plane_frame(const Eigen::Vector3d& origin, const Eigen::Vector3d& normal) {
  const double length = normal.norm();
  TG_DEMAND(length > 0.0 && std::isfinite(length));
  PlaneFrame frame;
  frame.origin = origin;
  frame.normal = normal / length;
  // The world axis least aligned with the normal gives a well-conditioned u.
  const Eigen::Vector3d a = frame.normal.cwiseAbs();
  Eigen::Vector3d helper = Eigen::Vector3d::UnitX();
  if (a.y() < a.x() && a.y() <= a.z()) {
    helper = Eigen::Vector3d::UnitY();
  } else if (a.z() < a.x() && a.z() < a.y()) {
    helper = Eigen::Vector3d::UnitZ();
  }
  frame.u = helper.cross(frame.normal).normalized();
  frame.v = frame.normal.cross(frame.u);
  return frame;
}

Polygon2 convex_hull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  Polygon2 hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {  // lower hull
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {  // upper hull
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point repeats the first
  return hull;
}

double signed_area(const Polygon2& polygon) {
  if (polygon.size() < 3) return 0.0;
  double twice = 0.0;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    twice += polygon[j].x() * polygon[i].y() - polygon[i].x() * polygon[j].y();
  }
  return 0.5 * twice;
}

double polygon_area(const Polygon2& polygon) { return std::abs(signed_area(polygon)); }

Polygon2 intersect_convex(const Polygon2& subject, const Polygon2& clip) {
  Polygon2 output;
  ClipBuffers buffers;
  intersect_convex(subject, clip, output, buffers);
  return output;
}

void intersect_convex(const Polygon2& subject, const Polygon2& clip, Polygon2& output, ClipBuffers& buffers,
                      const PolygonBound* subject_bound) {
  output.clear();
  if (subject.size() < 3 || clip.size() < 3) return;
  // The clipped polygon stays inside the subject's bound, so a clip edge
  // whose line has the whole bound, grown by a margin far beyond the
  // rounding of a side test (1e-9 of the coordinates' magnitude, against
  // rounding of about 1e-16 of it), on one side keeps every vertex (inner
  // side) or none (outer side), exactly as visiting the vertices would
  // decide. Such edges cost one side test instead of one per vertex.
  double magnitude = 1.0;
  for (const Eigen::Vector2d& p : subject) magnitude = std::max(magnitude, p.cwiseAbs().maxCoeff());
  for (const Eigen::Vector2d& p : clip) magnitude = std::max(magnitude, p.cwiseAbs().maxCoeff());
  const double margin = 1e-9 * magnitude;
  PolygonBound disc;
  if (subject_bound == nullptr) {
    for (const Eigen::Vector2d& p : subject) disc.centre += p;
    disc.centre /= static_cast<double>(subject.size());
    double radius_squared = 0.0;
    for (const Eigen::Vector2d& p : subject) radius_squared = std::max(radius_squared, (p - disc.centre).squaredNorm());
    disc.major = disc.minor = std::sqrt(radius_squared);
    subject_bound = &disc;
  }
  // The polygon is clipped back and forth between the two working buffers,
  // which only grow (each edge adds at most one crossing per vertex); the
  // caller's `output` gets the last one. `current` points into the subject
  // itself until an edge cuts it.
  Polygon2* buffer[2] = {&buffers.input, &buffers.output};
  const Eigen::Vector2d* current = subject.data();
  std::size_t n = subject.size();
  int next = 0;
  for (std::size_t i = 0; i < clip.size(); ++i) {
    const Eigen::Vector2d& a = clip[i];
    const Eigen::Vector2d& b = clip[i + 1 == clip.size() ? 0 : i + 1];
    // cross(a, b, centre) is |b - a| times the centre's distance from the
    // line; (-dy, dx) is the edge's inward normal times |b - a|.
    const Eigen::Vector2d d = b - a;
    const double side_centre = cross(a, b, subject_bound->centre);
    if (subject_bound->beyond(std::abs(side_centre), Eigen::Vector2d(-d.y(), d.x()),
                              margin * (std::abs(d.x()) + std::abs(d.y())))) {
      if (side_centre > 0.0) continue;  // every vertex inside: the output is the input
      return;                           // every vertex outside: nothing is left
    }
    // cross(a, b, q) with the edge's terms held in locals: the same
    // operations in the same order, so the same bits.
    const double ax = a.x(), ay = a.y(), dx = b.x() - ax, dy = b.y() - ay;
    Polygon2& target = *buffer[next];
    if (target.size() < 2 * n) target.resize(2 * n);
    const Eigen::Vector2d* in = current;
    Eigen::Vector2d* out = target.data();
    std::size_t count = 0;
    // Each vertex's side is computed once and reused as the next edge's start.
    const double side_first = dx * (in[0].y() - ay) - dy * (in[0].x() - ax);
    double side_p = side_first;
    for (std::size_t j = 0; j < n; ++j) {
      const double px = in[j].x(), py = in[j].y();
      const bool last = j + 1 == n;
      const double qx = last ? in[0].x() : in[j + 1].x(), qy = last ? in[0].y() : in[j + 1].y();
      const double side_q = last ? side_first : dx * (qy - ay) - dy * (qx - ax);
      if (side_p >= 0.0) out[count++] = Eigen::Vector2d(px, py);
      if ((side_p >= 0.0) != (side_q >= 0.0)) {
        const double t = side_p / (side_p - side_q);
        out[count++] = Eigen::Vector2d(px + t * (qx - px), py + t * (qy - py));
      }
      side_p = side_q;
    }
    if (count == 0) return;
    current = target.data();
    n = count;
    next = 1 - next;
  }
  if (n >= 3) output.assign(current, current + n);
}

bool convex_contains(const Polygon2& polygon, const Eigen::Vector2d& p, double tolerance) {
  if (polygon.size() < 3) return false;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    const double length = (b - a).norm();
    if (length == 0.0) continue;
    // Signed distance of p from the edge line, positive on the inner side.
    if (cross(a, b, p) / length < -tolerance) return false;
  }
  return true;
}

}  // namespace tg
