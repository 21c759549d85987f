/// @file
/// `cdprsim cwu SCENARIO [--out DIR] [--json] [--form exact|physical|seed_literal]`: one CWU
/// winch with a hanging load (cdpr/io/cwu_scenario.hpp). Writes DIR/timeseries.csv and
/// DIR/summary.json (default DIR: cdprsim-out/cwu-NAME); prints the summary as JSON with --json,
/// else a few lines. The rows are written as the run produces them. Exit codes: 0 ok, 2 bad
/// scenario file (FileError, thrown to main), 4 the run left the winch's range, 7 a very large
/// run refused without --yes (nothing written), 130 SIGINT/SIGTERM (the rows up to then and a
/// summary with status interrupted).
///
/// Use from register_commands():
///   const CwuCommand cwu = register_cwu_command(app);
///   ... in the returned closure: if (cwu.command->parsed()) return cwu.run();
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace cdpr::cli {

struct CwuOptions {
  std::string scenario;
  std::string out;
  std::string form;
  bool json{false};
  bool quiet{false};  ///< no summary lines on stdout (demo prints its own)
  bool force{false};  ///< write into a non-empty --out folder that is not a cdprsim result
  bool yes{false};    ///< run even above the size thresholds (io::RunEstimate) without asking
};

/// Runs a CWU scenario and writes its result folder; returns the exit code.
int run_cwu(const CwuOptions& options);

struct CwuCommand {
  CLI::App* command{nullptr};  ///< the `cwu` subcommand (test ->parsed())
  std::function<int()> run;    ///< runs it; owns the option storage
};

/// Adds the `cwu` subcommand to app.
[[nodiscard]] CwuCommand register_cwu_command(CLI::App& app);

}  // namespace cdpr::cli
