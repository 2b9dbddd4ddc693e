#pragma once
// Scoring a contact cloud against the true object mesh, which the planning
// stages never see (docs/formats/cloud-report.md):
//   coverage        share of the mesh area within `coverage_radius` of some
//                   contact; measured on area-weighted random samples of the
//                   surface (a fixed seed, one sample per
//                   coverage_sample_spacing^2 of area), each sample standing
//                   for an equal share of the area
//   accuracy        distance of each contact to the mesh (mean, max, ...)
//   normal error    angle between each contact's normal and the mesh normal
//                   at its nearest mesh point (mean, 90th percentile, ...)
//   coverage curve  coverage counting only the contacts made up to control
//                   step s, for s at regular intervals (needs `step`)

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/cloud.h"
#include "core/json_io.h"
#include "core/mesh.h"
#include "scene/scene.h"

namespace tg {

struct CloudEvaluationOptions {
  // R: a mesh point is covered when a contact lies within this distance (m);
  // 5 mm, half a fingertip sensor's radius: a touch vouches for the surface
  // right under the pad, not for the whole patch the pad might have felt
  // (--radius 0.01 gives the fingertip-sized patch).
  double coverage_radius = 0.005;
  // Mean spacing of the coverage samples (m): area / spacing^2 samples,
  // rounded, are drawn (at least 1000, at most 2 000 000).
  double coverage_sample_spacing = 0.001;
  // Seed of the coverage samples (fixed, so reports compare across clouds).
  std::uint64_t sample_seed = 1;
  // Contacts within this distance of the mesh count as accurate (m).
  double accuracy_threshold = 0.002;
  // Control steps between points of the coverage curve.
  std::uint32_t curve_interval = 100;

  // Throws InputError naming the bad option.
  void check() const;
  Json to_json() const;
};

class OptionList;
// The one declaration of the options above (cloud_evaluation.cpp); evaluate-cloud registers them from it.
void declare_options(OptionList& list, CloudEvaluationOptions& options);

struct DistanceStatistics {
  std::size_t count = 0;
  double mean = 0.0;
  double median = 0.0;
  double p90 = 0.0;
  double p95 = 0.0;
  double max = 0.0;
};

struct CloudEvaluation {
  std::size_t contacts = 0;
  std::vector<std::size_t> contacts_per_sensor;   // kSensorCount entries when the cloud has sensors
  double mesh_area = 0.0;                         // m^2
  std::size_t coverage_samples = 0;
  double coverage = 0.0;                          // [0, 1]
  DistanceStatistics distance;                    // contact to mesh (m)
  double within_threshold = 0.0;                  // share of contacts within accuracy_threshold
  std::optional<DistanceStatistics> normal_error_deg;  // absent when the cloud has no normals
  // [step, coverage] at 0, interval, 2 interval, ... up to the first multiple
  // of the interval at or after the last contact's step; empty without steps.
  std::vector<std::pair<std::uint32_t, double>> coverage_curve;
};

// Scores `cloud` (world frame) against `mesh_W` (the true mesh, posed in the
// world). An empty cloud is valid: coverage 0, no distance statistics.
// Throws InputError when the mesh has no area.
CloudEvaluation evaluate_cloud(const OrientedCloud& cloud, const TriangleMesh& mesh_W,
                               const CloudEvaluationOptions& options);

// The "cloud-report" document, version 1.
Json cloud_report_to_json(const CloudEvaluation& evaluation, const CloudEvaluationOptions& options,
                          const std::string& cloud_path, const std::string& mesh_path,
                          const std::optional<std::string>& scene_path);

}  // namespace tg
