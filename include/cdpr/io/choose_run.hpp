/// @file
/// One actuator choice (CPR-ACM, docs/choose.md) from a loaded task to its summary.json: every
/// candidate evaluated on a thread pool, ranked, the Pareto front, the power comparison and,
/// with a folder, choices.csv, the chosen candidate's workspace and duty run (chosen/) and
/// summary.json last and atomically. `cdprsim choose` writes its folder through it; a sweep
/// calls it on one thread and keeps the summary.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cdpr/io/actuator_choice.hpp"

namespace cdpr::io {

struct ChooseRunOptions {
  std::string out_dir;  ///< the result folder; empty: none (the summary is only returned)
  bool force{false};    ///< write into a non-empty out_dir that is not a cdprsim result
  int threads{0};       ///< candidates evaluated at once; 0: every core
  const std::atomic<bool>* stop{nullptr};  ///< polled before each candidate (SIGINT)
};

struct ChooseRun {
  /// Stopped before every candidate ran: nothing else is set, no summary.json written.
  bool interrupted{false};
  bool any_feasible{false};
  int threads{1};  ///< used
  std::vector<DriveCandidate> candidates;
  std::vector<ChoiceResult> results;  ///< by candidate index
  std::vector<int> ranking;           ///< candidate indices, best first (rank_choices())
  std::vector<int> front;             ///< pareto_front()
  nlohmann::ordered_json summary;     ///< summary.json as written (or as it would be)
};

/// Runs the choice for task as `cdprsim choose` does (docs/choose.md sec. 4-6): the candidates
/// of the built-in catalogue, each a pure function of its index (the same for any threads).
/// Throws FolderRefused, FileError (folder writes).
[[nodiscard]] ChooseRun run_choose_task(const ChooseTask& task, const ChooseRunOptions& options);

}  // namespace cdpr::io
