/// @file
/// `cdprsim simulate` and `cdprsim compare` (docs/scenario-format.md sec. 8): one scenario, or the
/// seed's CPR-A..D comparison in both moment maps. `demo` reuses run_compare().
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cdpr/io/scenario.hpp"

namespace cdpr::cli {

// Options of simulate and compare.
struct RunOptions {
  std::string scenario;
  std::string out;
  std::string mapping;
  bool strict{false};
  bool json{false};
  bool quiet{false};  ///< no table or summary lines on stdout (demo prints its own)
  bool force{false};  ///< write into a non-empty --out folder that is not a cdprsim result
  bool yes{false};    ///< run even above the size thresholds (RunEstimate) without asking
  int repeat{1};
};

/// What a run adds to a scenario's plain run (cdprsim track): a reference source, its columns
/// at the end of timeseries.csv, and summary keys made after the run (merged into summary.json).
struct RunExtras {
  ReferenceSource* reference{nullptr};
  std::vector<std::string> columns;
  std::function<nlohmann::ordered_json()> summary;
};

/// One 3-DOF scenario: the check of its reference, the run into out_dir, the status messages.
/// Returns the exit code; *summary receives the run's summary when it ran.
int run_scenario(io::Scenario scenario, const std::string& mapping, const std::string& out_dir,
                 bool force, nlohmann::ordered_json* summary, int repeat = 1,
                 const RunExtras* extras = nullptr);

/// The exit code of a finished run: the run's own code if it failed, else kExitEvents when
/// strict and the summary counts any event (said on stderr as "cdprsim COMMAND: --strict: ..."),
/// else kExitOk.
int run_exit_code(const char* command, int code, const nlohmann::ordered_json& summary,
                  bool strict);

/// `simulate`: returns the exit code.
int run_simulate(const RunOptions& options);

/// `compare`: runs CPR-A..D, writes DIR/comparison.csv, DIR/comparison.json and one folder per
/// run; returns the exit code. *comparison (if given) receives comparison.json.
int run_compare(const RunOptions& options, nlohmann::ordered_json* comparison = nullptr);

}  // namespace cdpr::cli
