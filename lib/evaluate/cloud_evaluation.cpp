#include "evaluate/cloud_evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "core/constants.h"
#include "core/error.h"
#include "core/option_list.h"
#include "core/random.h"
#include "object_mesh/mesh_distance.h"
#include "object_mesh/sampling.h"

namespace tg {

namespace {

constexpr std::size_t kMinCoverageSamples = 1000;
constexpr std::size_t kMaxCoverageSamples = 2000000;
constexpr std::uint32_t kNeverCovered = std::numeric_limits<std::uint32_t>::max();

// The contacts in uniform cells of edge R, each cell's points contiguous,
// for "the earliest contact within R of this sample".
class ContactCells {
 public:
  ContactCells(const std::vector<Eigen::Vector3d>& points, double cell_size)
      : points_(points), inverse_cell_(1.0 / cell_size) {
    for (std::size_t i = 0; i < points.size(); ++i) cells_[key(cell_of(points[i]))].push_back(i);
  }

  // Calls visit(i) for every contact within radius of p.
  template <typename Visit>
  void for_each_within(const Eigen::Vector3d& p, double radius, Visit&& visit) const {
    const Eigen::Vector3i low = cell_of(p - Eigen::Vector3d::Constant(radius));
    const Eigen::Vector3i high = cell_of(p + Eigen::Vector3d::Constant(radius));
    const double r2 = radius * radius;
    for (int x = low.x(); x <= high.x(); ++x) {
      for (int y = low.y(); y <= high.y(); ++y) {
        for (int z = low.z(); z <= high.z(); ++z) {
          const auto found = cells_.find(key(Eigen::Vector3i(x, y, z)));
          if (found == cells_.end()) continue;
          for (const std::size_t i : found->second) {
            if ((points_[i] - p).squaredNorm() <= r2) visit(i);
          }
        }
      }
    }
  }

 private:
  Eigen::Vector3i cell_of(const Eigen::Vector3d& p) const {
    return (p * inverse_cell_).array().floor().cast<int>().matrix();
  }
  static std::uint64_t key(const Eigen::Vector3i& c) {
    const auto pack = [](int v) { return static_cast<std::uint64_t>(v + (1 << 20)) & ((std::uint64_t(1) << 21) - 1); };
    return pack(c.x()) | (pack(c.y()) << 21) | (pack(c.z()) << 42);
  }

  const std::vector<Eigen::Vector3d>& points_;
  double inverse_cell_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

// Nearest-rank statistics of a list of values.
DistanceStatistics statistics_of(std::vector<double> values) {
  DistanceStatistics s;
  s.count = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  double sum = 0.0;
  for (const double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  const auto rank = [&values](double q) {
    const double r = std::ceil(q * static_cast<double>(values.size()));
    const std::size_t index = static_cast<std::size_t>(std::max(1.0, r)) - 1;
    return values[std::min(index, values.size() - 1)];
  };
  s.median = rank(0.5);
  s.p90 = rank(0.9);
  s.p95 = rank(0.95);
  s.max = values.back();
  return s;
}

Json statistics_to_json(const DistanceStatistics& s) {
  // Without values every statistic but the count is null.
  const auto value = [&](double v) { return s.count == 0 ? Json(nullptr) : Json(v); };
  return Json{{"count", s.count},         {"mean", value(s.mean)}, {"median", value(s.median)},
              {"p90", value(s.p90)},      {"p95", value(s.p95)},   {"max", value(s.max)}};
}

// Accuracy and normal error through the closest mesh point of each contact.
void measure_accuracy(const OrientedCloud& cloud, const TriangleMesh& mesh_W, const CloudEvaluationOptions& options,
                      CloudEvaluation& result) {
  const MeshDistance distance(mesh_W);
  std::vector<double> distances;
  std::vector<double> angles_deg;
  distances.reserve(cloud.size());
  std::size_t within = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const ClosestPoint c = distance.closest(cloud.positions[i]);
    distances.push_back(c.distance);
    if (c.distance <= options.accuracy_threshold) ++within;
    if (cloud.has_normals()) {
      const Eigen::Vector3d n = cloud.normals[i].normalized();
      const double cosine = std::clamp(n.dot(c.normal), -1.0, 1.0);
      angles_deg.push_back(std::acos(cosine) * 180.0 / kPi);
    }
  }
  result.distance = statistics_of(distances);
  result.within_threshold = cloud.empty() ? 0.0 : static_cast<double>(within) / static_cast<double>(cloud.size());
  if (cloud.has_normals()) result.normal_error_deg = statistics_of(angles_deg);
}

// Per sample: the earliest step of a contact within `radius` of it (0 for a
// cloud without steps), kNeverCovered when none is; and how many have one.
struct SampleCover {
  std::vector<std::uint32_t> earliest;
  std::size_t covered = 0;
};

SampleCover earliest_cover(const OrientedCloud& cloud, const std::vector<Eigen::Vector3d>& samples, double radius) {
  const ContactCells cells(cloud.positions, radius);
  SampleCover cover;
  std::vector<std::uint32_t>& earliest = cover.earliest;
  earliest.assign(samples.size(), kNeverCovered);
  for (std::size_t s = 0; s < samples.size(); ++s) {
    std::uint32_t first = kNeverCovered;
    bool any = false;
    cells.for_each_within(samples[s], radius, [&](std::size_t i) {
      any = true;
      const std::uint32_t step = cloud.has_steps() ? cloud.steps[i] : 0;
      first = std::min(first, step);
    });
    if (any) {
      ++cover.covered;
      earliest[s] = first;
    }
  }
  return cover;
}

// The share of samples covered by each multiple of `interval` up to the
// cloud's last step (rounded up to a multiple).
std::vector<std::pair<std::uint32_t, double>> coverage_curve(const std::vector<std::uint32_t>& steps,
                                                              const std::vector<std::uint32_t>& earliest,
                                                              std::uint32_t interval) {
  std::uint32_t last_step = 0;
  for (const std::uint32_t step : steps) last_step = std::max(last_step, step);
  const std::uint64_t end = (static_cast<std::uint64_t>(last_step) + interval - 1) / interval * interval;
  std::vector<std::uint32_t> sorted = earliest;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::pair<std::uint32_t, double>> curve;
  for (std::uint64_t step = 0; step <= end; step += interval) {
    const auto upto = std::upper_bound(sorted.begin(), sorted.end(), static_cast<std::uint32_t>(step));
    const double share = static_cast<double>(upto - sorted.begin()) / static_cast<double>(sorted.size());
    curve.emplace_back(static_cast<std::uint32_t>(step), share);
  }
  return curve;
}

}  // namespace

void declare_options(OptionList& list, CloudEvaluationOptions& o) {
  list.add("--radius", "coverage_radius", o.coverage_radius,
           "coverage radius R (m): mesh area within R of a contact is covered")
      .positive();
  list.add("--sample-spacing", "coverage_sample_spacing", o.coverage_sample_spacing,
           "mean spacing (m) of the area-weighted coverage samples (area / spacing^2 samples)")
      .positive();
  list.add("--sample-seed", o.sample_seed, "seed of the coverage samples");
  list.add("--accuracy-threshold", o.accuracy_threshold,
           "contacts within this distance (m) of the mesh count as accurate")
      .positive();
  list.add("--curve-interval", o.curve_interval, "control steps between points of the coverage curve").at_least(1);
}

void CloudEvaluationOptions::check() const { check_declared(*this, "cloud evaluation options"); }

Json CloudEvaluationOptions::to_json() const { return declared_to_json(*this); }

CloudEvaluation evaluate_cloud(const OrientedCloud& cloud, const TriangleMesh& mesh_W,
                               const CloudEvaluationOptions& options) {
  options.check();
  TG_DEMAND(cloud.consistent());
  CloudEvaluation result;
  result.contacts = cloud.size();
  result.mesh_area = surface_area(mesh_W);
  if (!(result.mesh_area > 0.0)) throw InputError("mesh: has no surface area");
  if (cloud.has_sensors()) {
    result.contacts_per_sensor.assign(kSensorCount, 0);
    for (const std::uint8_t s : cloud.sensors) {
      if (s < kSensorCount) ++result.contacts_per_sensor[s];
    }
  }
  measure_accuracy(cloud, mesh_W, options, result);

  // Coverage on area-weighted samples, each with the earliest step at which
  // a contact within R of it was made.
  const double wanted = result.mesh_area / (options.coverage_sample_spacing * options.coverage_sample_spacing);
  SurfaceSamplingOptions sampling;
  sampling.count = static_cast<std::size_t>(
      std::clamp(std::round(wanted), static_cast<double>(kMinCoverageSamples), static_cast<double>(kMaxCoverageSamples)));
  Random random(options.sample_seed);
  const SurfaceSamples samples = sample_surface(mesh_W, sampling, random, "mesh");
  result.coverage_samples = samples.cloud.size();
  const SampleCover cover = earliest_cover(cloud, samples.cloud.positions, options.coverage_radius);
  result.coverage =
      static_cast<double>(cover.covered) / static_cast<double>(std::max<std::size_t>(1, samples.cloud.size()));
  if (cloud.has_steps()) result.coverage_curve = coverage_curve(cloud.steps, cover.earliest, options.curve_interval);
  return result;
}

Json cloud_report_to_json(const CloudEvaluation& evaluation, const CloudEvaluationOptions& options,
                          const std::string& cloud_path, const std::string& mesh_path,
                          const std::optional<std::string>& scene_path) {
  Json report = make_document("cloud-report", 1);
  report["cloud"] = cloud_path;
  report["mesh"] = mesh_path;
  report["scene"] = scene_path ? Json(*scene_path) : Json(nullptr);
  report["options"] = options.to_json();
  report["contacts"] = evaluation.contacts;
  if (!evaluation.contacts_per_sensor.empty()) {
    Json per_sensor = Json::object();
    for (int s = 0; s < kSensorCount; ++s) {
      per_sensor[sensor_name(static_cast<Sensor>(s))] = evaluation.contacts_per_sensor[static_cast<std::size_t>(s)];
    }
    report["contacts_per_sensor"] = per_sensor;
  } else {
    report["contacts_per_sensor"] = nullptr;
  }
  report["mesh_area"] = evaluation.mesh_area;

  Json coverage;
  coverage["radius"] = options.coverage_radius;
  coverage["value"] = evaluation.coverage;
  coverage["samples"] = evaluation.coverage_samples;
  coverage["method"] = "area_weighted_random_samples";
  report["coverage"] = coverage;

  Json accuracy = statistics_to_json(evaluation.distance);
  accuracy["threshold"] = options.accuracy_threshold;
  accuracy["within_threshold"] = evaluation.contacts == 0 ? Json(nullptr) : Json(evaluation.within_threshold);
  report["accuracy"] = accuracy;

  report["normal_error_deg"] =
      evaluation.normal_error_deg ? statistics_to_json(*evaluation.normal_error_deg) : Json(nullptr);

  Json curve = Json::array();
  for (const auto& [step, share] : evaluation.coverage_curve) curve.push_back(Json::array({step, share}));
  report["coverage_curve"] = curve;
  return report;
}

}  // namespace tg
