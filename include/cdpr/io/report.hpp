/// @file
/// The HTML report of a result folder (docs/report-format.md is the contract with the browser
/// side): the folder read back into the DATA JSON `cdprsim-report/1`, and the self-contained HTML
/// file that inlines it with uPlot and the report script, all embedded at build time.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace cdpr::io {

/// simulate: a 3-DOF point-mass run; robot: a general robot's run (a rigid-body carrier, or more
/// winches; summary.json `"kind": "robot"`); sweep: a parameter study's table (index.json
/// `"kind": "sweep"`, docs/sweep.md).
enum class ReportKind { kSimulate, kCompare, kCwu, kRobot, kSweep };

[[nodiscard]] std::string_view to_string(ReportKind kind) noexcept;

inline constexpr int kDefaultReportSamples = 2000;
inline constexpr const char* kReportFormat = "cdprsim-report/1";

struct ReportOptions {
  int max_samples{kDefaultReportSamples};  ///< decimation limit per run (>= 2)
};

/// What the folder holds: index.json of kind sweep => sweep; comparison.json => compare;
/// summary.json with `"kind": "robot"` => robot; with winch_type => cwu; else simulate. Throws
/// FileError for a missing folder, one without summary.json/comparison.json, or a summary whose
/// `kind` is not "robot".
[[nodiscard]] ReportKind detect_report_kind(const std::string& dir);

/// The DATA JSON of the folder. Throws FileError naming the file (and CSV line) for a missing or
/// malformed summary.json, comparison.json, timeseries.csv, model.yaml or scenario.yaml. A robot
/// run's geometry holds `body` (docs/report-format.md): the carrier's points in its own frame and
/// the pose columns that place them.
[[nodiscard]] nlohmann::ordered_json report_data(const std::string& dir,
                                                 const ReportOptions& options = {});

/// The self-contained HTML file for DATA (no network access when opened).
[[nodiscard]] std::string report_html(const nlohmann::ordered_json& data);

/// The licence texts of the inlined npm packages (name, version, licence file).
[[nodiscard]] std::string report_licences();

/// Writes text to path (creating the parent folder). Throws FileError if it cannot.
void write_text_file(const std::string& path, std::string_view text);

}  // namespace cdpr::io
