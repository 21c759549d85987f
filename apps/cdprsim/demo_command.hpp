/// @file
/// `cdprsim demo [--out DIR]` (default cdprsim-demo): the seed's CPR-A..D comparison in both
/// moment maps (run_compare) and the CWU seed case (run_cwu), their HTML reports, and
/// DIR/index.html linking them; prints a short table and the path to open. Exit code: the largest
/// of the runs'.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace cdpr::cli {

struct DemoCommand {
  CLI::App* command{nullptr};  ///< the `demo` subcommand (test ->parsed())
  std::function<int()> run;    ///< runs it; owns the option storage
};

/// Adds the `demo` subcommand to app.
[[nodiscard]] DemoCommand register_demo_command(CLI::App& app);

}  // namespace cdpr::cli
