/// @file
/// `cdprsim workspace MODEL [--resolution M] [--wrench-box FX FY FZ MX MY MZ] [--orientation RX RY
/// RZ] [--scenario S] [--v-max V] [--a-max A] [--direction DX DY DZ]... [--out DIR] [--force]
/// [--json] [--threads N]`: the wrench-feasible, wrench-closure and (with drives) actuator
/// workspace of any model on a grid (docs/workspace.md). DIR gets points.csv and summary.json
/// (written last, atomically). Exit codes: 0 ok, 2 bad model (FileError, thrown to main), 64 bad
/// command line or a foreign --out folder, 130 interrupted.
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace cdpr::cli {

struct WorkspaceCommand {
  CLI::App* command{nullptr};  ///< the `workspace` subcommand (test ->parsed())
  std::function<int()> run;    ///< runs it; owns the option storage
};

/// Adds the `workspace` subcommand to app.
[[nodiscard]] WorkspaceCommand register_workspace_command(CLI::App& app);

}  // namespace cdpr::cli
