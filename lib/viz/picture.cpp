#include "viz/picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/constants.h"
#include "core/error.h"
#include "viz/number_text.h"

namespace tg {

namespace {

using viz::number;

std::string point(const Eigen::Vector3d& p) { return number(p.x()) + "," + number(p.y()) + "," + number(p.z()); }

int point_type(MarkerShape shape) {
  switch (shape) {
    case MarkerShape::dot: return 7;
    case MarkerShape::cross: return 2;
    case MarkerShape::triangle: return 9;
  }
  return 7;
}

// The light comes from above the viewer, a little from the right.
Eigen::Vector3d light_direction(const Camera& camera) {
  return (camera.toward_viewer_W + 0.35 * camera.up_W + 0.35 * camera.right_W).normalized();
}

// Ambient share of the shading: surfaces facing away from the light stay visible.
constexpr double kAmbient = 0.35;
// A cloud point whose normal faces away from the viewer lies on the far side
// of the object, seen through the gaps between the near points: it is drawn
// this much faded towards white and smaller, so the near side reads clearly.
constexpr double kFarSideFade = 0.6;
constexpr double kFarSideRadius = 0.7;

Rgb faded(Rgb color, double share) {
  auto channel = [share](std::uint8_t value) {
    return static_cast<std::uint8_t>(std::lround(value + (255.0 - value) * share));
  };
  return {channel(color.r), channel(color.g), channel(color.b)};
}

void polygon_object(std::string& script, int& id, const std::vector<Eigen::Vector3d>& corners, Rgb color) {
  script += "set object " + std::to_string(++id) + " polygon from ";
  for (const Eigen::Vector3d& corner : corners) script += point(corner) + " to ";
  script += point(corners.front()) + " fc rgb '" + color.hex() + "' fillstyle solid 1.0 noborder depthorder\n";
}

}  // namespace

std::string Rgb::hex() const {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", r, g, b);
  return buffer;
}

Rgb Rgb::scaled(double factor) const {
  auto channel = [factor](std::uint8_t value) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(value * factor), 0L, 255L));
  };
  return {channel(r), channel(g), channel(b)};
}

const std::vector<Rgb>& rank_colors() {
  static const std::vector<Rgb> colors = {
      {230, 0, 0}, {0, 180, 0}, {0, 0, 230}, {220, 0, 220}, {0, 200, 220}, {230, 210, 0}};
  return colors;
}

void ViewOptions::check() const {
  require_input(width >= 100 && width <= 10000, "view", "width must be in [100, 10000] pixels, got " + std::to_string(width));
  require_input(height >= 100 && height <= 10000, "view", "height must be in [100, 10000] pixels, got " + std::to_string(height));
  require_input(std::isfinite(elevation_deg) && elevation_deg >= 0.0 && elevation_deg <= 180.0, "view",
                "elevation must be in [0, 180] degrees, got " + number(elevation_deg));
  require_input(std::isfinite(azimuth_deg) && azimuth_deg >= 0.0 && azimuth_deg <= 360.0, "view",
                "azimuth must be in [0, 360] degrees, got " + number(azimuth_deg));
  require_input(std::isfinite(point_radius) && point_radius >= 0.0, "view",
                "point radius must be >= 0 m, got " + number(point_radius));
  require_input(std::isfinite(margin) && margin >= 0.0 && margin <= 1.0, "view",
                "margin must be in [0, 1], got " + number(margin));
}

Json ViewOptions::to_json() const {
  return Json{{"width", width},         {"height", height}, {"elevation_deg", elevation_deg},
              {"azimuth_deg", azimuth_deg}, {"point_radius", point_radius}, {"margin", margin},
              {"axes", axes},           {"title", title}};
}

Camera camera_for(double elevation_deg, double azimuth_deg) {
  // gnuplot maps a world row vector v to v * Rz * Rx (graph3d.c, mat_rot_z and
  // mat_rot_x), screen x and y being the first two components and the third
  // pointing at the viewer; the world vectors of the screen axes are the
  // columns of (Rz Rx).
  const double a = elevation_deg * kPi / 180.0;
  const double t = azimuth_deg * kPi / 180.0;
  Camera camera;
  camera.right_W = Eigen::Vector3d(std::cos(t), std::sin(t), 0.0);
  camera.up_W = Eigen::Vector3d(-std::cos(a) * std::sin(t), std::cos(a) * std::cos(t), std::sin(a));
  camera.toward_viewer_W = Eigen::Vector3d(std::sin(a) * std::sin(t), -std::sin(a) * std::cos(t), std::cos(a));
  return camera;
}

void Picture::add_mesh(const TriangleMesh& mesh, Rgb color) { meshes_.push_back({mesh, color}); }

void Picture::add_points(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& normals,
                         Rgb color, double radius_factor) {
  TG_DEMAND(normals.empty() || normals.size() == points.size());
  TG_DEMAND(radius_factor > 0.0);
  points_.push_back({points, normals, color, radius_factor});
}

void Picture::add_marker(const Eigen::Vector3d& p, Rgb color, double size, MarkerShape shape) {
  markers_.push_back({p, color, size, shape});
}

void Picture::add_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, Rgb color, double width) {
  segments_.push_back({a, b, color, width});
}

void Picture::add_outline(const std::vector<Eigen::Vector3d>& polygon, Rgb color, double width) {
  for (std::size_t i = 0; i < polygon.size(); ++i) add_segment(polygon[i], polygon[(i + 1) % polygon.size()], color, width);
}

void Picture::add_legend(const std::string& label, Rgb color, MarkerShape shape) {
  legend_.push_back({label, color, shape});
}

bool Picture::empty() const {
  return std::all_of(meshes_.begin(), meshes_.end(), [](const Mesh& m) { return m.mesh.vertices.empty(); }) &&
         std::all_of(points_.begin(), points_.end(), [](const Points& p) { return p.points.empty(); }) &&
         markers_.empty() && segments_.empty();
}

void Picture::bounds(Eigen::Vector3d& min_W, Eigen::Vector3d& max_W) const {
  bool any = false;
  auto extend = [&](const Eigen::Vector3d& p) {
    if (!p.allFinite()) return;
    if (!any) {
      min_W = max_W = p;
      any = true;
    } else {
      min_W = min_W.cwiseMin(p);
      max_W = max_W.cwiseMax(p);
    }
  };
  for (const Mesh& m : meshes_) for (const Eigen::Vector3d& v : m.mesh.vertices) extend(v);
  for (const Points& p : points_) for (const Eigen::Vector3d& v : p.points) extend(v);
  for (const Marker& m : markers_) extend(m.p);
  for (const Segment& s : segments_) {
    extend(s.a);
    extend(s.b);
  }
  if (!any) min_W = max_W = Eigen::Vector3d::Zero();
}

std::string Picture::gnuplot_script(const ViewOptions& view, const std::string& terminal,
                                    const std::string& output_path) const {
  view.check();
  const Camera camera = camera_for(view.elevation_deg, view.azimuth_deg);
  const Eigen::Vector3d light = light_direction(camera);

  Eigen::Vector3d min_W, max_W;
  bounds(min_W, max_W);
  const Eigen::Vector3d centre = 0.5 * (min_W + max_W);
  // A cube of ranges: with `set view equal xyz` the axes are equally scaled.
  const double extent = std::max((max_W - min_W).maxCoeff(), 1e-3);
  const double half = 0.5 * extent * (1.0 + 2.0 * view.margin);
  const double radius = view.point_radius > 0.0 ? view.point_radius : kDefaultPointRadiusShare * extent;

  std::string script;
  script += "set terminal " + terminal + "\n";
  script += "set output " + gnuplot_quote(output_path) + "\n";
  script += "set encoding utf8\n";
  script += "set view " + number(view.elevation_deg) + "," + number(view.azimuth_deg) + "\n";
  script += "set view equal xyz\n";
  script += "set xyplane 0\n";
  const char axes[3] = {'x', 'y', 'z'};
  for (int k = 0; k < 3; ++k) {
    script += std::string("set ") + axes[k] + "range [" + number(centre[k] - half) + ":" + number(centre[k] + half) + "]\n";
  }
  if (view.axes) {
    script += "set format x '%.2f'\nset format y '%.2f'\nset format z '%.2f'\n";
    // Tic labels left-aligned a little off the axes, so that the y labels' minus
    // signs do not fall on the x axis labels.
    script += "set xtics offset 0,-0.4\nset ytics offset 1.2,-0.4 left\n";
    script += "set xlabel 'x (m)' offset 0,-1\nset ylabel 'y (m)' offset 2,-1\nset zlabel 'z (m)' rotate parallel\n";
    script += "set grid\n";
  } else {
    script += "unset border\nunset xtics\nunset ytics\nunset ztics\n";
  }
  if (!view.title.empty()) script += "set title " + gnuplot_quote(view.title) + "\n";
  script += "set key top left opaque box samplen 1 spacing 1.2\n";
  script += "set pm3d depthorder\n";

  int id = 0;
  for (const Mesh& m : meshes_) {
    for (std::size_t t = 0; t < m.mesh.triangles.size(); ++t) {
      const Eigen::Vector3d n = triangle_normal(m.mesh, t);
      const double lit = kAmbient + (1.0 - kAmbient) * std::abs(n.dot(light));
      const auto& tri = m.mesh.triangles[t];
      polygon_object(script, id, {m.mesh.vertices[tri[0]], m.mesh.vertices[tri[1]], m.mesh.vertices[tri[2]]},
                     m.color.scaled(lit));
    }
  }
  for (const Points& p : points_) {
    for (std::size_t i = 0; i < p.points.size(); ++i) {
      double r = radius * p.radius_factor;
      Rgb color = p.color;
      if (!p.normals.empty()) {
        if (p.normals[i].dot(camera.toward_viewer_W) < 0.0) {
          color = faded(color, kFarSideFade);
          r *= kFarSideRadius;
        } else {
          color = color.scaled(kAmbient + (1.0 - kAmbient) * std::max(0.0, p.normals[i].dot(light)));
        }
      }
      const Eigen::Vector3d c = p.points[i] + r * camera.toward_viewer_W;
      std::vector<Eigen::Vector3d> hexagon;
      for (int k = 0; k < 6; ++k) {
        const double angle = k * kPi / 3.0;
        hexagon.push_back(c + r * (std::cos(angle) * camera.right_W + std::sin(angle) * camera.up_W));
      }
      polygon_object(script, id, hexagon, color);
    }
  }
  int arrow = 0;
  for (const Segment& s : segments_) {
    script += "set arrow " + std::to_string(++arrow) + " from " + point(s.a) + " to " + point(s.b) + " nohead lw " +
              number(s.width) + " lc rgb '" + s.color.hex() + "' front\n";
  }
  int label = 0;
  for (const Marker& m : markers_) {
    script += "set label " + std::to_string(++label) + " '' at " + point(m.p) + " point pt " +
              std::to_string(point_type(m.shape)) + " ps " + number(m.size) + " lc rgb '" + m.color.hex() + "' front\n";
  }
  // The legend: one entry per add_legend, drawn from no data.
  std::string plots;
  for (const Legend& l : legend_) {
    if (!plots.empty()) plots += ", ";
    plots += "NaN with points pt " + std::to_string(point_type(l.shape)) + " ps 1.6 lc rgb '" + l.color.hex() +
             "' title " + gnuplot_quote(l.label);
  }
  script += "splot " + (plots.empty() ? std::string("NaN notitle") : plots) + "\n";
  script += "unset output\n";
  return script;
}

std::string gnuplot_quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) {
    if (c == '\'') quoted += "''";
    else if (c == '\n') quoted += ' ';
    else quoted += c;
  }
  return quoted + "'";
}

}  // namespace tg
