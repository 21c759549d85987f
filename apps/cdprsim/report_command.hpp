/// @file
/// `cdprsim report DIR [-o FILE.html] [--max-samples N] [--png OUTDIR]`: the self-contained HTML
/// report of a simulate, compare or cwu result folder (docs/report-format.md), and optionally the
/// same panels as PNG files drawn by gnuplot. Exit codes: 0 ok, 2 bad or incomplete folder
/// (FileError, thrown to main), 6 gnuplot missing or failing (--png).
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "cdpr/io/report.hpp"

namespace cdpr::cli {

struct ReportOptions {
  std::string dir;
  std::string out;  ///< default DIR/report.html
  std::string png;  ///< PNG folder; empty: no PNGs
  int max_samples{io::kDefaultReportSamples};
  bool progress{true};  ///< show progress on a terminal (demo shows its own)
};

/// Writes the report (and PNGs); returns the HTML path written. Throws io::FileError for a bad
/// folder and io::ToolError when gnuplot is missing or fails.
std::string write_report(const ReportOptions& options);

struct ReportCommand {
  CLI::App* command{nullptr};  ///< the `report` subcommand (test ->parsed())
  std::function<int()> run;    ///< runs it; owns the option storage
};

/// Adds the `report` subcommand to app.
[[nodiscard]] ReportCommand register_report_command(CLI::App& app);

}  // namespace cdpr::cli
