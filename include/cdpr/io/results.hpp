/// @file
/// Simulation results on disk: timeseries.csv (units in every header), summary.json, and a
/// reproduction file after a blow-up.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cdpr/io/run_estimate.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/io/series_writer.hpp"
#include "cdpr/sim/simulator.hpp"

namespace cdpr::io {

/// The run's figures: errors, voltages, tensions, event counts, steps, wall time, hashes; a
/// non-null comparison is added as `constant_drum_comparison`.
[[nodiscard]] nlohmann::ordered_json summary_json(const Scenario& scenario,
                                                  const SimulationResult& result,
                                                  const nlohmann::ordered_json& comparison = {});

/// The actuator-limit block of summary.json (docs/scenario-format.md sec. 7.4) for n drives:
/// per limit and winch the threshold, peak, peak ratio, RMS and the stretches over it, and the
/// thermal load (RMS current and gearbox torque against their continuous ratings, the winding
/// temperature from `windings` against the motor's maximum, `ambient` [degC] at the start);
/// `trace(kind, winch)` gives the run's traces. Adds events.thermal_limit.
[[nodiscard]] nlohmann::ordered_json actuator_limits_json(
    std::span<const std::string> winches, std::span<const DriveTrain> drives,
    const std::function<const LimitTrace&(LimitKind, int)>& trace,
    std::span<const WindingTrace> windings, double ambient, nlohmann::ordered_json& events);

/// summary.json `events`: the step points at which each event held, by name.
[[nodiscard]] nlohmann::ordered_json events_json(
    const std::array<EventTrace, kNumEventKinds>& traces);
/// summary.json `event_detail`: per event its steps, flagged samples, first time, time spent and
/// intervals.
[[nodiscard]] nlohmann::ordered_json event_detail_json(
    const std::array<EventTrace, kNumEventKinds>& traces);

/// A run's result folder, written in the order that makes it a result only when complete
/// (docs/reliability.md): the constructor claims the folder (prepare_result_folder(): refused
/// unless empty, new or a cdprsim result, or force), removes a stale summary.json and
/// repro.yaml, writes the marker, model.yaml and scenario.yaml and opens timeseries.csv; sink()
/// streams the samples into it; finish() closes the series, writes repro.yaml after a blow-up
/// and then summary.json, atomically, with the `series` block (and a `stop` block for an
/// interrupted run). Throws FolderRefused or FileError.
class RunFolder {
 public:
  /// `source_columns`: a ReferenceSource's columns at the end of every row (TimeseriesWriter).
  RunFolder(std::string dir, const Scenario& scenario, bool force = false,
            const std::vector<std::string>& source_columns = {});
  /// Receives the samples (pass it in RunHooks::sink).
  [[nodiscard]] SampleSink& sink() noexcept { return background_; }
  /// Returns the summary as written; the keys of a non-null `extra` are merged into it
  /// (objects key by key, e.g. cdprsim track's `tracking` and `limits.v_max`).
  nlohmann::ordered_json finish(const SimulationResult& result,
                                const nlohmann::ordered_json& comparison = {},
                                const nlohmann::ordered_json& extra = {});
  [[nodiscard]] const std::string& dir() const noexcept { return dir_; }

 private:
  std::string dir_;
  const Scenario& scenario_;
  TimeseriesWriter writer_;
  BackgroundSink background_{writer_};  ///< formats and writes on its own thread
};

/// A whole run kept in memory (result.samples) written as RunFolder does.
void write_run(const std::string& dir, const Scenario& scenario, const SimulationResult& result,
               const nlohmann::ordered_json& comparison = {});

/// The result folder of a general robot's run (simulate_robot(), a scenario with
/// Scenario::robot): timeseries.csv streamed as the samples arrive (header of
/// robot_timeseries_header()), summary.json last and atomically (docs/scenario-format.md
/// sec. 7.6).
class RobotRunFolder {
 public:
  RobotRunFolder(std::string dir, const Scenario& scenario, bool force = false);
  ~RobotRunFolder();
  RobotRunFolder(const RobotRunFolder&) = delete;
  RobotRunFolder& operator=(const RobotRunFolder&) = delete;
  [[nodiscard]] RobotSampleSink& sink() noexcept;
  /// Returns the summary as written; a non-null `point_mass` (point_mass_comparison_json()) is
  /// added as `point_mass_comparison`.
  nlohmann::ordered_json finish(const RobotSimulationResult& result,
                                const nlohmann::ordered_json& point_mass = {});
  [[nodiscard]] const std::string& dir() const noexcept { return dir_; }

 private:
  class Writer;
  std::string dir_;
  const Scenario& scenario_;
  std::unique_ptr<Writer> writer_;
};

/// A hanging carrier's run next to its point-mass twin's (CableRobot::point_mass_twin(), the
/// same controller and reference): the twin's position error, how far the hanging point A strays
/// from the twin's path and the camera point from where the twin would hold it (A_twin + R c at
/// the rest orientation R).
[[nodiscard]] nlohmann::ordered_json point_mass_comparison_json(const RobotSimulationResult& body,
                                                                const RobotSimulationResult& twin,
                                                                double hanging_point_deviation_max,
                                                                double camera_deviation_max);

/// The CSV header of a general robot's timeseries.csv (SI units in the names).
[[nodiscard]] std::string robot_timeseries_header(const CableRobot& robot);

/// What a scenario's run will cost, from its settings alone (run_estimate.hpp).
[[nodiscard]] RunEstimate estimate_run(const Scenario& scenario);

/// The scenario's model with every drum geometry replaced by a constant drum of its reference
/// radius R_eff(0) (the same tables, so the same angles and J at p_ref).
[[nodiscard]] RobotModel constant_drum_model(const RobotModel& model);

/// Null unless scenario.compare_constant_drums: then reruns the scenario on
/// constant_drum_model() and compares it with result (the drum run): carrier error max of both,
/// max |theta_drum - theta_constant| per motor, max |M| per motor of both, the constant run's
/// status and events.
[[nodiscard]] nlohmann::ordered_json constant_drum_comparison(const Scenario& scenario,
                                                              const SimulationResult& result);

/// Number of numeric (non-event) columns of timeseries.csv.
[[nodiscard]] int timeseries_number_columns(const RobotModel& model);

/// The columns that hold inf or -inf where no rope bounds them: `tension_margin[N]` (a loop that
/// tightens every run: unbounded) and every `loop<j>_min[N]`, `loop<j>_max[N]`.
[[nodiscard]] std::set<std::string> timeseries_unbounded_columns(const RobotModel& model);

/// The CSV header, in column order.
[[nodiscard]] std::string timeseries_header(const RobotModel& model);

}  // namespace cdpr::io
