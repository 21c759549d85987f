// The `report` subcommand: a result folder to one HTML file (and PNGs).
#include "report_command.hpp"

#include <filesystem>
#include <memory>
#include <vector>

#include <fmt/core.h>

#include "cdpr/io/choose_report.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/report.hpp"
#include "cdpr/io/report_png.hpp"
#include "exit_codes.hpp"
#include "progress.hpp"

namespace cdpr::cli {

std::string write_report(const ReportOptions& options) {
  if (io::is_workspace_folder(options.dir)) {
    const std::string out = options.out.empty()
                                ? (std::filesystem::path(options.dir) / "report.html").string()
                                : options.out;
    io::write_text_file(out, io::workspace_report_html(options.dir));
    return out;
  }
  if (io::is_choose_folder(options.dir)) {
    // a choose folder: its front and the chosen combination, and the report of its duty run
    const std::string out = options.out.empty()
                                ? (std::filesystem::path(options.dir) / "report.html").string()
                                : options.out;
    const std::string html = io::choose_report_html(options.dir);
    const std::filesystem::path run = std::filesystem::path(options.dir) / "chosen" / "run";
    if (std::filesystem::exists(run / "summary.json")) {
      io::write_text_file((run / "report.html").string(),
                          io::report_html(io::report_data(run.string(), {options.max_samples})));
    }
    io::write_text_file(out, html);
    return out;
  }
  // a comparison takes about a second to read, its 51 PNG panels several
  Progress progress(options.progress ? (options.png.empty() ? 1 : 2) : 0);
  if (options.progress) progress.step(1, "reading " + options.dir);
  const nlohmann::ordered_json data = io::report_data(options.dir, {options.max_samples});
  const std::string out = options.out.empty()
                              ? (std::filesystem::path(options.dir) / "report.html").string()
                              : options.out;
  if (data["kind"] == "sweep") {
    if (!options.png.empty()) {
      throw io::FileError({{options.dir, 1, 1, "(root)",
                            "--png draws a run's panels; a sweep folder's kept runs have their "
                            "own: cdprsim report DIR/runs/run-NNNNNN --png OUT"}});
    }
    // the kept runs' reports first (each the report of its folder's kind): the page links them
    for (const auto& kept : data["sweep"]["kept"]) {
      ReportOptions run = options;
      run.dir = (std::filesystem::path(options.dir) / kept["dir"].get<std::string>()).string();
      run.out = (std::filesystem::path(options.dir) / kept["report"].get<std::string>()).string();
      run.progress = false;
      (void)write_report(run);
    }
  }
  io::write_text_file(out, io::report_html(data));
  if (!options.png.empty()) {
    if (options.progress) progress.step(2, "drawing the PNG panels with gnuplot");
    const std::vector<std::string> files = io::write_report_pngs(data, options.png);
    progress.clear();
    for (const auto& file : files) {
      fmt::print("{}\n", file);
    }
  }
  return out;
}

ReportCommand register_report_command(CLI::App& app) {
  auto options = std::make_shared<ReportOptions>();
  CLI::App* report = app.add_subcommand(
      "report",
      "Write a self-contained HTML report of a simulate (3-DOF or general robot), compare, cwu, "
      "workspace, choose or sweep result folder");
  report
      ->add_option("DIR", options->dir,
                   "Result folder (simulate, compare, cwu, workspace, choose or sweep --out)")
      ->required();
  report->add_option("-o,--out", options->out, "HTML file to write (default DIR/report.html)");
  report
      ->add_option("--max-samples", options->max_samples,
                   "Keep at most about N samples per run (every n-th row, and the last)")
      ->check(CLI::Range(2, 10000000));
  report->add_option("--png", options->png,
                     "Also draw the panels as PNG files into this folder (needs gnuplot)");
  return ReportCommand{report, [options]() {
                         const std::string out = write_report(*options);
                         fmt::print("{}\n", out);
                         return kExitOk;
                       }};
}

}  // namespace cdpr::cli
