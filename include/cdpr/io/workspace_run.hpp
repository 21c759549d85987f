/// @file
/// One workspace grid (docs/workspace.md) from its settings to its summary.json: the model (or a
/// scenario's, for the actuator criterion with its drives and task envelope), the grid options,
/// the evaluation and, with a folder, points.csv and summary.json. `cdprsim workspace` runs
/// through it; a sweep calls it on one thread and keeps the summary.
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cdpr/io/model_io.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/statics/wrench_workspace.hpp"

namespace cdpr::io {

/// The settings of a workspace grid, as `cdprsim workspace` takes them (its option names in the
/// messages).
struct WorkspaceRequest {
  std::string model;  ///< built-in model name or path
  /// The model's text in place of the file `model` names (a sweep's variant of it); with a
  /// scenario, also in place of the scenario's model.
  std::optional<ModelText> model_text;
  std::string scenario;             ///< the actuator criterion's drives and task; empty: none
  int resolution{21};               ///< grid points per axis
  std::vector<double> wrench_box;   ///< empty or FX FY FZ [N] MX MY MZ [N m] half-widths
  std::vector<double> orientation;  ///< empty or RX RY RZ [rad] (rigid bodies)
  std::optional<double> v_max;      ///< [m/s]; default: the scenario's peak speed, or 0
  std::optional<double> a_max;      ///< [m/s^2]; default: the scenario's peak, or 0
  std::vector<double> directions;   ///< DX DY DZ per direction of motion; empty: 26 grid ones
  int threads{0};                   ///< 0: every core
};

/// A request resolved: the robot, the grid options (pointing into `any`: not copied or moved),
/// the drives' description for the summary and the model's source.
struct WorkspaceSetup {
  WorkspaceSetup() = default;
  WorkspaceSetup(const WorkspaceSetup&) = delete;
  WorkspaceSetup& operator=(const WorkspaceSetup&) = delete;
  std::optional<AnyModel> any;
  WrenchWorkspaceOptions options;
  nlohmann::ordered_json actuator_source;  ///< null without the actuator criterion
  std::string source;                      ///< "builtin:NAME" or the model's path
};

/// Resolves request into setup. Throws InvalidArgument for a setting out of range or one that
/// does not fit the model (the message names the command's option), FileError for a model or
/// scenario file the loaders refuse.
void prepare_workspace(const WorkspaceRequest& request, WorkspaceSetup& setup);

struct WorkspaceRun {
  bool interrupted{false};  ///< stopped: nothing else set, no summary.json written
  WrenchWorkspaceResult result;
  nlohmann::ordered_json summary;  ///< summary.json as written (or as it would be)
};

/// Evaluates the grid of setup and, with out_dir (prepared here: FolderRefused unless new,
/// empty, a cdprsim result, or force), writes points.csv and then summary.json. Throws
/// InvalidArgument (settings the evaluator refuses), FolderRefused, FileError.
[[nodiscard]] WorkspaceRun run_workspace(const WorkspaceSetup& setup, const std::string& out_dir,
                                         bool force, const std::atomic<bool>* stop);

}  // namespace cdpr::io
