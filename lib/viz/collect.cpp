#include "viz/collect.h"

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/json_io.h"
#include "faces/faces.h"
#include "grasp/grasp.h"
#include "viz/figures.h"
#include "viz/number_text.h"

namespace tg {

namespace {

using viz::number;

std::string optional_number(const JsonView& parent, const std::string& key, double scale) {
  const auto value = parent.find(key);
  if (!value || value->is_null()) return "";
  return number(value->number() * scale);
}

// The run's status file (pipelines/sweep.mk): "ok", or "failed" and the
// first error line. A run without one counts as ok.
struct RunStatus {
  bool failed = false;
  std::string message;
};

RunStatus read_status(const std::string& dir) {
  RunStatus status;
  std::ifstream in(dir + "/status");
  std::string first;
  if (!in || !std::getline(in, first)) return status;
  status.failed = first == "failed";
  std::getline(in, status.message);
  return status;
}

bool exists(const std::string& path) {
  std::error_code error;
  return std::filesystem::is_regular_file(path, error);
}

}  // namespace

std::vector<std::string> collected_numeric_columns(const CollectOptions& options) {
  std::vector<std::string> columns = {"contacts", "faces", "pairs", "affordances", "best_score"};
  if (options.with_report) {
    for (const char* c : {"coverage", "distance_mean_mm", "normal_error_mean_deg"}) columns.push_back(c);
  }
  return columns;
}

std::vector<std::string> collected_rate_columns(const CollectOptions& options) {
  if (options.with_result) return {"success"};
  return {};
}

Table collect_results(const Table& manifest, const CollectOptions& options) {
  Table table;
  table.columns = manifest.columns;
  for (const std::string& c : collected_numeric_columns(options)) table.columns.push_back(c);
  if (options.with_result) {
    table.columns.push_back("success");
    table.columns.push_back("reason");
  }
  table.columns.push_back("status");
  for (const auto& row : manifest.rows) {
    const std::string dir = row.front();
    const RunStatus status = read_status(dir);
    // A file a failed run did not make leaves its cells empty; any other
    // missing file is an error (read_* names it).
    auto available = [&](const std::string& name) { return !status.failed || exists(dir + "/" + name); };
    std::vector<std::string> out = row;
    if (available("faces.json")) {
      const FaceSet faces = read_faces(dir + "/faces.json");
      out.push_back(std::to_string(faces.point_count));
      out.push_back(std::to_string(faces.faces.size()));
    } else {
      out.insert(out.end(), 2, "");
    }
    if (available("grasps.json")) {
      const GraspSet grasps = read_grasps(dir + "/grasps.json");
      out.push_back(std::to_string(grasps.affordances.size()));
      out.push_back(std::to_string(grasps.valid_count()));
      out.push_back(grasps.affordances.empty() ? std::string() : number(grasps.affordances.front().filters.score));
    } else {
      out.insert(out.end(), 3, "");
    }
    if (options.with_report) {
      if (available("report.json")) {
        const JsonDocument report = read_cloud_report(dir + "/report.json");
        const JsonView root = report.root();
        out.push_back(number(root.at("coverage").at("value").number()));
        out.push_back(optional_number(root.at("accuracy"), "mean", 1000.0));
        const JsonView normal_error = root.at("normal_error_deg");
        out.push_back(normal_error.is_null() ? std::string() : optional_number(normal_error, "mean", 1.0));
      } else {
        out.insert(out.end(), 3, "");
      }
    }
    if (options.with_result) {
      if (available("result.json")) {
        const JsonDocument result = JsonDocument::read(dir + "/result.json", "result", 1);
        const JsonView root = result.root();
        out.push_back(root.at("success").boolean() ? "true" : "false");
        const auto reason = root.find("reason");
        out.push_back(reason && !reason->is_null() ? reason->string() : std::string());
      } else {
        // The pipeline did not get to a grasp: for the sweep that is a failure.
        out.push_back("false");
        out.push_back("run_failed");
      }
    }
    out.push_back(status.failed ? "failed: " + status.message : "ok");
    table.rows.push_back(out);
  }
  return table;
}

}  // namespace tg
