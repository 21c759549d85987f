/// @file
/// The result folder of a workspace grid (`cdprsim workspace --out`, a choose folder's
/// chosen/workspace, a sweep's kept workspace runs): points.csv, streamed, and summary.json, last
/// and atomically (docs/workspace.md).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "cdpr/statics/wrench_workspace.hpp"

namespace cdpr::io {

/// Writes points.csv of a workspace result: one row per grid point (x fastest), the criteria as
/// 0/1, the binding limit; with the actuator criterion (evaluator given) its verdict, binding
/// and ratio. Throws FileError.
void write_workspace_points(const std::string& path, const CableRobot& robot,
                            const WrenchWorkspaceResult& result,
                            const WrenchWorkspaceEvaluator* evaluator, const Vec6& half_widths);

/// The summary.json of a workspace result (docs/workspace.md): grid, counts, volumes [m^3] and
/// fractions per criterion, inscribed boxes, binding limits; `source` names the model's file,
/// `actuator_source` the drives (null without the actuator criterion), `points_file` the
/// points.csv written (empty: none).
[[nodiscard]] nlohmann::ordered_json workspace_summary_json(
    const std::string& source, const CableRobot& robot, const WrenchWorkspaceResult& result,
    const WrenchWorkspaceEvaluator& evaluator, const Vec6& half_widths, double max_condition,
    const std::string& points_file, const nlohmann::ordered_json& actuator_source);

/// Writes DIR/points.csv and then DIR/summary.json (last, atomically) of a workspace result as
/// `workspace --out` does (DIR prepared by the caller). Returns the summary. Throws FileError.
nlohmann::ordered_json write_workspace_folder(const std::string& dir, const std::string& source,
                                              const CableRobot& robot,
                                              const WrenchWorkspaceResult& result,
                                              const WrenchWorkspaceEvaluator& evaluator,
                                              const WrenchWorkspaceOptions& options,
                                              const nlohmann::ordered_json& actuator_source);

}  // namespace cdpr::io
