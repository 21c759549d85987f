/// @file
/// `cdprsim choose TASK [--out DIR] [--force] [--json] [--threads N] [--yes]`: CPR-ACM, the
/// actuator choice for a task (docs/choose.md). DIR gets choices.csv, chosen/workspace,
/// chosen/run and summary.json (written last, atomically). Exit codes: 0 some candidate feasible,
/// 2 bad task or model (FileError, thrown to main), 3 no candidate feasible (the folder is still
/// written), 7 a candidate's duty run estimated above 5e7 steps or 1 GB without --yes (nothing
/// written), 64 bad command line or a foreign --out folder, 130 interrupted.
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace cdpr::cli {

struct ChooseCommand {
  CLI::App* command{nullptr};  ///< the `choose` subcommand (test ->parsed())
  std::function<int()> run;    ///< runs it; owns the option storage
};

struct ChooseOptions {
  std::string task;  ///< task file or built-in name
  std::string out;   ///< empty: no folder
  bool force{false};
  bool json{false};
  bool quiet{false};  ///< print nothing (the demo)
  int threads{0};     ///< 0: all cores
  bool yes{false};    ///< run even when a candidate's duty run is estimated very large
};

/// Runs the choice; returns the exit code (exceptions as the other commands: FileError, ...).
int run_choose(const ChooseOptions& options);

/// Adds the `choose` subcommand to app.
[[nodiscard]] ChooseCommand register_choose_command(CLI::App& app);

}  // namespace cdpr::cli
