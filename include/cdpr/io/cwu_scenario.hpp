/// @file
/// CWU scenario files (one winch, one hanging load; scenarios/cwu/*.yaml) and the results of a
/// CWU run: timeseries.csv (units in the headers) and summary.json.
///
/// Schema (schema_version 1; strict: unknown, duplicate, missing or mistyped keys are FileError
/// diagnostics FILE:LINE:COL: path: message):
///   schema_version: 1
///   name: text (required), description: text
///   winch:
///     type: two_cylinder | standard | spiral | multi_row | constant
///     ... the fields of the geometry struct (winch_geometry.hpp), same names:
///       two_cylinder: small_radius, large_radius, rope_diameter, layers, initial_layer,
///                     initial_phase
///       standard:     core_radius, rope_diameter, layers, initial_layer, jump_angle
///       spiral:       core_radius, rope_diameter, turns, initial_angle
///       multi_row:    core_radius, rope_diameter, drum_width, flange_height, layers,
///                     initial_angle, section_cc_angle, riser_angle
///       constant:     radius
///     pulley: {a, b, branch: minus | plus (default minus: gamma falls while winding)}
///   load: {mass}                                  [kg], > 0
///   trajectory: {type: trapezoid_line, start_y, end_y, v_max, duration | accel_time}
///     (Trajectory::trapezoid_line from (0, start_y, 0) to (0, end_y, 0))
///   form: exact | physical | seed_literal         (default exact; moment_arm = exact)
///   actuator: {motor: catalogue name | inline motor block, gearbox: name | block,
///              gear_ratio, drum_inertia, neglect_inductance}
///   controller: {kp, kv, feedforward, period}     kp > 0 [V/rad], kv >= 0, period >= 0 [s]
///   integrator: {step}                            [s], > 0
///   duration: [s] > 0                             (simulated time)
///   output: {period}                              [s] > 0 (default 0.01)
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "cdpr/cwu/cwu_dynamics.hpp"
#include "cdpr/cwu/winch_geometry.hpp"
#include "cdpr/dynamics/drive_train.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/run_estimate.hpp"
#include "cdpr/trajectory/trajectory.hpp"

namespace cdpr::io {

inline constexpr int kCwuScenarioSchemaVersion = 1;

struct CwuScenario {
  std::string file;  ///< as given (diagnostics)
  std::string name;
  std::string description;
  std::string text;                       ///< the file's text
  std::optional<WinchGeometry> geometry;  ///< always set after a successful parse
  Trajectory trajectory;
  DriveTrain drive;
  std::string actuator_source;   ///< where the motor/gearbox figures come from
  CwuDynamicsSettings settings;  ///< form, mass, controller, step, output period, duration
};

/// Parses and validates scenario text. Throws FileError with every problem found.
[[nodiscard]] CwuScenario parse_cwu_scenario(std::string_view text, const std::string& file_name);
/// Reads a scenario file. Throws FileError (also for an unreadable file).
/// A built-in CWU scenario name (builtin_cwu_scenario_names()) or a path.
[[nodiscard]] CwuScenario load_cwu_scenario(const std::string& name_or_path);

/// Names of the CWU scenarios embedded in the binary (scenarios/cwu/*.yaml).
[[nodiscard]] std::vector<std::string> builtin_cwu_scenario_names();
/// The YAML text of a built-in CWU scenario, or empty if there is none of that name.
[[nodiscard]] std::string_view builtin_cwu_scenario_text(std::string_view name);

/// Runs the scenario (simulate_cwu), with the form overridden if given; `hooks` stream the
/// samples (a CwuRunFolder's sink) and stop the run.
[[nodiscard]] CwuDynamicsResult run_cwu_scenario(const CwuScenario& scenario,
                                                 std::optional<CwuForm> form = std::nullopt,
                                                 const CwuRunHooks& hooks = {});

/// What the scenario's run will cost (steps, rows, bytes of timeseries.csv), from its settings.
[[nodiscard]] RunEstimate estimate_cwu_run(const CwuScenario& scenario);

/// The summary: top-level keys from the simulated response (theta_total, theta_dot_max, phases
/// [{kind, layer, t_start, t_end, theta_start, theta_end}], R_initial, R_final, torque_max,
/// voltage_max, current_max, load_error_max, theta_error_max), then `events`, `energy`, `form`,
/// `status`, `steps`, `wall_time_s`, `reference` (the reference kinematics' figures) and
/// `response` (the same figures of the response), and for a two-cylinder scenario named
/// `seed-two-cylinder` a `seed_comparison` block with the seed's published figures, cdprsim's and
/// the difference in percent.
[[nodiscard]] nlohmann::ordered_json cwu_summary_json(const CwuScenario& scenario,
                                                      const CwuDynamicsResult& result);

/// The result folder of a CWU run, in the order of RunFolder (results.hpp): the constructor
/// claims DIR (prepare_result_folder(): FolderRefused unless new, empty, a cdprsim result, or
/// force) and writes scenario.yaml and the header of timeseries.csv; sink() writes each row as
/// the run produces it (pass it in CwuRunHooks::sink: memory stays bounded); finish() writes
/// summary.json last and atomically with its `series` block and returns it. Throws FileError if a
/// file cannot be written.
class CwuRunFolder {
 public:
  CwuRunFolder(std::string dir, const CwuScenario& scenario, bool force = false);
  ~CwuRunFolder();
  CwuRunFolder(const CwuRunFolder&) = delete;
  CwuRunFolder& operator=(const CwuRunFolder&) = delete;
  [[nodiscard]] CwuSampleSink& sink() noexcept;
  nlohmann::ordered_json finish(const CwuDynamicsResult& result);
  [[nodiscard]] const std::string& dir() const noexcept { return dir_; }

 private:
  class Rows;
  std::string dir_;
  const CwuScenario& scenario_;
  std::unique_ptr<Rows> rows_;
};

/// A run kept in memory (result.samples) written as CwuRunFolder does; returns the summary.
nlohmann::ordered_json write_cwu_results(const std::string& dir, const CwuScenario& scenario,
                                         const CwuDynamicsResult& result, bool force = false);

/// The CSV header line (no newline): t[s],y[m],y_ref[m],...,phase,energy_residual[J].
[[nodiscard]] std::string cwu_csv_header();

}  // namespace cdpr::io
