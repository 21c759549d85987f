/// @file
/// `cdprsim track SCENARIO [--out DIR] [--json] [--strict] [--force] [--yes]`: a camera carrier
/// that follows a moving object (docs/tracking.md). The scenario's `tracking` block gives the
/// object, the placement rule and the limits; the online generator runs inside the closed loop
/// of `simulate` as its ReferenceSource. Writes DIR/timeseries.csv (the simulate columns, then the
/// object, target, gimbal, view error and lag) and DIR/summary.json (default DIR:
/// cdprsim-out/NAME). Exit codes as simulate; 2 also for a scenario without a tracking block.
///
/// Use from register_commands():
///   const TrackCommand track = register_track_command(app);
///   ... in the returned closure: if (track.command->parsed()) return track.run();
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace cdpr::cli {

struct TrackOptions {
  std::string scenario;
  std::string out;
  bool json{false};
  bool strict{false};
  bool quiet{false};  ///< no summary lines on stdout (demo prints its own)
  bool force{false};  ///< write into a non-empty --out folder that is not a cdprsim result
  bool yes{false};    ///< run even above the size thresholds without asking
};

/// Runs a tracking scenario into its result folder; returns the exit code. *summary (if given)
/// receives summary.json.
int run_track(const TrackOptions& options, nlohmann::ordered_json* summary = nullptr);

struct TrackCommand {
  CLI::App* command{nullptr};  ///< the `track` subcommand (test ->parsed())
  std::function<int()> run;    ///< runs it; owns the option storage
};

/// Adds the `track` subcommand to app.
[[nodiscard]] TrackCommand register_track_command(CLI::App& app);

}  // namespace cdpr::cli
