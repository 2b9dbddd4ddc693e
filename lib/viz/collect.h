#pragma once
// One table row per run folder of a sweep (collect-results): the manifest's
// columns, then what the run's files say.
//   faces.json   contacts (the cloud's point count), faces
//   grasps.json  pairs (affordances scored), affordances (valid ones), best_score
//   report.json  coverage, distance_mean_mm, normal_error_mean_deg   (unless !with_report)
//   result.json  (unless !with_result)
//                success, reason: the ground-truth verdict of the execution
//                  (with --fallback: of the last attempt, after any retries);
//                best_success, best_reason: the best candidate's attempt
//                  alone (the first attempt; the paper's protocol);
//                attempts: affordances tried;
//                sensed_success, sensed_reason: the robot's own verdict, and
//                sensed_disagrees (true/false): it differs from success;
//                the three cells are empty for a result without the field
//                (an executor before the sensed verdict)
//   status       "ok", or "failed: <first error line>" from <run>/status
//                (pipelines/sweep.mk), when a stage of the run failed
// Each file is read with its own format's reader; a missing or invalid file
// is an InputError naming it, except the files a failed run did not make:
// their cells stay empty, and success is false with reason run_failed.

#include <string>

#include "viz/table.h"

namespace tg {

struct CollectOptions {
  // Read <run>/report.json (evaluate-cloud).
  bool with_report = true;
  // Read <run>/result.json (execute-grasp).
  bool with_result = true;
};

Table collect_results(const Table& manifest, const CollectOptions& options);

// The measured columns collect_results adds that summarise() averages, and
// the ones it turns into rates (with Wilson intervals), and the ones whose
// values it counts (the failure reasons).
std::vector<std::string> collected_numeric_columns(const CollectOptions& options);
std::vector<std::string> collected_rate_columns(const CollectOptions& options);
std::vector<std::string> collected_category_columns(const CollectOptions& options);

}  // namespace tg
