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
#include <nlohmann/json.hpp>

#include "cdpr/statics/wrench_workspace.hpp"

namespace cdpr::cli {

struct WorkspaceCommand {
  CLI::App* command{nullptr};  ///< the `workspace` subcommand (test ->parsed())
  std::function<int()> run;    ///< runs it; owns the option storage
};

/// Adds the `workspace` subcommand to app.
[[nodiscard]] WorkspaceCommand register_workspace_command(CLI::App& app);

/// Writes DIR/points.csv and then DIR/summary.json (last, atomically) of a workspace result as
/// `workspace --out` does (DIR prepared by the caller); `actuator_source` describes the drives
/// (null without the actuator criterion). Returns the summary. Throws FileError.
nlohmann::ordered_json write_workspace_folder(const std::string& dir, const std::string& source,
                                              const CableRobot& robot,
                                              const WrenchWorkspaceResult& result,
                                              const WrenchWorkspaceEvaluator& evaluator,
                                              const WrenchWorkspaceOptions& options,
                                              const nlohmann::ordered_json& actuator_source);

}  // namespace cdpr::cli
