/// @file
/// Simulation results on disk: timeseries.csv (units in every header), summary.json, and a
/// reproduction file after a blow-up.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "cdpr/io/scenario.hpp"
#include "cdpr/sim/simulator.hpp"

namespace cdpr::io {

/// The run's figures: errors, voltages, tensions, event counts, steps, wall time, hashes; a
/// non-null comparison is added as `constant_drum_comparison`.
[[nodiscard]] nlohmann::ordered_json summary_json(const Scenario& scenario,
                                                  const SimulationResult& result,
                                                  const nlohmann::ordered_json& comparison = {});

/// Writes DIR/timeseries.csv and DIR/summary.json (and DIR/repro.yaml after a blow-up),
/// creating DIR. Throws FileError if the files cannot be written.
void write_run(const std::string& dir, const Scenario& scenario, const SimulationResult& result,
               const nlohmann::ordered_json& comparison = {});

/// The scenario's model with every drum geometry replaced by a constant drum of its reference
/// radius R_eff(0) (the same tables, so the same angles and J at p_ref).
[[nodiscard]] RobotModel constant_drum_model(const RobotModel& model);

/// Null unless scenario.compare_constant_drums: then reruns the scenario on
/// constant_drum_model() and compares it with result (the drum run): carrier error max of both,
/// max |theta_drum - theta_constant| per motor, max |M| per motor of both, the constant run's
/// status and events.
[[nodiscard]] nlohmann::ordered_json constant_drum_comparison(const Scenario& scenario,
                                                              const SimulationResult& result);

/// The CSV header, in column order.
[[nodiscard]] std::string timeseries_header(const RobotModel& model);

}  // namespace cdpr::io
