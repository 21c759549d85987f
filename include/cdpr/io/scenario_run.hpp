/// @file
/// One scenario run, from a loaded Scenario to its summary.json: the reference check before the
/// run, the simulation (3-DOF core or general robot, a hanging carrier with its point-mass
/// twin), the comparisons a scenario asks for and the summary. `simulate` writes the result
/// folder through it; a sweep calls it without a folder and keeps the summary only.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cdpr/io/scenario.hpp"
#include "cdpr/types.hpp"

namespace cdpr::io {

struct ScenarioRunOptions {
  /// The result folder (RunFolder or RobotRunFolder); empty: no folder, no series, the summary
  /// is only returned (it then has no `series` block).
  std::string out_dir;
  bool force{false};  ///< write into a non-empty out_dir that is not a cdprsim result
  /// 3-DOF runs: run this many times and report the median wall time (timing; the extra runs
  /// write nothing).
  int repeat{1};
  const std::atomic<bool>* stop{nullptr};  ///< polled once per control tick (SIGINT)
  std::function<void(double)> on_sample;   ///< called with every recorded sample's time [s]
  /// 3-DOF runs (cdprsim track): a reference source in place of the trajectory, its columns at
  /// the end of timeseries.csv, and summary keys made after the run (merged into the summary).
  /// A source holds the run's state: with one the run is not repeated.
  ReferenceSource* reference{nullptr};
  std::vector<std::string> source_columns;
  std::function<nlohmann::ordered_json()> extra_summary;
};

/// A reference refused before simulating: where it first fails and why.
struct ReferenceRefusal {
  double t{0.0};                ///< [s]
  Vec3 position{Vec3::Zero()};  ///< the reference position there [m]
  std::string reason;
};

struct ScenarioRunResult {
  std::optional<ReferenceRefusal> refused;  ///< set: nothing ran, summary is null
  nlohmann::ordered_json summary;           ///< summary.json as written (or as it would be)
  SimulationStatus status{SimulationStatus::kCompleted};
  double stop_time{0.0};  ///< where a stopped run (interrupted, out of rope) ended [s]
  /// Interrupted during the reference check, before the run: nothing ran, nothing was written
  /// (status kInterrupted, summary null).
  bool interrupted_in_check{false};
  double blow_up_time{0.0};  ///< [s]
  std::string stop_reason;   ///< why an out-of-rope run stopped
};

/// Runs scenario as `cdprsim simulate` does (docs/scenario-format.md sec. 8). The 3-DOF core's
/// reference is checked first with the exact map (check_trajectory(): slack, rated load,
/// workspace), a general robot's against the frame box at every control instant. Throws
/// FolderRefused, FileError (folder writes) and InvalidArgument (settings the simulator refuses).
[[nodiscard]] ScenarioRunResult run_scenario(Scenario scenario, const ScenarioRunOptions& options);

/// The summary of a general robot's run without its `series` block (RobotRunFolder::finish()
/// adds it); a non-null point_mass is added as `point_mass_comparison`.
[[nodiscard]] nlohmann::ordered_json robot_summary_json(const Scenario& scenario,
                                                        const RobotSimulationResult& result,
                                                        const nlohmann::ordered_json& point_mass);

}  // namespace cdpr::io
