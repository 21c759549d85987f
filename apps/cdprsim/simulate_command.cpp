// simulate and compare: run scenarios, write their result folders, print their figures.
#include "simulate_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "cdpr/cdpr.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/result_folder.hpp"
#include "cdpr/io/results.hpp"
#include "cdpr/io/safe_text.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/io/scenario_run.hpp"
#include "cdpr/version.hpp"
#include "confirm.hpp"
#include "exit_codes.hpp"
#include "interrupt.hpp"
#include "progress.hpp"

namespace cdpr::cli {

using Json = nlohmann::ordered_json;

namespace {

// Sum of a summary's event counts.
int summary_event_total(const Json& summary) {
  int n = 0;
  for (const auto& [name, count] : summary["events"].items()) n += count.get<int>();
  return n;
}

// A summary number that may be null (no samples): NaN then.
double summary_number(const Json& summary, const char* key) {
  return summary[key].is_null() ? std::numeric_limits<double>::quiet_NaN()
                                : summary[key].get<double>();
}

// "events: 3 slack_rope, ...; N steps, wall time (realtime factor)" of a run's summary.
void print_events_line(const Json& summary) {
  std::string text;
  for (const auto& [name, count] : summary["events"].items()) {
    if (count.get<long>() > 0)
      text += fmt::format("{}{} {}", text.empty() ? "" : ", ", count.get<long>(), name);
  }
  fmt::print("events: {}; {} steps, {:.3f} s wall ({:.0f}x real time)\n",
             text.empty() ? "none" : text, summary["steps"].get<long>(),
             summary["wall_time_s"].get<double>(), summary["realtime_factor"].get<double>());
}

}  // namespace

// Runs one loaded scenario into its folder (io::run_scenario()) with a progress line, and says
// on stderr how a run that did not complete ended.
int run_scenario(io::Scenario scenario, const std::string& mapping, const std::string& out_dir,
                 bool force, Json* summary, int repeat, const RunExtras* extras) {
  if (!mapping.empty()) scenario.settings.mapping = *moment_mapping_from_string(mapping);
  for (const auto& warning : scenario.warnings) fmt::print(stderr, "{}\n", warning);
  const std::string file = scenario.file;
  const bool robot = scenario.robot.has_value();
  const double t0 = scenario.trajectory.start_time();
  const double duration = robot ? scenario.robot_settings.duration : scenario.settings.duration;
  RunProgress progress(scenario.name, t0, duration);
  io::ScenarioRunOptions options;
  options.out_dir = out_dir;
  options.force = force;
  options.repeat = repeat;
  options.stop = &InterruptGuard::flag();
  options.on_sample = [&progress](double t) { progress.update(t); };
  if (extras != nullptr) {
    options.reference = extras->reference;
    options.source_columns = extras->columns;
    options.extra_summary = extras->summary;
  }
  const io::ScenarioRunResult run = io::run_scenario(std::move(scenario), options);
  progress.clear();
  if (run.refused) {
    const io::ReferenceRefusal& r = *run.refused;
    fmt::print(stderr,
               "cdprsim: {}: trajectory refused before simulating: at t = {:.4f} s, p = ({:.4f}, "
               "{:.4f}, {:.4f}) m, {}\n",
               io::escape_text(file), r.t, r.position.x(), r.position.y(), r.position.z(),
               r.reason);
    return kExitInfeasible;
  }
  if (run.interrupted_in_check) {
    fmt::print(stderr,
               "cdprsim: {}: interrupted during the reference check (at t = {:.6f} s of the "
               "reference), before the run: nothing written\n",
               io::escape_text(file), run.stop_time);
    return kExitInterrupted;
  }
  *summary = run.summary;
  switch (run.status) {
    case SimulationStatus::kCompleted:
      return kExitOk;
    case SimulationStatus::kInterrupted:
      fmt::print(stderr,
                 "cdprsim: {}: interrupted at t = {:.6f} s; the rows up to it and summary.json "
                 "(status interrupted) in {}\n",
                 io::escape_text(file), run.stop_time, io::escape_text(out_dir));
      return kExitInterrupted;
    case SimulationStatus::kBlowUp:
      fmt::print(stderr,
                 "cdprsim: {}: numerical blow-up at t = {:.6f} s; partial results{} in {}\n",
                 io::escape_text(file), robot ? run.stop_time : run.blow_up_time,
                 robot ? "" : " and repro.yaml", io::escape_text(out_dir));
      return kExitNumerical;
    case SimulationStatus::kOutOfRope:
      fmt::print(stderr, "cdprsim: {}: run stopped at t = {:.6f} s: {}; partial results in {}\n",
                 io::escape_text(file), run.stop_time, run.stop_reason, io::escape_text(out_dir));
      return kExitInfeasible;
  }
  return kExitOk;
}

namespace {

// The figures of a general robot's summary, on one screen.
void print_robot_summary(const Json& summary, const std::string& out) {
  fmt::print(
      "{} ({}, {}-DOF, {} cables, {} winches): position error max {:.3e} m; orientation error "
      "max {:.3e} rad; tilt max {:.4f} rad; camera point error max {:.3e} m; |u| max {:.2f} V; "
      "tension {:.2f}..{:.2f} N\n",
      summary["scenario"].get<std::string>(), summary["model"].get<std::string>(),
      summary["dof"].get<int>(), summary["cables"].get<int>(), summary["winches"].get<int>(),
      summary["position_error_max"].get<double>(), summary["orientation_error_max"].get<double>(),
      summary["tilt_max"].get<double>(), summary["camera_error_max"].get<double>(),
      summary["voltage_max"].get<double>(), summary_number(summary, "tension_min"),
      summary_number(summary, "tension_max"));
  print_events_line(summary);
  if (summary.contains("point_mass_comparison")) {
    const Json& c = summary["point_mass_comparison"];
    fmt::print(
        "point-mass twin: position error max {:.3e} m; the hanging point strays up to {:.3e} m "
        "from the twin's path, the camera point up to {:.3e} m from where the twin would hold it\n",
        c["twin_position_error_max"].get<double>(), c["hanging_point_deviation_max"].get<double>(),
        c["camera_deviation_max"].get<double>());
  }
  fmt::print("results: {}/timeseries.csv, {}/summary.json\n", out, out);
}

}  // namespace

int run_simulate(const RunOptions& options) {
  io::Scenario scenario = io::load_scenario(options.scenario);
  // the scenario's name is text from a file: one safe path component under the default root
  const std::string out =
      options.out.empty() ? "cdprsim-out/" + io::safe_path_component(scenario.name) : options.out;
  if (scenario.tracking) {
    fmt::print(stderr,
               "cdprsim simulate: {}: a tracking scenario (it has a tracking block): run it with "
               "cdprsim track\n",
               io::escape_text(scenario.file));
    return kExitModelError;
  }
  if (!confirm_large_run(scenario.file, io::estimate_run(scenario), options.yes)) {
    return kExitConfirm;
  }
  const InterruptGuard interrupt;
  Json summary;
  if (scenario.robot) {
    if (!options.mapping.empty() || options.repeat != 1) {
      fmt::print(stderr,
                 "cdprsim simulate: --mapping and --repeat are for the 3-DOF point-mass models; "
                 "'{}' runs the general robot\n",
                 io::escape_text(scenario.robot->name()));
      return kExitUsage;
    }
    const int code = run_scenario(std::move(scenario), "", out, options.force, &summary);
    if (summary.is_null()) return code;
    if (options.json) {
      fmt::print("{}\n", summary.dump(2));
    } else if (!options.quiet) {
      print_robot_summary(summary, out);
    }
    return run_exit_code("simulate", code, summary, options.strict);
  }
  const int code = run_scenario(std::move(scenario), options.mapping, out, options.force, &summary,
                                options.repeat);
  if (summary.is_null()) return code;
  if (options.json) {
    fmt::print("{}\n", summary.dump(2));
  } else if (!options.quiet) {
    fmt::print(
        "{} ({}, {}): carrier error max {:.3e} m, rms {:.3e} m; motor error max {:.3e} rad; "
        "|u| max {:.2f} V; tension {:.2f}..{:.2f} N\n",
        summary["scenario"].get<std::string>(), summary["model"].get<std::string>(),
        summary["moment_mapping"].get<std::string>(), summary["carrier_error_max"].get<double>(),
        summary["carrier_error_rms"].get<double>(), summary["motor_error_max"].get<double>(),
        summary["voltage_max"].get<double>(), summary_number(summary, "tension_min"),
        summary_number(summary, "tension_max"));
    print_events_line(summary);
    // the physical limits of the reference, next to what the run achieved
    const Json& reference = summary["reference"];
    if (!reference["tension_max_required_N"].is_null()) {
      fmt::print("reference: {}; needs at most {:.1f} N (run {}) of the rope's rated {:.1f} N\n",
                 reference["finished"].get<bool>()
                     ? "finished"
                     : fmt::format("not finished (it ends at t = {:.4g} s)",
                                   reference["end_time_s"].get<double>()),
                 reference["tension_max_required_N"].get<double>(),
                 reference["tension_max_required_run"].get<std::string>(),
                 reference["max_tension_N"].get<double>());
    }
    fmt::print("results: {}/timeseries.csv, {}/summary.json\n", out, out);
  }
  return run_exit_code("simulate", code, summary, options.strict);
}

int run_exit_code(const char* command, int code, const Json& summary, bool strict) {
  if (code != kExitOk) return code;
  const int events = summary_event_total(summary);
  if (strict && events > 0) {
    fmt::print(stderr, "cdprsim {}: --strict: events at {} step point(s)\n", command, events);
    return kExitEvents;
  }
  return kExitOk;
}

// The seed's sec. 2.3 comparison: CPR-A..D on the same trajectory, disturbance, motors and gains.
int run_compare(const RunOptions& options, Json* comparison) {
  const std::string out = options.out.empty() ? "cdprsim-compare" : options.out;
  // comparison.json is the folder's summary: removed first, written last
  static constexpr std::string_view kStale[] = {"comparison.json", "comparison.csv"};
  io::prepare_result_folder(out, options.force, kStale);
  const InterruptGuard interrupt;
  const std::vector<std::string> configurations = {"cpr-a", "cpr-b", "cpr-c", "cpr-d"};
  std::vector<std::string> mappings = {"exact", "seed_adapted"};
  if (!options.mapping.empty()) mappings = {options.mapping};
  Json rows = Json::array();
  std::string csv =
      "configuration,moment_mapping,carrier_error_max[m],carrier_error_rms[m],"
      "motor_error_max[rad],voltage_max[V],tension_min[N],tension_max[N],events,wall_time_s[s]\n";
  int worst = kExitOk;
  int flagged = 0;
  if (!options.quiet) {
    fmt::print("{:<8} {:<13} {:>14} {:>14} {:>10} {:>11} {:>8}\n", "config", "mapping",
               "carrier err [m]", "motor err [rad]", "|u| max [V]", "T min [N]", "events");
  }
  Progress progress(static_cast<int>(mappings.size() * configurations.size()));
  int index = 0;
  for (const auto& mapping : mappings) {
    for (const auto& name : configurations) {
      const std::string dir =
          out + "/" + io::safe_path_component(name + (mapping == "exact" ? "" : "-" + mapping));
      progress.step(++index, fmt::format("{} ({})", name, mapping));
      Json summary;
      const int code = run_scenario(io::load_scenario(name), mapping, dir, options.force, &summary);
      progress.clear();
      worst = std::max(worst, code);
      if (summary.is_null()) continue;
      const int events = summary_event_total(summary);
      flagged += events;
      const double t_min = summary_number(summary, "tension_min");
      const double t_max = summary_number(summary, "tension_max");
      csv += fmt::format(
          "{},{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{},{:.6g}\n", name, mapping,
          summary["carrier_error_max"].get<double>(), summary["carrier_error_rms"].get<double>(),
          summary["motor_error_max"].get<double>(), summary["voltage_max"].get<double>(), t_min,
          t_max, events, summary["wall_time_s"].get<double>());
      if (!options.quiet) {
        fmt::print("{:<8} {:<13} {:>14.3e} {:>14.3e} {:>10.2f} {:>11.2f} {:>8}\n", name, mapping,
                   summary["carrier_error_max"].get<double>(),
                   summary["motor_error_max"].get<double>(), summary["voltage_max"].get<double>(),
                   t_min, events);
      }
      Json row = {{"configuration", name}, {"folder", dir}};
      for (const auto& [key, value] : summary.items()) row[key] = value;
      rows.push_back(row);
      if (code == kExitInterrupted) break;
    }
    if (worst == kExitInterrupted) break;
  }
  {
    io::write_file(out + "/comparison.csv", csv);
    const Json document{{"cdprsim_version", kVersion},
                        {"case",
                         "seed sec. 2.3: p_start [1.6, 1.3, -0.5] -> p_end [1.0, 0.7, -0.2] m, "
                         "trapezoid v_max 0.417 m/s, P_p = [0, 110 sin(4 pi t), 0] N"},
                        {"rows", rows}};
    io::write_file_atomic(out + "/comparison.json", document.dump(2) + "\n");
    if (comparison != nullptr) *comparison = document;
  }
  if (!options.quiet) {
    fmt::print("results: {}/comparison.csv, {}/comparison.json, one folder per run\n", out, out);
  }
  if (worst == kExitInterrupted) return worst;
  if (worst != kExitOk) return worst;
  if (options.strict && flagged > 0) return kExitEvents;
  return kExitOk;
}

}  // namespace cdpr::cli
