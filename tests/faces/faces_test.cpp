// Region growing of planar faces on clouds sampled from meshes built here.
#include <gtest/gtest.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/random.h"
#include "faces/faces.h"
#include "support/check_refuses.h"
#include "support/sampled_object.h"
#include "support/test_meshes.h"

namespace tg {
namespace {

const Eigen::Vector3d kCentre(0.40, 0.0, 0.20);

struct TrueFace {
  Eigen::Vector3d normal;
  double area;
};

// The box of data/objects: 5 x 7 x 15 cm.
std::vector<TrueFace> box_faces() {
  return {{Eigen::Vector3d::UnitX(), 0.07 * 0.15},  {-Eigen::Vector3d::UnitX(), 0.07 * 0.15},
          {Eigen::Vector3d::UnitY(), 0.05 * 0.15},  {-Eigen::Vector3d::UnitY(), 0.05 * 0.15},
          {Eigen::Vector3d::UnitZ(), 0.05 * 0.07},  {-Eigen::Vector3d::UnitZ(), 0.05 * 0.07}};
}

double angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

double degrees(double radians) { return radians * 180.0 / 3.14159265358979323846; }

// Every true face is matched by exactly one found face with its normal
// within 2 degrees and its area within 10 %.
void expect_box_faces(const FaceSet& set) {
  ASSERT_EQ(set.faces.size(), 6u);
  for (const TrueFace& truth : box_faces()) {
    int matches = 0;
    for (const Face& face : set.faces) {
      if (degrees(angle(face.normal, truth.normal)) > 2.0) continue;
      ++matches;
      EXPECT_NEAR(face.area, truth.area, 0.10 * truth.area) << "face normal " << truth.normal.transpose();
    }
    EXPECT_EQ(matches, 1) << "true normal " << truth.normal.transpose();
  }
}

TEST(ExtractFaces, BoxGivesItsSixFaces) {
  const OrientedCloud cloud = testing::sample_cloud(testing::box_mesh(0.05, 0.07, 0.15, kCentre), 4000, 11);
  const FaceSet set = extract_faces(cloud, FaceExtractionOptions{});
  expect_box_faces(set);
  EXPECT_LE(set.unassigned_count, cloud.size() / 200);  // a few points at corners
  // The cloud's first principal component is the box's long edge.
  EXPECT_NEAR(std::abs(set.principal_component.z()), 1.0, 1e-2);
  EXPECT_NEAR((set.cloud_centroid - kCentre).norm(), 0.0, 2e-3);
}

TEST(ExtractFaces, NoisyBoxStillGivesItsSixFaces) {
  const OrientedCloud cloud = testing::sample_cloud(testing::box_mesh(0.05, 0.07, 0.15, kCentre), 4000, 12, 0.001, 5.0);
  expect_box_faces(extract_faces(cloud, FaceExtractionOptions{}));
}

TEST(ExtractFaces, BoxWithEstimatedNormals) {
  OrientedCloud cloud = testing::sample_cloud(testing::box_mesh(0.05, 0.07, 0.15, kCentre), 4000, 13);
  cloud.normals.clear();
  FaceExtractionOptions options;
  EXPECT_THROW(
      {
        try {
          extract_faces(cloud, options);
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("no normals"), std::string::npos);
          throw;
        }
      },
      InputError);
  options.estimate_normals = true;
  const FaceSet set = extract_faces(cloud, options);
  EXPECT_EQ(set.normals, "estimated");
  // Estimated normals blur across the box's edges over the normal
  // neighbourhood: the six largest faces are the box's, a little smaller
  // (their edge margins are lost), and what grows on the blurred edges is
  // tiny strips.
  ASSERT_GE(set.faces.size(), 6u);
  for (const TrueFace& truth : box_faces()) {
    int matches = 0;
    for (std::size_t f = 0; f < 6; ++f) {
      if (degrees(angle(set.faces[f].normal, truth.normal)) > 2.0) continue;
      ++matches;
      EXPECT_NEAR(set.faces[f].area, truth.area, 0.25 * truth.area);
    }
    EXPECT_EQ(matches, 1) << "true normal " << truth.normal.transpose();
  }
  for (std::size_t f = 6; f < set.faces.size(); ++f) EXPECT_LT(set.faces[f].area, 0.05 * 0.05 * 0.07);
}

TEST(ExtractFaces, CylinderCapsAreLargestAndSideFacesArePlanar) {
  const FaceExtractionOptions options;
  const OrientedCloud cloud = testing::sample_cloud(testing::cylinder_mesh(0.03, 0.12, 96, kCentre), 5000, 14);
  const FaceSet set = extract_faces(cloud, options);
  ASSERT_GE(set.faces.size(), 3u);
  EXPECT_GT(std::abs(set.faces[0].normal.z()), std::cos(2.0 * 3.14159265 / 180.0));
  EXPECT_GT(std::abs(set.faces[1].normal.z()), std::cos(2.0 * 3.14159265 / 180.0));
  EXPECT_LT(set.faces[0].normal.z() * set.faces[1].normal.z(), 0.0);  // one cap each
  const double cap = 3.14159265 * 0.03 * 0.03;
  EXPECT_NEAR(set.faces[0].area, cap, 0.10 * cap);
  for (std::size_t f = 2; f < set.faces.size(); ++f) {
    const Face& face = set.faces[f];
    EXPECT_LT(face.area, set.faces[1].area);
    double largest = 0.0;
    for (int m : face.members) largest = std::max(largest, angle(cloud.normals[static_cast<std::size_t>(m)], face.normal));
    EXPECT_LE(largest, options.angle_threshold + 1e-9) << "face " << face.id;
    EXPECT_NEAR(face.max_normal_deviation, largest, 1e-9);
    // Never wrapping around: the member normals span at most 2 thresholds.
    EXPECT_LT(face.members.size(), cloud.size() / 4);
  }
}

TEST(ExtractFaces, FacesAreSortedByAreaThenId) {
  const OrientedCloud cloud = testing::sample_cloud(testing::cylinder_mesh(0.03, 0.12, 96, kCentre), 3000, 15);
  const FaceSet set = extract_faces(cloud, FaceExtractionOptions{});
  for (std::size_t i = 1; i < set.faces.size(); ++i) {
    const Face& a = set.faces[i - 1];
    const Face& b = set.faces[i];
    EXPECT_TRUE(a.area > b.area || (a.area == b.area && a.id < b.id));
  }
}

TEST(ExtractFaces, FaceGeometryOfOneSquare) {
  // A 4 x 4 grid on the plane z = 0.2, normals +Z: one face whose hull is
  // the 3 cm x 3 cm square.
  OrientedCloud cloud;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      cloud.positions.emplace_back(0.01 * i, 0.01 * j, 0.2);
      cloud.normals.emplace_back(0, 0, 1);
    }
  }
  const FaceSet set = extract_faces(cloud, FaceExtractionOptions{});
  ASSERT_EQ(set.faces.size(), 1u);
  const Face& face = set.faces[0];
  EXPECT_EQ(face.members.size(), 16u);
  EXPECT_NEAR(face.area, 0.03 * 0.03, 1e-12);
  EXPECT_EQ(face.boundary.size(), 4u);
  EXPECT_NEAR((face.centroid - Eigen::Vector3d(0.015, 0.015, 0.2)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((face.normal - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_EQ(face.normal_method, "plane_fit");
  EXPECT_NEAR(face.rms_residual, 0.0, 1e-12);
}

TEST(ExtractFaces, DegenerateCloudsGiveValidResults) {
  const FaceExtractionOptions options;
  EXPECT_TRUE(extract_faces(OrientedCloud{}, options).faces.empty());

  OrientedCloud three;
  three.positions = {{0, 0, 0}, {0.01, 0, 0}, {0, 0.01, 0}};
  three.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  const FaceSet few = extract_faces(three, options);
  EXPECT_TRUE(few.faces.empty());  // below min_points
  EXPECT_EQ(few.unassigned_count, 3u);

  OrientedCloud line;
  for (int i = 0; i < 20; ++i) {
    line.positions.emplace_back(0.005 * i, 0, 0);
    line.normals.emplace_back(0, 0, 1);
  }
  const FaceSet on_line = extract_faces(line, options);
  ASSERT_EQ(on_line.faces.size(), 1u);
  EXPECT_EQ(on_line.faces[0].normal_method, "mean_normal");  // a line fixes no plane
  EXPECT_NEAR((on_line.faces[0].normal - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_EQ(on_line.faces[0].area, 0.0);

  OrientedCloud broken = three;
  broken.normals[1] = Eigen::Vector3d::Zero();
  broken.positions[2].x() = std::nan("");
  const FaceSet skipped = extract_faces(broken, options);
  EXPECT_TRUE(skipped.faces.empty());

  OrientedCloud inconsistent = three;
  inconsistent.normals.pop_back();
  EXPECT_THROW(extract_faces(inconsistent, options), InputError);

  OrientedCloud no_normals = three;
  no_normals.normals.clear();
  FaceExtractionOptions estimate;
  estimate.estimate_normals = true;
  EXPECT_TRUE(extract_faces(no_normals, estimate).faces.empty());
}

TEST(ExtractFaces, RadiusNeighbourhoodGivesTheSameBoxFaces) {
  const OrientedCloud cloud = testing::sample_cloud(testing::box_mesh(0.05, 0.07, 0.15, kCentre), 4000, 16);
  FaceExtractionOptions options;
  options.radius = 0.008;
  expect_box_faces(extract_faces(cloud, options));
}

// The neighbour search and the normal estimation share the points between
// threads: every thread count gives the same document, byte for byte, on the
// k-nearest path with estimated normals (one shared search), with given
// normals, and on the radius path.
TEST(ExtractFaces, TheThreadCountDoesNotChangeTheFaces) {
  OrientedCloud estimated = testing::sample_cloud(testing::box_mesh(0.05, 0.07, 0.15, kCentre), 3001, 17, 0.001, 5.0);
  estimated.normals.clear();
  const OrientedCloud given = testing::sample_cloud(testing::box_mesh(0.05, 0.07, 0.15, kCentre), 3001, 18, 0.001, 5.0);
  FaceExtractionOptions estimate;
  estimate.estimate_normals = true;
  FaceExtractionOptions radius;
  radius.radius = 0.008;
  const std::vector<std::pair<const OrientedCloud*, FaceExtractionOptions>> cases = {
      {&estimated, estimate}, {&given, FaceExtractionOptions{}}, {&given, radius}};
  for (const auto& [cloud, options] : cases) {
    const std::string one_thread = faces_to_json(extract_faces(*cloud, options)).dump();
    EXPECT_GT(one_thread.size(), 1000u);
    for (const int threads : {2, 3, 7}) {
      FaceExtractionOptions threaded = options;
      threaded.threads = threads;
      EXPECT_EQ(faces_to_json(extract_faces(*cloud, threaded)).dump(), one_thread) << threads << " threads";
    }
  }
}

// The k-nearest lists are pcl::KdTreeFLANN's, order and ties included: on a
// grid (every point has several neighbours at exactly the same distance), on
// a random cloud, and with k above the point count; with 1 and 3 threads.
TEST(NearestNeighbours, NearestListsAreKdTreeFlanns) {
  std::vector<std::vector<Eigen::Vector3d>> clouds(3);
  for (int x = 0; x < 14; ++x)
    for (int y = 0; y < 13; ++y)
      for (int z = 0; z < 11; ++z) clouds[0].emplace_back(0.3 + 0.01 * x, -0.1 + 0.01 * y, 0.2 + 0.01 * z);
  Random random(5);
  for (int i = 0; i < 4000; ++i) clouds[1].push_back(Eigen::Vector3d(random.uniform(0, 0.1), random.uniform(0, 0.1), random.uniform(0, 0.02)));
  clouds[2] = {{0, 0, 0}, {0.01, 0, 0}, {0, 0.01, 0}, {0.01, 0.01, 0}, {0.02, 0, 0}};
  int ties = 0;
  for (const std::vector<Eigen::Vector3d>& positions : clouds) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
    for (const Eigen::Vector3d& p : positions) {
      cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
    }
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setInputCloud(cloud);
    for (const int k : {12, 16}) {
      std::vector<std::vector<int>> expected(positions.size());
      pcl::Indices found;
      std::vector<float> distances;
      for (std::size_t i = 0; i < positions.size(); ++i) {
        tree.nearestKSearch((*cloud)[i], k, found, distances);
        expected[i].assign(found.begin(), found.end());
        for (std::size_t j = 1; j < distances.size(); ++j) ties += distances[j] == distances[j - 1] ? 1 : 0;
      }
      EXPECT_EQ(nearest_neighbours(positions, k), expected) << positions.size() << " points, k " << k;
      EXPECT_EQ(nearest_neighbours(positions, k, 3), expected) << positions.size() << " points, k " << k;
    }
  }
  EXPECT_GT(ties, 10000);  // the grid's equal distances are exercised
}

TEST(ExtractFaces, OptionsAreChecked) {
  using testing::check_refuses;
  EXPECT_TRUE(check_refuses<FaceExtractionOptions>([](auto& o) { o.threads = 0; }));
  EXPECT_TRUE(check_refuses<FaceExtractionOptions>([](auto& o) { o.angle_threshold = 0.0; }));
  EXPECT_TRUE(check_refuses<FaceExtractionOptions>([](auto& o) { o.neighbours = 1; }));
  EXPECT_TRUE(check_refuses<FaceExtractionOptions>([](auto& o) { o.max_plane_distance = -1.0; }));
}

TEST(FacesDocument, RoundTrip) {
  const OrientedCloud cloud = testing::sample_cloud(testing::box_mesh(0.05, 0.07, 0.15, kCentre), 1000, 17);
  FaceSet set = extract_faces(cloud, FaceExtractionOptions{});
  set.source = "box.ply";
  const Json json = faces_to_json(set);
  EXPECT_EQ(json.at("format"), "faces");
  EXPECT_EQ(json.at("version"), 1);
  const FaceSet back = faces_from_json(JsonDocument::parse(format_json(json), "faces.json", "faces", 1));
  ASSERT_EQ(back.faces.size(), set.faces.size());
  for (std::size_t i = 0; i < set.faces.size(); ++i) {
    EXPECT_EQ(back.faces[i].id, set.faces[i].id);
    EXPECT_EQ(back.faces[i].members, set.faces[i].members);
    EXPECT_NEAR((back.faces[i].normal - set.faces[i].normal).norm(), 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(back.faces[i].area, set.faces[i].area);
    EXPECT_EQ(back.faces[i].boundary.size(), set.faces[i].boundary.size());
  }
  EXPECT_EQ(format_json(faces_to_json(back)), format_json(json));
}

TEST(FacesDocument, RejectsWrongFormatAndBadFields) {
  EXPECT_THROW(JsonDocument::parse(R"({"format": "grasps", "version": 1})", "x.json", "faces", 1), InputError);
  EXPECT_THROW(JsonDocument::parse(R"({"format": "faces", "version": 2})", "x.json", "faces", 1), InputError);
  const std::string bad_normal = R"({"format": "faces", "version": 1,
    "cloud": {"centroid": [0, 0, 0], "principal_component": [1, 0, 0]},
    "faces": [{"id": 0, "members": [], "centroid": [0, 0, 0], "normal": [0, 0, 2], "area": 0, "boundary": []}]})";
  try {
    faces_from_json(JsonDocument::parse(bad_normal, "x.json", "faces", 1));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("normal"), std::string::npos);
  }
}

}  // namespace
}  // namespace tg
