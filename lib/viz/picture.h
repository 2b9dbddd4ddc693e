#pragma once
// Headless 3D pictures drawn by gnuplot (docs/pictures.md). A Picture is a
// list of world-frame primitives; gnuplot_script() turns it into one
// self-contained gnuplot script and render_picture() (viz/gnuplot.h) runs it.
//
// How occlusion works: gnuplot depth-sorts polygon objects (`set object
// polygon ... depthorder`), but not points or lines. So shaded meshes are
// polygons, and every cloud point is a small hexagon facing the camera,
// lifted towards the camera by its radius so that it sorts in front of the
// surface it lies on. Annotations (face centres, lines, targets) are drawn in
// gnuplot's front layer, on top of everything, as the paper's Fig. 4 does.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "core/mesh.h"

namespace tg {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  // "#rrggbb"
  std::string hex() const;
  // This colour times `factor` (clamped to [0, 255] per channel).
  Rgb scaled(double factor) const;
};

// The rank colours of the paper's Fig. 4(c): red, green, blue, magenta,
// cyan, yellow, for ranks 0..5.
const std::vector<Rgb>& rank_colors();

// A drawn point's radius, as a share of the drawn extent, when the view does
// not set one.
constexpr double kDefaultPointRadiusShare = 0.006;

struct ViewOptions {
  // Picture size in pixels.
  int width = 1000;
  int height = 800;
  // gnuplot `set view ELEVATION, AZIMUTH` (degrees): elevation 0 looks
  // straight down the -Z axis, 90 horizontally; azimuth turns about Z.
  double elevation_deg = 65.0;
  double azimuth_deg = 35.0;
  // Radius (m) of a drawn cloud point; 0 picks kDefaultPointRadiusShare of
  // the drawn extent.
  double point_radius = 0.0;
  // Share of the drawn extent added as margin on each side of the ranges.
  double margin = 0.08;
  // Draw axes with metre tics.
  bool axes = true;
  // Title above the picture (empty: none).
  std::string title;

  // Throws InputError naming the option.
  void check() const;
  Json to_json() const;
};

// The viewing geometry of gnuplot's `set view`: unit vectors in the world
// frame of the screen's right and up, and of the direction towards the
// viewer (gnuplot's graph3d.c: rotation about Z by azimuth, then about X by
// elevation).
struct Camera {
  Eigen::Vector3d right_W;
  Eigen::Vector3d up_W;
  Eigen::Vector3d toward_viewer_W;
};
Camera camera_for(double elevation_deg, double azimuth_deg);

enum class MarkerShape { dot, cross, triangle };

class Picture {
 public:
  // A mesh shaded by a light from over the viewer's shoulder (two-sided:
  // triangles are lit by |n . l|, so the winding does not matter).
  void add_mesh(const TriangleMesh& mesh, Rgb color);
  // Cloud points: camera-facing discs, shaded by their normals when given
  // (points facing away from the viewer faded and smaller)
  // (normals empty or one per point), `radius_factor` times the view's
  // point radius.
  void add_points(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& normals,
                  Rgb color, double radius_factor = 1.0);
  // On top of everything: a marker of `size` (gnuplot point size), a line
  // segment of `width` (gnuplot line width), a closed polygon outline.
  void add_marker(const Eigen::Vector3d& p, Rgb color, double size, MarkerShape shape = MarkerShape::dot);
  void add_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, Rgb color, double width);
  void add_outline(const std::vector<Eigen::Vector3d>& polygon, Rgb color, double width);
  // A legend entry (drawn as a marker of that colour and shape).
  void add_legend(const std::string& label, Rgb color, MarkerShape shape = MarkerShape::dot);

  bool empty() const;
  // Bounds of everything drawn; both zero when empty.
  void bounds(Eigen::Vector3d& min_W, Eigen::Vector3d& max_W) const;

  // The whole gnuplot script; `terminal` is the `set terminal` line's
  // rest (e.g. "pngcairo size 1000,800"), output_path the file gnuplot writes.
  std::string gnuplot_script(const ViewOptions& view, const std::string& terminal,
                             const std::string& output_path) const;

 private:
  struct Mesh {
    TriangleMesh mesh;
    Rgb color;
  };
  struct Points {
    std::vector<Eigen::Vector3d> points;
    std::vector<Eigen::Vector3d> normals;
    Rgb color;
    double radius_factor;
  };
  struct Marker {
    Eigen::Vector3d p;
    Rgb color;
    double size;
    MarkerShape shape;
  };
  struct Segment {
    Eigen::Vector3d a, b;
    Rgb color;
    double width;
  };
  struct Legend {
    std::string label;
    Rgb color;
    MarkerShape shape;
  };
  std::vector<Mesh> meshes_;
  std::vector<Points> points_;
  std::vector<Marker> markers_;
  std::vector<Segment> segments_;
  std::vector<Legend> legend_;
};

// A string as a gnuplot single-quoted literal ('it''s').
std::string gnuplot_quote(const std::string& text);

}  // namespace tg
