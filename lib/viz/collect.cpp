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

std::string optional_string(const JsonView& parent, const std::string& key) {
  const auto value = parent.find(key);
  return value && !value->is_null() ? value->string() : std::string();
}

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
  // The best candidate first: the headline number (docs/evaluation.md).
  if (options.with_result) return {"best_success", "success", "sensed_success", "sensed_disagrees"};
  return {};
}

std::vector<std::string> collected_category_columns(const CollectOptions& options) {
  if (options.with_result) return {"best_reason", "reason"};
  return {};
}

Table collect_results(const Table& manifest, const CollectOptions& options) {
  Table table;
  table.columns = manifest.columns;
  for (const std::string& c : collected_numeric_columns(options)) table.columns.push_back(c);
  if (options.with_result) {
    for (const char* c : {"success", "reason", "best_success", "best_reason", "attempts", "sensed_success",
                          "sensed_reason", "sensed_disagrees"}) {
      table.columns.push_back(c);
    }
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
        const bool success = root.at("success").boolean();
        const std::string reason = optional_string(root, "reason");
        out.push_back(success ? "true" : "false");
        out.push_back(reason);
        // The best candidate is the first attempt; a run that found no valid
        // affordance made none, and its verdict is the best candidate's.
        const auto attempts_field = root.find("attempts");
        const std::vector<JsonView> attempts =
            attempts_field && !attempts_field->is_null() ? attempts_field->elements() : std::vector<JsonView>();
        const std::size_t attempt_count = attempts.size();
        if (attempt_count > 0) {
          const JsonView& best = attempts.front();
          out.push_back(best.at("success").boolean() ? "true" : "false");
          out.push_back(optional_string(best, "reason"));
        } else {
          out.push_back(success ? "true" : "false");
          out.push_back(reason);
        }
        out.push_back(std::to_string(attempt_count));
        const auto sensed = root.find("sensed_success");
        if (sensed && !sensed->is_null()) {
          out.push_back(sensed->boolean() ? "true" : "false");
          out.push_back(optional_string(root, "sensed_reason"));
          out.push_back(sensed->boolean() != success ? "true" : "false");
        } else {
          out.insert(out.end(), 3, "");
        }
      } else {
        // The pipeline did not get to a grasp: for the sweep that is a failure.
        for (const char* c : {"false", "run_failed", "false", "run_failed", "0", "", "", ""}) out.push_back(c);
      }
    }
    out.push_back(status.failed ? "failed: " + status.message : "ok");
    table.rows.push_back(out);
  }
  return table;
}

}  // namespace tg
