/// @file
/// `cdprsim sweep STUDY --out DIR [--jobs N] [--shard i/N] [--resume]`, `cdprsim sweep merge
/// DIR... --out DIR` and `cdprsim sweep slurm STUDY --shards N [--out DIR]` (docs/sweep.md).
/// Exit codes: 0 the table is complete (whatever each run's status), 2 a bad study file
/// (FileError, thrown to main), 64 a bad command line or an --out folder that is not this
/// study's sweep, 130 interrupted (the table holds the finished runs; --resume continues).
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace cdpr::cli {

struct SweepCommand {
  CLI::App* command{nullptr};  ///< the `sweep` subcommand (test ->parsed())
  std::function<int()> run;    ///< runs it; owns the option storage
};

/// Adds the `sweep` subcommand (with `merge` and `slurm`) to app.
[[nodiscard]] SweepCommand register_sweep_command(CLI::App& app);

/// The demo's study: carrier mass x kp on the paper case (cpr-a), 2 x 2 runs on every core,
/// into dir (run 3 kept). Returns the exit code; *line (if given) receives one line of its
/// figures for the demo's table.
int run_demo_sweep(const std::string& dir, std::string* line);

}  // namespace cdpr::cli
