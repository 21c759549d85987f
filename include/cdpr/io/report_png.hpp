/// @file
/// The report's panels as PNG files, drawn by gnuplot (pngcairo) run as a child process: the
/// script and the data go through temporary files, never through a shell.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cdpr::io {

/// An external program that is missing or failed (gnuplot).
class ToolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Draws the panels of report DATA (report_data()) into out_dir, creating it:
/// simulate/compare: RUN-a_position.png .. RUN-f_control.png per run (reference dashed, event
/// intervals as bands); compare also overlay-q1.png .. overlay-q3.png across the runs;
/// cwu: fig24a_load_position.png .. fig29b_load_torque.png. Returns the files written.
/// Throws ToolError if gnuplot is not on PATH or fails, FileError if out_dir cannot be written.
[[nodiscard]] std::vector<std::string> write_report_pngs(const nlohmann::ordered_json& data,
                                                         const std::string& out_dir);

}  // namespace cdpr::io
