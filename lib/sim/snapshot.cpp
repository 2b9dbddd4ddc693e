#include "sim/snapshot.h"

#include <cmath>

#include "core/error.h"
#include "core/option_list.h"

namespace tg {

namespace {

using Rgb = std::array<unsigned char, 3>;
constexpr Rgb kArmColor{150, 150, 160};
constexpr Rgb kHandColor{225, 190, 160};
constexpr Rgb kSensorColor{255, 140, 0};
constexpr Rgb kObjectColor{80, 120, 220};

int add_vertex(ColoredMesh& out, const Eigen::Vector3d& p, const Rgb& color) {
  out.mesh.vertices.push_back(p);
  out.colors.rgb.push_back(color);
  return static_cast<int>(out.mesh.vertices.size()) - 1;
}

void add_box(ColoredMesh& out, const Eigen::Isometry3d& X_WS, const Eigen::Vector3d& size, const Rgb& color) {
  const int first = static_cast<int>(out.mesh.vertices.size());
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
    add_vertex(out, X_WS * corner.cwiseProduct(size), color);
  }
  // Two counter-clockwise triangles per face, seen from outside.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    out.mesh.triangles.push_back({first + f[0], first + f[1], first + f[2]});
    out.mesh.triangles.push_back({first + f[0], first + f[2], first + f[3]});
  }
}

// A capsule along the shape's z axis (a sphere when half_length is 0):
// latitude rings of two hemispheres joined by the cylinder.
void add_capsule(ColoredMesh& out, const Eigen::Isometry3d& X_WS, double radius, double half_length, int segments,
                 const Rgb& color) {
  const int rings_per_cap = std::max(2, segments / 4);
  std::vector<std::pair<double, double>> rings;  // (z offset of the ring centre, latitude angle)
  for (int i = 0; i <= rings_per_cap; ++i) rings.emplace_back(-half_length, -M_PI / 2 + M_PI / 2 * i / rings_per_cap);
  for (int i = 0; i <= rings_per_cap; ++i) rings.emplace_back(half_length, M_PI / 2 * i / rings_per_cap);
  const int bottom = add_vertex(out, X_WS * Eigen::Vector3d(0, 0, -half_length - radius), color);
  std::vector<int> ring_start;
  for (std::size_t r = 1; r + 1 < rings.size(); ++r) {
    ring_start.push_back(static_cast<int>(out.mesh.vertices.size()));
    const double z = rings[r].first + radius * std::sin(rings[r].second);
    const double rho = radius * std::cos(rings[r].second);
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * M_PI * s / segments;
      add_vertex(out, X_WS * Eigen::Vector3d(rho * std::cos(a), rho * std::sin(a), z), color);
    }
  }
  const int top = add_vertex(out, X_WS * Eigen::Vector3d(0, 0, half_length + radius), color);
  for (int s = 0; s < segments; ++s) {
    const int next = (s + 1) % segments;
    out.mesh.triangles.push_back({bottom, ring_start.front() + next, ring_start.front() + s});
    out.mesh.triangles.push_back({top, ring_start.back() + s, ring_start.back() + next});
  }
  for (std::size_t r = 0; r + 1 < ring_start.size(); ++r) {
    for (int s = 0; s < segments; ++s) {
      const int next = (s + 1) % segments;
      const int a = ring_start[r] + s, b = ring_start[r] + next;
      const int c = ring_start[r + 1] + next, d = ring_start[r + 1] + s;
      out.mesh.triangles.push_back({a, b, c});
      out.mesh.triangles.push_back({a, c, d});
    }
  }
}

bool in_hand(const RobotModel& robot, int link) {
  for (int up = link; up >= 0;) {
    if (up == robot.palm_link()) return true;
    const int joint = robot.links()[up].parent_joint;
    up = joint < 0 ? -1 : robot.joints()[joint].parent_link;
  }
  return false;
}

void append_link_shapes(ColoredMesh& out, const RobotModel& robot, int link, const Eigen::Isometry3d& X_WL,
                        const SnapshotOptions& options) {
  const Rgb base_color = in_hand(robot, link) ? kHandColor : kArmColor;
  for (const RobotShape& shape : robot.links()[link].shapes) {
    const Eigen::Isometry3d X_WS = X_WL * shape.X_LS;
    const Rgb& color = shape.sensor ? kSensorColor : base_color;
    switch (shape.kind) {
      case RobotShape::Kind::box:
        add_box(out, X_WS, shape.box_size, color);
        break;
      case RobotShape::Kind::sphere:
        add_capsule(out, X_WS, shape.radius, 0.0, options.capsule_segments, color);
        break;
      case RobotShape::Kind::capsule:
        add_capsule(out, X_WS, shape.radius, shape.length / 2 - shape.radius, options.capsule_segments, color);
        break;
    }
  }
}

}  // namespace

void declare_options(OptionList& list, SnapshotOptions& o) {
  list.add("--segments", "capsule_segments", o.capsule_segments, "segments around a capsule or sphere").range(4, 256);
  list.add("--no-object", "include_object", o.include_object, "leave the object out").negated_flag();
}

void SnapshotOptions::check() const { check_declared(*this, "snapshot options"); }

void append(ColoredMesh& a, const ColoredMesh& b) {
  const int offset = static_cast<int>(a.mesh.vertices.size());
  a.mesh.vertices.insert(a.mesh.vertices.end(), b.mesh.vertices.begin(), b.mesh.vertices.end());
  a.colors.rgb.insert(a.colors.rgb.end(), b.colors.rgb.begin(), b.colors.rgb.end());
  for (const auto& t : b.mesh.triangles) a.mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

ColoredMesh robot_mesh(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& X_WL,
                       const SnapshotOptions& options) {
  options.check();
  TG_DEMAND(X_WL.size() == robot.links().size());
  ColoredMesh out;
  for (std::size_t link = 0; link < X_WL.size(); ++link)
    append_link_shapes(out, robot, static_cast<int>(link), X_WL[link], options);
  return out;
}

ColoredMesh link_mesh(const RobotModel& robot, int link, const SnapshotOptions& options) {
  options.check();
  TG_DEMAND(link >= 0 && link < static_cast<int>(robot.links().size()));
  ColoredMesh out;
  append_link_shapes(out, robot, link, Eigen::Isometry3d::Identity(), options);
  return out;
}

ColoredMesh robot_mesh(const Simulation& simulation, const SnapshotOptions& options) {
  ColoredMesh out = robot_mesh(simulation.robot(), simulation.link_poses_W(), options);
  if (options.include_object) {
    ColoredMesh object;
    object.mesh = simulation.object_mesh_W();
    object.colors.rgb.assign(object.mesh.vertex_count(), kObjectColor);
    append(out, object);
  }
  return out;
}

}  // namespace tg
