/// @file
/// A workspace folder's points.csv as the reports draw it, and the report's interactive 3-D
/// view of it (web/src/workspace3d.js; docs/report-format.md, "The workspace view"). Used by
/// the workspace report and by the choose report's chosen-drive section (choose_report.cpp).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cdpr::io::internal {

/// The class of a grid point: feasible under every criterion evaluated, or the first criterion
/// it fails, in the order docs/workspace.md sec. 1 evaluates them.
enum class PointClass : std::uint8_t { kFeasible = 0, kKinematic = 1, kStatic = 2, kActuator = 3 };

/// points.csv of a resolution^3 grid, one entry per row (x fastest, then y, then z).
struct WorkspacePoints {
  int resolution{0};
  bool actuator{false};  ///< the file has the actuator criterion's columns
  /// The grid's coordinates per axis [m], as the file gives them: row k lies at
  /// (axes[0][k % M], axes[1][(k / M) % M], axes[2][k / M^2]).
  std::array<std::vector<double>, 3> axes;
  std::vector<PointClass> cls;
  /// The limit that binds each point, an index into `bindings`: the `binding` cell (kinematic
  /// and static failures, `none` at wrench-feasible points), the `actuator_binding` cell where
  /// the actuator criterion ran (its failures; at feasible points the tightest limit).
  std::vector<std::uint32_t> binding;
  std::vector<std::string> bindings;
  /// wrench_closure: some positive tensions balance any wrench (docs/workspace.md sec. 1).
  std::vector<std::uint8_t> closure;
  /// actuator_ratio (value / limit of the binding actuator limit), NaN where it did not run.
  std::vector<double> ratio;
};

/// Reads points.csv of a grid of the given resolution. Throws FileError for a missing file, a
/// missing column, a row of the wrong width or off the grid, or a row count other than M^3.
[[nodiscard]] WorkspacePoints read_workspace_points(const std::string& path, int resolution);

/// The <style> element of the view, for the page's head.
[[nodiscard]] std::string workspace_view_style();

/// The view's section: a data block (format cdprsim-workspace-view/1) that the script draws,
/// from the points and the folder's summary.json (frame box, anchors, inscribed boxes).
[[nodiscard]] std::string workspace_view_section(const WorkspacePoints& points,
                                                 const nlohmann::ordered_json& summary);

/// The <script> element that draws every view section of the page, once at the end of the body.
[[nodiscard]] std::string workspace_view_script();

}  // namespace cdpr::io::internal
