// The `demo` subcommand: the main cases, their reports and an index page.
#include "demo_command.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cdpr/io/model_io.hpp"
#include "cdpr/io/report.hpp"
#include "cdpr/io/result_folder.hpp"
#include "cdpr/io/safe_text.hpp"
#include "cdpr/io/workspace_run.hpp"
#include "cdpr/kinematics/cable_geometry.hpp"
#include "cdpr/model/cable_robot.hpp"
#include "cdpr/statics/tension_distribution.hpp"
#include "choose_command.hpp"
#include "cwu_command.hpp"
#include "exit_codes.hpp"
#include "progress.hpp"
#include "report_command.hpp"
#include "simulate_command.hpp"
#include "sweep_command.hpp"
#include "track_command.hpp"

namespace cdpr::cli {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

struct IndexEntry {
  std::string href;  ///< relative to the index
  std::string title;
  std::string sentence;
};

std::string index_html(const std::vector<IndexEntry>& entries) {
  std::string items;
  for (const auto& e : entries) {
    items += fmt::format("<li><a href=\"{}\">{}</a><p>{}</p></li>\n", io::html_escape(e.href),
                         io::html_escape(e.title), io::html_escape(e.sentence));
  }
  return fmt::format(
      "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      "<title>cdprsim demo</title>\n<style>\n"
      "body {{ font-family: sans-serif; max-width: 48em; margin: 2em auto; padding: 0 1em; "
      "line-height: 1.4; color: #222; }}\n"
      "li {{ margin-bottom: 1em; }} li p {{ margin: 0.2em 0 0; color: #444; }}\n"
      "a {{ font-weight: bold; }}\n</style>\n</head><body>\n<h1>cdprsim demo</h1>\n"
      "<p>Reports of the main cases, written by <code>cdprsim demo</code>. Each opens offline; "
      "the result folders next to them hold the CSV and JSON files.</p>\n<ul>\n{}</ul>\n"
      "</body></html>\n",
      items);
}

double number_or_nan(const Json& row, const char* key) {
  const auto it = row.find(key);
  return it != row.end() && it->is_number() ? it->get<double>() : std::nan("");
}

int run_demo(const std::string& out) {
  // the demo's root is a result folder too: its index.html is written last
  static constexpr std::string_view kStale[] = {"index.html"};
  io::prepare_result_folder(out, false, kStale);
  const std::string compare_dir = (fs::path(out) / "compare").string();
  const std::string cwu_dir = (fs::path(out) / "cwu-seed-two-cylinder").string();
  const std::string single_dir = (fs::path(compare_dir) / "cpr-a").string();
  const std::string drum_dir = (fs::path(out) / "cpr-a-two-cylinder").string();
  const std::string maxon_dir = (fs::path(out) / "cpr-a-maxon").string();
  const std::string greenhouse_dir = (fs::path(out) / "greenhouse").string();
  const std::string ipanema_dir = (fs::path(out) / "ipanema1").string();
  const std::string cogiro_dir = (fs::path(out) / "cogiro").string();
  const std::string study_dir = (fs::path(out) / "nominal-power-study").string();

  RunOptions compare;
  compare.out = compare_dir;
  compare.quiet = true;
  Json comparison;
  int worst = run_compare(compare, &comparison);

  CwuOptions cwu;
  cwu.scenario = "seed-two-cylinder";
  cwu.out = cwu_dir;
  cwu.quiet = true;
  worst = std::max(worst, run_cwu(cwu));

  // one built-in scenario, quietly, into its folder
  const auto simulate = [&worst](const char* scenario, const std::string& dir) {
    RunOptions run;
    run.scenario = scenario;
    run.out = dir;
    run.quiet = true;
    worst = std::max(worst, run_simulate(run));
  };
  // Issue 4's coupling: CPR-A with a two-cylinder drum M3 (the capstans M1, M2 keep constant
  // drums, issue 9), compared with constant drums in its summary.
  simulate("cpr-a-two-cylinder", drum_dir);
  // Issue 9's real drives: CPR-A on motors and gearheads of the sourced catalogue, within their
  // ratings (the paper's placeholder drives exceed the recalled HFUC-14-50 torque ratings).
  simulate("cpr-a-maxon", maxon_dir);
  // Issue 11's greenhouse case: the paper run on a rigid carrier whose centre of mass hangs off
  // the hanging point A (the general robot, a "robot" folder).
  simulate("greenhouse", greenhouse_dir);
  // Issue 11's fully constrained robot: IPAnema 1 on 8 catalogue drives under computed torque in
  // pose space with the exact tension distribution.
  simulate("ipanema1", ipanema_dir);
  // and the suspended CoGiRo (8 cables, 91 kg) on catalogue drives inside every rating
  simulate("cogiro", cogiro_dir);
  // Issue 12's multivariable study: CPR-ACM on a ~150 W and a ~400 W catalogue motor, same
  // frame, drums and task (tasks/nominal-power-study.yaml)
  {
    ChooseOptions study;
    study.task = "nominal-power-study";
    study.out = study_dir;
    study.quiet = true;
    worst = std::max(worst, run_choose(study));
  }
  // Issue 13's parameter study: carrier mass x kp on the paper case, on every core.
  const std::string sweep_dir = (fs::path(out) / "sweep-mass-kp").string();
  std::string sweep_line;
  worst = std::max(worst, run_demo_sweep(sweep_dir, &sweep_line));
  // Issue 14's tracking: a camera following a player, the online reference in the closed loop.
  const std::string track_dir = (fs::path(out) / "track-player").string();
  Json track_summary;
  {
    TrackOptions track;
    track.scenario = "track-player";
    track.out = track_dir;
    track.quiet = true;
    worst = std::max(worst, run_track(track, &track_summary));
  }

  // Issues 11 and 12: the feasible workspace of a rigid-body robot on its scenario's drives
  // (cdprsim workspace ipanema1 --scenario ipanema1): kinematic, wrench-feasible, wrench-closure
  // and actuator-feasible points, with the limit that binds each.
  const std::string workspace_dir = (fs::path(out) / "ipanema1-workspace").string();
  Json workspace_summary;
  {
    io::WorkspaceRequest request;
    request.model = "ipanema1";
    request.scenario = "ipanema1";
    request.resolution = 13;
    io::WorkspaceSetup setup;
    io::prepare_workspace(request, setup);
    workspace_summary = io::run_workspace(setup, workspace_dir, true, nullptr).summary;
  }

  std::vector<IndexEntry> entries;
  {
    // one index entry a result folder: its report, a title and what the report shows
    constexpr int kEntries = 12;
    Progress progress(kEntries);
    ReportOptions report;
    report.progress = false;
    const auto add = [&](std::string_view label, const std::string& dir, const char* title,
                         const char* text) {
      progress.step(static_cast<int>(entries.size()) + 1, label);
      report.dir = dir;
      entries.push_back({fs::relative(write_report(report), out).generic_string(), title, text});
    };
    add("report compare", compare_dir, "CPR-A..D comparison",
        "The seed's sec. 2.3 case (p_start to p_end with a 110 N sinusoidal wind) on the four "
        "configurations, in the exact and the seed's adapted moment map: the six panels of "
        "Figs. 14-17 per run, the motor angles overlaid, and the comparison table.");
    add("report cwu seed-two-cylinder", cwu_dir, "CWU seed case (two-cylinder winch)",
        "The seed's CWUSOFT case (sec. 3.6): a 0.064 kg load lifted 0.48 m by a two-cylinder "
        "winch; Figs. 24-29 quantities, the winding phases and the animated winch.");
    add("report cpr-a", single_dir, "CPR-A, one run",
        "The CPR-A run of the comparison on its own (exact map): carrier position, motor "
        "angles, rope forces, deviations and control signals, and the 3-D carrier view.");
    add("report cpr-a-two-cylinder", drum_dir, "CPR-A with a two-cylinder drum",
        "The same case with the seed's two-cylinder CWU winch as the double drum M3 (the "
        "capstans M1, M2 keep constant drums): the winding radius changes as the rope winds, "
        "so M3's angle and torque differ from a constant drum's; the summary holds the "
        "comparison with constant 0.1 m drums.");
    add("report cpr-a-maxon", maxon_dir, "CPR-A on catalogue drives",
        "The paper case on a maxon RE 65 motor and GP 81 A gearhead of the sourced catalogue "
        "(data/actuator-catalogue.yaml) with a 2:1 belt: the actuator-limit table gives each "
        "motor's current, speed and thermal load and each gearhead's torque against its "
        "ratings.");
    add("report greenhouse", greenhouse_dir, "Greenhouse carrier (a rigid body on CPR-A)",
        "The paper case on a camera + diffuser carrier hanging from one point A with its centre "
        "of mass below and beside it: the carrier swings as it moves. The 3-D view draws the "
        "body at each pose; the charts give roll, pitch, yaw, the tilt, the orientation error, "
        "the camera point's deviation and the cable forces against their bounds.");
    add("report ipanema1", ipanema_dir, "IPAnema 1 under computed torque (8 cables, 6 DOF)",
        "A 0.78 m move of the fully constrained IPAnema 1 platform on maxon RE 65 + GP 81 A "
        "drives with a 2:1 belt, controlled in pose space by computed torque with the exact "
        "tension "
        "distribution: every cable force stays inside [10, 720] N while the pose follows the "
        "reference.");
    add("report cogiro", cogiro_dir, "CoGiRo under computed torque (8 suspended cables, 91 kg)",
        "A 2.29 m move of the suspended CoGiRo platform on maxon RE 65 + GP 81 A drives with a "
        "4:1 belt, controlled in pose space by computed torque with the exact tension "
        "distribution: every cable force stays inside [100, 5000] N and every drive inside its "
        "current, speed, torque and thermal ratings.");
    add("report nominal-power-study", study_dir, "Nominal power does not decide (CPR-ACM)",
        "cdprsim choose on the built-in task nominal-power-study: a 150 W and a 400 W maxon "
        "motor with every gearhead the catalogue lists for them, on three drums, for the same "
        "CPR-A task; the Pareto front, the ranking with the limit that rejected each choice, "
        "the quantities at the rope that explain it, and the chosen drive's workspace and "
        "closed-loop run.");
    add("report sweep-mass-kp", sweep_dir, "Parameter study: carrier mass x kp on CPR-A",
        "Four variants of the paper case (carrier mass 18 and 22 kg, position gain 300 and 500 "
        "V/rad) run by cdprsim sweep: the sortable results table, each metric against each "
        "parameter, the parallel coordinates, and the report of the kept run.");
    add("report track-player", track_dir, "A camera following a player (cdprsim track)",
        "CPR-A follows a player's seeded random runs: the jerk-limited reference is replanned "
        "every control period inside the closed loop, a pan/tilt gimbal aims the camera; the "
        "3-D view shows the player's path on the floor and the camera's view cone, the charts "
        "the view error and the lag when the player outruns v_max.");
    add("report ipanema1-workspace", workspace_dir,
        "IPAnema 1's feasible workspace on its drives (cdprsim workspace)",
        "A 13^3 grid of the frame at the reference orientation: the points where the platform "
        "is kinematically sound, where tensions in [10, 720] N hold gravity and a 20 N gust, "
        "and where the maxon RE 65 + GP 81 A drives also hold it and move it through at the "
        "scenario's 0.25 m/s and 0.5 m/s^2 in 26 directions; each point coloured by the limit "
        "that binds it.");
  }
  const std::string index = (fs::path(out) / "index.html").string();
  io::write_text_file(index, index_html(entries));

  fmt::print("{:<8} {:<13} {:>17} {:>12} {:>10} {:>14} {:>14}\n", "config", "mapping",
             "max carrier [mm]", "max |u| [V]", "min T [N]", "gear loss [J]", "torque/rating");
  const auto nested = [](const Json& row, const char* a, const char* b, const char* c = nullptr) {
    const Json* v = &row;
    for (const char* key : {a, b, c}) {
      if (key == nullptr) break;
      if (!v->is_object() || !v->contains(key)) return std::nan("");
      v = &(*v)[key];
    }
    return v->is_number() ? v->get<double>() : std::nan("");
  };
  for (const auto& row : comparison.value("rows", Json::array())) {
    fmt::print("{:<8} {:<13} {:>17.3f} {:>12.2f} {:>10.2f} {:>14.2f} {:>14.2f}\n",
               row.value("configuration", std::string("?")),
               row.value("moment_mapping", std::string("?")),
               1e3 * number_or_nan(row, "carrier_error_max"), number_or_nan(row, "voltage_max"),
               number_or_nan(row, "tension_min"), nested(row, "energy", "gear_loss_J"),
               nested(row, "limits", "torque_limit", "peak_ratio"));
  }
  const Json maxon_summary = Json::parse(
      io::read_text_file((fs::path(maxon_dir) / "summary.json").string()), nullptr, false);
  if (maxon_summary.is_object()) {
    fmt::print(
        "cpr-a on catalogue drives (maxon RE 65 + GP 81 A): max carrier {:.3f} mm, gearbox torque "
        "{:.2f} of its rating, thermal {:.2f}, speed {:.2f} of the maximum\n",
        1e3 * nested(maxon_summary, "carrier_error_max", nullptr),
        nested(maxon_summary, "limits", "torque_limit", "peak_ratio"),
        nested(maxon_summary, "limits", "thermal_limit", "peak_ratio"),
        nested(maxon_summary, "limits", "speed_limit", "peak_ratio"));
  }
  // the drum run against constant drums (its summary's constant_drum_comparison)
  const Json drum_summary = Json::parse(
      io::read_text_file((fs::path(drum_dir) / "summary.json").string()), nullptr, false);
  if (drum_summary.is_object() && drum_summary.contains("constant_drum_comparison")) {
    const Json& c = drum_summary["constant_drum_comparison"];
    const Json& angles = c["motor_angle_difference_max_rad"];
    fmt::print(
        "cpr-a on two-cylinder drums: max carrier {:.3f} mm (constant drums {:.3f} mm), motor "
        "angles differ by up to {:.2g} / {:.2g} / {:.2g} rad\n",
        1e3 * c["carrier_error_max_m"]["drums"].get<double>(),
        1e3 * c["carrier_error_max_m"]["constant"].get<double>(), angles[0].get<double>(),
        angles[1].get<double>(), angles[2].get<double>());
  }
  // the general cable robots (issue 11): tension distribution at each reference pose
  for (const char* name : {"ipanema1", "cogiro"}) {
    const CableRobot robot = io::load_cable_robot(name);
    const Pose& pose = robot.reference_pose();
    const CableState cables = cable_state(robot.cables(), pose);
    const TensionDistribution td =
        distribute_tensions(cables.structure, robot.gravity_wrench(pose), robot.min_tension(),
                            robot.max_tension(), TensionMethod::kExact, robot.dof());
    fmt::print(
        "{}: {}-DOF rigid body on {} cables, {:.1f} kg; at its reference pose the exact "
        "distribution holds it with {:.1f}..{:.1f} N in [{:g}, {:g}] N ({}; cdprsim ik {})\n",
        name, robot.dof(), robot.num_cables(), robot.mass(), td.tensions.minCoeff(),
        td.tensions.maxCoeff(), robot.min_tension(), robot.max_tension(),
        td.feasible ? "feasible" : "INFEASIBLE", name);
  }
  const Json greenhouse_summary = Json::parse(
      io::read_text_file((fs::path(greenhouse_dir) / "summary.json").string()), nullptr, false);
  if (greenhouse_summary.is_object()) {
    fmt::print(
        "greenhouse (rigid carrier on CPR-A): max orientation error {:.4f} rad, tilt {:.4f} rad, "
        "camera point {:.2f} mm, point A {:.3f} mm\n",
        nested(greenhouse_summary, "orientation_error_max", nullptr),
        nested(greenhouse_summary, "tilt_max", nullptr),
        1e3 * nested(greenhouse_summary, "camera_error_max", nullptr),
        1e3 * nested(greenhouse_summary, "position_error_max", nullptr));
  }
  const Json ipanema_summary = Json::parse(
      io::read_text_file((fs::path(ipanema_dir) / "summary.json").string()), nullptr, false);
  if (ipanema_summary.is_object()) {
    fmt::print(
        "ipanema1 (computed torque, 8 cables): max position error {:.3f} mm, orientation {:.2e} "
        "rad, cable forces {:.1f}..{:.1f} N in [10, 720] N\n",
        1e3 * nested(ipanema_summary, "position_error_max", nullptr),
        nested(ipanema_summary, "orientation_error_max", nullptr),
        nested(ipanema_summary, "tension_min", nullptr),
        nested(ipanema_summary, "tension_max", nullptr));
  }
  const Json cogiro_summary = Json::parse(
      io::read_text_file((fs::path(cogiro_dir) / "summary.json").string()), nullptr, false);
  if (cogiro_summary.is_object()) {
    double worst_rating = 0.0;
    for (const auto& [kind, limit] : cogiro_summary["limits"].items()) {
      worst_rating = std::max(worst_rating, nested(limit, "peak_ratio", nullptr));
    }
    fmt::print(
        "cogiro (computed torque, 8 suspended cables): max position error {:.3f} mm, cable "
        "forces {:.1f}..{:.1f} N, drives at most {:.2f} of a rating\n",
        1e3 * nested(cogiro_summary, "position_error_max", nullptr),
        nested(cogiro_summary, "tension_min", nullptr),
        nested(cogiro_summary, "tension_max", nullptr), worst_rating);
  }
  if (track_summary.is_object() && track_summary.contains("tracking")) {
    const Json& t = track_summary["tracking"];
    fmt::print(
        "track-player (camera following a player on CPR-A): view error max {:.3f} rad, lag max "
        "{:.3f} m ({:.2f} s faster than v_max), carrier error max {:.2f} mm\n",
        t["view_error_max"].get<double>(), t["lag_max"].get<double>(),
        t["target_faster_time_s"].get<double>(),
        1e3 * track_summary["carrier_error_max"].get<double>());
  }
  if (workspace_summary.is_object()) {
    const Json& f = workspace_summary["fraction"];
    fmt::print(
        "ipanema1 workspace (13^3 grid, reference orientation, its scenario's drives): "
        "wrench-feasible {:.1f} % of the frame, actuator-feasible {:.1f} %, wrench-closure "
        "{:.1f} % (cdprsim workspace ipanema1 --scenario ipanema1)\n",
        100 * f["static"].get<double>(), 100 * f["actuator"].get<double>(),
        100 * f["wrench_closure"].get<double>());
  }
  const Json study = Json::parse(
      io::read_text_file((fs::path(study_dir) / "summary.json").string()), nullptr, false);
  if (study.is_object() && study["power_comparison"].is_object()) {
    const Json& p = study["power_comparison"];
    const auto side = [](const Json& x) {
      return fmt::format("{:.0f} W {} ({}, R {} m): {:.0f} % of the box{}",
                         x["motor_power_W"].get<double>(), x["motor"].get<std::string>(),
                         x["gearbox"].is_string() ? x["gearbox"].get<std::string>() : "direct",
                         x["drum_radius"].get<double>(), 100 * x["feasible_fraction"].get<double>(),
                         x["rejected_by"].is_string()
                             ? ", rejected by " + x["rejected_by"].get<std::string>()
                             : std::string());
    };
    fmt::print(
        "nominal-power-study (cdprsim choose): {}; {}; continuous rope force {:.0f} N vs "
        "{:.0f} N\n",
        side(p["lower_power"]), side(p["higher_power"]),
        p["lower_power"]["rope_force_continuous_N"].get<double>(),
        p["higher_power"]["rope_force_continuous_N"].get<double>());
  }
  if (!sweep_line.empty()) fmt::print("{}\n", sweep_line);
  for (const auto& e : entries) fmt::print("report: {}\n", (fs::path(out) / e.href).string());
  fmt::print("open: {}\n", fs::absolute(index).lexically_normal().string());
  return worst;
}

}  // namespace

DemoCommand register_demo_command(CLI::App& app) {
  auto out = std::make_shared<std::string>("cdprsim-demo");
  CLI::App* demo = app.add_subcommand(
      "demo",
      "Run the CPR-A..D comparison, the CWU seed case, CPR-A with "
      "a two-cylinder drum, the greenhouse carrier, IPAnema 1, the nominal-power study, a "
      "carrier mass x kp sweep and a camera tracking a player; write their HTML reports");
  demo->add_option("--out", *out, "Output folder (default cdprsim-demo)");
  return DemoCommand{demo, [out]() { return run_demo(*out); }};
}

}  // namespace cdpr::cli
