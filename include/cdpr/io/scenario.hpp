/// @file
/// Scenario files (strict YAML, docs/scenario-format.md): model, actuators, trajectory,
/// disturbance, controller, integrator, duration and outputs of one simulation.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cdpr/dynamics/drive_train.hpp"
#include "cdpr/model/cable_robot.hpp"
#include "cdpr/model/robot_model.hpp"
#include "cdpr/sim/robot_simulation.hpp"
#include "cdpr/sim/simulator.hpp"
#include "cdpr/tracking/tracker.hpp"

namespace cdpr::io {

inline constexpr int kScenarioSchemaVersion = 1;

/// `duration: auto` runs to the trajectory's end plus this settle time [s]: the 0.8 s the built-in
/// paper scenarios give after their motion (3.5 s - 2.70 s, docs/scenario-format.md).
inline constexpr double kAutoSettleTime = 0.8;

/// A scenario's `tracking` block (cdprsim track, docs/tracking.md): the object's track and the
/// tracker's settings (its period is the controller's).
struct TrackingScenario {
  std::string object_type;  ///< player, vehicle, row or csv
  ObjectTrack track;
  TrackingSettings settings;
};

/// A scenario resolved into everything simulate() needs.
struct Scenario {
  std::string name;
  std::string description;
  std::string file;        ///< where it was read from ("builtin:NAME" for embedded ones)
  std::string text;        ///< the file's text, hashed into run summaries
  std::string model_text;  ///< the model file's text as loaded (built-in or file): model.yaml
  std::optional<RobotModel> model;  ///< a 3-DOF point mass on 3 winches (the seed's core)
  DriveTrains drives{};
  /// Any other model (a rigid body, or more winches): run by simulate_robot() on the general
  /// plant; `model` is then empty and `drives`, `settings` hold no robot data.
  std::optional<CableRobot> robot;
  std::vector<DriveTrain> robot_drives;  ///< one per winch
  RobotSimulationSettings robot_settings;
  /// One line per winch saying where its drive data come from (catalogue `source` labels).
  std::vector<std::string> actuator_sources;
  /// Where the model's loop tensions come from: the model file, the model's default, or the
  /// scenario's choice for its reference (RobotModel::pretension(), docs/model-format.md).
  std::string pretension_source;
  /// With a `tracking` block the reference is made online by a Tracker (cdprsim track) and
  /// `trajectory` is its precomputed twin (tracking_reference()), for the checks before a run.
  std::optional<TrackingScenario> tracking;
  Trajectory trajectory;
  Disturbance disturbance;
  SimulationSettings settings;
  /// `compare_constant_drums: true`: the summary also holds the run with every drum replaced by a
  /// constant drum of its reference radius (results.hpp, constant_drum_comparison()).
  bool compare_constant_drums{false};
  /// `duration: auto`: settings.duration is the trajectory's duration plus kAutoSettleTime.
  bool duration_auto{false};
  /// Located warnings for the user (FILE:LINE:COL: key: warning: ...), e.g. a duration that
  /// ends before the trajectory; the reader does not print them.
  std::vector<std::string> warnings;
  /// The largest tension the reference needs (check_trajectory()); set by whoever ran the check
  /// before the run, reported in summary.json `reference`.
  std::optional<RequiredTension> reference_tension;
};

/// Parses scenario text. Paths inside (model file, CSV files) are relative to base_dir.
/// Throws FileError with every problem found.
[[nodiscard]] Scenario parse_scenario(std::string_view text, const std::string& file_name,
                                      const std::string& base_dir);

/// For a model without a `pretension` and one internal loop: sets the model's loop tension to
/// the middle of the constant values that keep the scenario's reference taut (what
/// parse_scenario() does; scenario.model must be set). Otherwise keeps the model's own.
void choose_reference_pretension(Scenario& scenario);
/// A model's text in place of the one the scenario's `model:` names (a sweep's variant of it).
struct ModelText {
  std::string text;
  std::string file_name;  ///< used in diagnostics and in Scenario::model_text's origin
};
/// parse_scenario() with the model read from `model` instead of the `model:` reference (which
/// must still be there). Throws FileError.
[[nodiscard]] Scenario parse_scenario(std::string_view text, const std::string& file_name,
                                      const std::string& base_dir, const ModelText& model);

/// A built-in scenario name or a path to a scenario file.
[[nodiscard]] Scenario load_scenario(const std::string& name_or_path);

/// Names of the scenarios embedded in the binary.
[[nodiscard]] std::vector<std::string> builtin_scenario_names();
/// The YAML text of a built-in scenario, or empty if there is none of that name.
[[nodiscard]] std::string_view builtin_scenario_text(std::string_view name);

/// 64-bit FNV-1a of a text, as 16 hex digits (model and scenario hashes in summaries).
[[nodiscard]] std::string text_hash(std::string_view text);

/// Reads a CSV of numbers with a header line; returns the columns named (in that order).
/// Throws FileError naming the file, line and column on a bad cell or a missing column.
[[nodiscard]] std::vector<std::vector<double>> read_csv_columns(
    const std::string& path, const std::vector<std::string>& columns);

}  // namespace cdpr::io
