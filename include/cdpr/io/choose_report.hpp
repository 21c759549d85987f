/// @file
/// The HTML reports of a `cdprsim choose` folder and of a `cdprsim workspace` folder
/// (docs/choose.md sec. 7): the ranking, the Pareto front (feasible fraction against drive mass,
/// price in the table), and for the chosen combination its workspace (the 3-D view and z-slices
/// of the actuator criterion with the binding limits) and a link to the report of its
/// closed-loop duty run. Self-contained: inline SVG and the 3-D view's one inlined script
/// (docs/report-format.md, "The workspace report"); nothing is fetched.
#pragma once

#include <string>

namespace cdpr::io {

/// True when dir/summary.json is a `cdprsim workspace --out` summary (no `kind`, a `grid`).
[[nodiscard]] bool is_workspace_folder(const std::string& dir);

/// The report of a workspace folder: the fractions, the 3-D view of the grid points and z-slices
/// of the classes with each cell's binding limit. Throws FileError for a missing or malformed
/// summary.json or points.csv.
[[nodiscard]] std::string workspace_report_html(const std::string& dir);

/// True when dir/summary.json says `"kind": "choose"`.
[[nodiscard]] bool is_choose_folder(const std::string& dir);

/// The report of a complete choose folder. Throws FileError for a missing or malformed
/// summary.json or chosen/workspace/points.csv.
[[nodiscard]] std::string choose_report_html(const std::string& dir);

}  // namespace cdpr::io
