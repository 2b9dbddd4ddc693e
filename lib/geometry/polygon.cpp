#include "geometry/polygon.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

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
  if (subject.size() < 3 || clip.size() < 3) return {};
  Polygon2 output = subject;
  for (std::size_t i = 0; i < clip.size() && !output.empty(); ++i) {
    const Eigen::Vector2d& a = clip[i];
    const Eigen::Vector2d& b = clip[(i + 1) % clip.size()];
    const Polygon2 input = std::move(output);
    output.clear();
    for (std::size_t j = 0; j < input.size(); ++j) {
      const Eigen::Vector2d& p = input[j];
      const Eigen::Vector2d& q = input[(j + 1) % input.size()];
      const double side_p = cross(a, b, p);
      const double side_q = cross(a, b, q);
      if (side_p >= 0.0) output.push_back(p);
      if ((side_p >= 0.0) != (side_q >= 0.0)) {
        const double t = side_p / (side_p - side_q);
        output.push_back(p + t * (q - p));
      }
    }
  }
  if (output.size() < 3) return {};
  return output;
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
