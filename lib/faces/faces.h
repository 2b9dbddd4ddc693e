#pragma once
// Planar faces of an oriented point cloud (Sec. IV-B.1) and the `faces`
// document (docs/formats/faces.md).
//
// Region growing, precisely (docs/planning.md):
//  1. Neighbours: the `neighbours` nearest points of each point (PCL
//     KdTreeFLANN), or every point within `radius` when radius > 0.
//  2. Seeds are tried in order of increasing normal spread (mean of
//     1 - n_i . n_j over the neighbours j: flat interiors first), ties by index.
//  3. From a seed, a breadth-first search admits an unassigned neighbour q of
//     a member p when all three hold:
//       angle(n_q, n_p) <= angle_threshold          similar to its neighbour (the paper)
//       angle(n_q, n_R) <= angle_threshold          similar to the region's running plane
//                                                   normal n_R = normalised sum of member normals
//       |(x_q - c_R) . n_R| <= max_plane_distance   close to the running plane through
//                                                   the members' centroid c_R
//     The second and third tests keep a face planar: on a cylinder a region
//     covers at most an arc of 2 * angle_threshold, never the whole side.
//  4. Refinement: the face normal is fitted (below); members farther than
//     angle_threshold from it, or farther than max_plane_distance from the
//     fitted plane, are released and the fit repeated until none is released.
//     So every member normal is within angle_threshold of its face normal.
//  5. A region with at least min_points members becomes a face; otherwise its
//     points are released (and its seed is not tried again).
// Per face: centroid = mean of the members; normal = least-squares plane fit
// (direction of least variance), oriented like the mean member normal; when
// the members are nearly collinear (spread across their main line below
// max_plane_distance) or the fit disagrees with the mean member normal by
// more than angle_threshold, the plane is not determined by the positions
// and the normalised mean member normal is used ("normal_method").
// Boundary = convex hull of the members projected into the face plane
// (through the centroid), area = area of that hull: sparse contacts cover a
// face only at a few points, so a point count says nothing about its size.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/cloud.h"
#include "core/json_io.h"

namespace tg {

struct FaceExtractionOptions {
  // Number of nearest neighbours searched per point (the point itself
  // included, as PCL counts them); used when radius is 0.
  int neighbours = 12;
  // When > 0, neighbours are all points within this distance (m) instead.
  double radius = 0.0;
  // Threads of the neighbour search and the normal estimation (each point's
  // search and fit are independent): the faces are the same for every
  // count. Not part of the faces document's options.
  int threads = 1;
  // Largest angle (rad) between a candidate's normal and its neighbour's,
  // and between it and the face normal (15 degrees).
  double angle_threshold = 0.2617993877991494;
  // Smallest number of member points of a face.
  int min_points = 6;
  // Largest distance (m) of a member from the face plane.
  double max_plane_distance = 0.004;
  // Estimate normals from the geometry (a scan, not a touch): plane fit of
  // the normal_neighbours nearest points, oriented away from the cloud
  // centroid. Replaces normals the cloud has.
  bool estimate_normals = false;
  // Neighbours (the point included) of the normal estimation.
  int normal_neighbours = 16;

  // Throws InputError naming the option.
  void check() const;
  Json to_json() const;
};

class OptionList;
// The one declaration of the options above (faces.cpp); extract-faces
// registers them from it.
void declare_options(OptionList& list, FaceExtractionOptions& options);

struct Face {
  int id = 0;                          // growth order; stable between runs
  std::vector<int> members;            // indices into the cloud, increasing
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // mean of the members
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   // unit, outward
  std::string normal_method;           // "plane_fit" or "mean_normal"
  double area = 0.0;                   // m^2, of the boundary polygon
  std::vector<Eigen::Vector3d> boundary;  // convex hull in the face plane, counter-clockwise about normal
  double rms_residual = 0.0;           // RMS distance of the members to the plane (m)
  double max_normal_deviation = 0.0;   // largest angle between a member normal and `normal` (rad)
};

struct FaceSet {
  std::string source;                  // the cloud file
  std::size_t point_count = 0;
  std::string normals = "given";       // "given" or "estimated"
  Eigen::Vector3d cloud_centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d principal_component = Eigen::Vector3d::UnitX();  // unit, first PCA axis
  Eigen::Vector3d principal_variances = Eigen::Vector3d::Zero();   // m^2, decreasing
  std::size_t unassigned_count = 0;    // points in no face
  Json options;                        // how the faces were made (written as "options")
  std::vector<Face> faces;             // by decreasing area, equal areas by id
};

// Every point's k nearest points (itself included; all when k exceeds
// their number) by increasing distance, ties broken as pcl::KdTreeFLANN's
// nearestKSearch breaks them: the lists of the normal estimation and the
// region growing. Searched on `threads` threads, the same for every count.
std::vector<std::vector<int>> nearest_neighbours(const std::vector<Eigen::Vector3d>& positions, int k,
                                                 int threads = 1);

// Region growing of the header comment. Throws InputError when the cloud has
// no normals and options.estimate_normals is false, or is inconsistent.
// An empty or tiny cloud gives a valid set with no faces.
FaceSet extract_faces(const OrientedCloud& cloud, const FaceExtractionOptions& options);

// Normals from geometry: plane fit of the k nearest points (the point
// included), oriented away from the cloud centroid. In a cloud of fewer than
// 3 points the direction away from the centroid is used (+Z for a point at
// the centroid).
std::vector<Eigen::Vector3d> estimate_normals(const std::vector<Eigen::Vector3d>& positions, int k);

// The `faces` document, version 1.
Json faces_to_json(const FaceSet& faces);
FaceSet faces_from_json(const JsonDocument& document);
// Reads a faces document; InputError naming the file and field.
FaceSet read_faces(const std::string& path);

}  // namespace tg
