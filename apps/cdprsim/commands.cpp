// The subcommands: models, show, validate, ik, fk here; the others in their own files.
#include "commands.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cdpr/cdpr.hpp"
#include "cdpr/io/catalogue.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/results.hpp"
#include "cdpr/io/safe_text.hpp"
#include "cdpr/io/scenario.hpp"
#include "cwu_command.hpp"
#include "demo_command.hpp"
#include "exit_codes.hpp"
#include "general_ik.hpp"
#include "report_command.hpp"
#include "simulate_command.hpp"
#include "track_command.hpp"

namespace cdpr::cli {
namespace {

using Json = nlohmann::ordered_json;

Json to_json(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json to_json(const Mat3& m) {
  Json rows = Json::array();
  for (int i = 0; i < 3; ++i) rows.push_back(to_json(Vec3(m.row(i).transpose())));
  return rows;
}

template <typename Vector>
Json to_json_list(const Vector& v) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v(i));
  return out;
}

// A number that JSON can hold: +-inf and NaN become null.
Json finite_or_null(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

// Largest magnitudes accepted for command-line numbers. A finite but huge number overflows in
// use (a force of 1e308 N gives infinite tensions and prints inf); these bounds are far beyond
// any rig and far below overflow of the products the commands form.
constexpr double kMaxCliLength = 1e6;  // positions [m]
constexpr double kMaxCliForce = 1e9;   // forces [N]
constexpr double kMaxCliAngle = 1e6;   // winch angles [rad]

// The usage error for an option's numbers that are not finite or exceed max in magnitude, or
// an empty string.
std::string check_numbers(const char* command, const char* option,
                          const std::vector<double>& values, double max, const char* unit) {
  for (const double x : values) {
    if (!std::isfinite(x)) {
      return fmt::format("cdprsim {}: {} must be finite numbers, got {}", command, option, x);
    }
    if (std::abs(x) > max) {
      return fmt::format(
          "cdprsim {}: {}: {:g} {} is out of range: the magnitude must not exceed {:g} {}", command,
          option, x, unit, max, unit);
    }
  }
  return "";
}

// Options shared by commands that take a model and an optional mapping override.
struct ModelOptions {
  std::string model;
  std::string mapping;
  bool json{false};
};

MomentMapping resolve_mapping(const RobotModel& model, const std::string& text) {
  if (text.empty()) return model.spec().mapping;
  return *moment_mapping_from_string(text);
}

void add_mapping_option(CLI::App* command, ModelOptions& options) {
  command
      ->add_option("--mapping", options.mapping,
                   "Moment map: exact or seed_adapted (default: "
                   "the model's)")
      ->check(CLI::IsMember({"exact", "seed_adapted"}));
}

std::string box_text(const Box& box) {
  return fmt::format("[0, {}] x [0, {}] x [{}, 0] m", box.d, box.s, -box.v);
}

// The catalogue (built-in, or one file checked on its own), one entry a line or as JSON.
int run_catalogue(const std::string& file, bool json) {
  const io::Catalogue& catalogue =
      file.empty() ? io::builtin_catalogue() : io::load_catalogue_file(file);
  if (json) {
    fmt::print("{}\n", io::catalogue_to_json(catalogue).dump(2));
    return kExitOk;
  }
  const auto opt = [](const std::optional<double>& v, double scale, const char* unit) {
    return v ? fmt::format("{:.5g} {}", *v * scale, unit) : std::string("-");
  };
  for (const auto& [id, m] : catalogue.motors) {
    fmt::print("motor    {:<34} {:>5.1f} V  nominal {:>9}  peak {:>9}  max {:>10}  {}\n", id,
               m.voltage_max, opt(m.current_nominal, 1.0, "A"), opt(m.current_peak, 1.0, "A"),
               opt(m.speed_max, 30.0 / std::numbers::pi, "rpm"), m.name);
  }
  for (const auto& [id, g] : catalogue.gearboxes) {
    fmt::print("gearbox  {:<34} {:>7.4g}:1  rated {:>9}  peak {:>9}  input max {:>10}  {}\n", id,
               g.ratio, opt(g.torque_rated, 1.0, "N m"), opt(g.torque_repeated_peak, 1.0, "N m"),
               opt(g.input_speed_max, 30.0 / std::numbers::pi, "rpm"), g.name);
  }
  return kExitOk;
}

int run_models() {
  for (const auto& name : io::builtin_model_names()) fmt::print("{}\n", name);
  return kExitOk;
}

// A point mass with 3 winches is shown as the 3-DOF core resolves it (its defaults, e.g. the
// drum radius, made explicit); every other model as the general cable robot.
int run_show(const ModelOptions& options) {
  const io::AnyModel model = io::load_any_model(options.model);
  if (options.json) {
    fmt::print("{}\n", (model.point_mass ? io::model_to_json(*model.point_mass)
                                         : io::model_to_json(model.robot))
                           .dump(2));
  } else {
    fmt::print("{}", model.point_mass ? io::model_to_yaml(*model.point_mass)
                                      : io::model_to_yaml(model.robot));
  }
  return kExitOk;
}

int run_validate(const std::string& file) {
  const io::AnyModel model = io::load_any_model_file(file);
  const CableRobot& robot = model.robot;
  if (model.point_mass) {
    fmt::print("{}: valid model '{}' ({} segments, {} rope runs, {} winches)\n",
               io::escape_text(file), robot.name(), robot.spec().segments.size(), robot.num_runs(),
               robot.num_winches());
  } else {
    fmt::print(
        "{}: valid model '{}' ({}-DOF {}, {} cables, {} rope runs, {} winches; ik, fk, "
        "workspace and the rigid-body scenarios of simulate take it)\n",
        io::escape_text(file), robot.name(), robot.dof(),
        robot.is_rigid_body() ? "rigid body" : "point mass", robot.num_cables(), robot.num_runs(),
        robot.num_winches());
  }
  return kExitOk;
}

struct IkArguments {
  std::vector<double> position, force, pose, wrench;
  std::string method{"exact"};
};

// A rigid body goes to the general cable robot's ik (general_ik.hpp); a point mass with three
// winches to the 3-DOF one below.
int run_ik(const ModelOptions& options, const IkArguments& args) {
  const std::vector<double>& position = args.position;
  const std::vector<double>& force = args.force;
  for (const std::string& error :
       {check_numbers("ik", "--position", position, kMaxCliLength, "m"),
        check_numbers("ik", "--force", force, kMaxCliForce, "N"),
        check_numbers("ik", "--pose", args.pose, kMaxCliLength, "m or rad"),
        check_numbers("ik", "--wrench", args.wrench, kMaxCliForce, "N or N m")}) {
    if (!error.empty()) {
      fmt::print(stderr, "{}\n", error);
      return kExitUsage;
    }
  }
  const io::AnyModel any = io::load_any_model(options.model);
  if (!any.point_mass) {
    const bool hanging = hanging_point(any.robot).has_value();
    if (!position.empty() && (!hanging || !args.pose.empty())) {
      if (hanging) {
        fmt::print(stderr,
                   "cdprsim ik: give either --position or --pose for the hanging carrier '{}'\n",
                   any.robot.name());
        return kExitUsage;
      }
      fmt::print(stderr,
                 "cdprsim ik: '{}' is a {}-DOF rigid body: give its pose with --pose X Y Z RX RY "
                 "RZ [m, rad], not --position\n",
                 any.robot.name(), any.robot.dof());
      return kExitUsage;
    }
    GeneralIkOptions general;
    if (!args.pose.empty()) general.pose = Eigen::Map<const Vec6>(args.pose.data());
    if (!position.empty()) general.position = Vec3(position[0], position[1], position[2]);
    if (!args.wrench.empty()) general.external_wrench = Eigen::Map<const Vec6>(args.wrench.data());
    if (!force.empty()) general.external_wrench.head<3>() += Vec3(force[0], force[1], force[2]);
    general.method =
        args.method == "closed_form" ? TensionMethod::kClosedForm : TensionMethod::kExact;
    general.json = options.json;
    return run_general_ik(any.robot, general);
  }
  if (!args.pose.empty() || !args.wrench.empty()) {
    fmt::print(stderr,
               "cdprsim ik: '{}' is a point-mass carrier: give --position X Y Z [m] and --force "
               "FX FY FZ [N] (--pose and --wrench are for rigid bodies)\n",
               any.robot.name());
    return kExitUsage;
  }
  if (position.empty()) {
    fmt::print(stderr, "cdprsim ik: --position X Y Z [m] is required for point-mass model '{}'\n",
               any.robot.name());
    return kExitUsage;
  }
  const RobotModel& model = *any.point_mass;
  const Vec3 p(position[0], position[1], position[2]);
  const Vec3 f = force.empty() ? Vec3::Zero() : Vec3(force[0], force[1], force[2]);
  if (!inside_box(model, p)) {
    fmt::print(stderr, "cdprsim ik: position ({}, {}, {}) m is outside the workspace box {}\n",
               p.x(), p.y(), p.z(), box_text(model.box()));
    return kExitInfeasible;
  }
  if (p.z() >= model.anchor_plane_z()) {
    fmt::print(stderr,
               "cdprsim ik: position ({}, {}, {}) m is not below the anchor plane z = {} m: the "
               "ropes cannot hold the carrier there\n",
               p.x(), p.y(), p.z(), model.anchor_plane_z());
    return kExitInfeasible;
  }
  const MomentMapping mapping = resolve_mapping(model, options.mapping);
  const InverseKinematicsResult ik = inverse_kinematics(model, p);
  const JacobianConditioning cond = conditioning(ik.jacobian);
  const StaticsResult st = statics(model, p, f, mapping);
  const WorkspaceCheck ws = check_workspace(model, p);
  const SegmentVector lengths = segment_lengths(model, p);
  const auto& spec = model.spec();

  Json out;
  out["model"] = model.name();
  out["moment_mapping"] = to_string(mapping);
  out["position"] = to_json(p);
  Json segment_names = Json::array();
  for (const auto& s : spec.segments) segment_names.push_back(s.name);
  out["segment_names"] = segment_names;
  out["segment_lengths"] = to_json_list(lengths);
  Json winch_names = Json::array();
  for (const auto& w : spec.winches) winch_names.push_back(w.name);
  out["winch_names"] = winch_names;
  out["winch_angles"] = to_json(ik.winch_angles);
  out["jacobian"] = to_json(ik.jacobian);
  out["jacobian_det"] = cond.determinant;
  out["condition_number"] = finite_or_null(cond.condition_number);
  out["external_force"] = to_json(f);
  out["winch_torques"] = to_json(st.winch_torques);
  Json run_names = Json::array();
  for (const auto& r : spec.runs) run_names.push_back(r.name);
  out["run_names"] = run_names;
  out["rope_tensions"] = to_json_list(st.tensions);
  out["slack_runs"] = st.slack_runs;
  out["force_residual"] = to_json(st.force_residual);
  // both moment maps side by side: the physical one and the paper's literal one
  const StaticsResult st_exact = statics(model, p, f, MomentMapping::kExact);
  const StaticsResult st_seed = statics(model, p, f, MomentMapping::kSeedAdapted);
  out["mapping_comparison"] = {{"exact",
                                {{"winch_torques", to_json(st_exact.winch_torques)},
                                 {"rope_tensions", to_json_list(st_exact.tensions)},
                                 {"force_residual", to_json(st_exact.force_residual)}}},
                               {"seed_adapted",
                                {{"winch_torques", to_json(st_seed.winch_torques)},
                                 {"rope_tensions", to_json_list(st_seed.tensions)},
                                 {"force_residual", to_json(st_seed.force_residual)}}}};
  out["in_workspace"] = ws.in_workspace();
  out["workspace"] = {{"inside_box", ws.inside_box},
                      {"below_anchors", ws.below_anchors},
                      {"nonsingular", ws.nonsingular},
                      {"taut", ws.taut}};
  if (options.json) {
    fmt::print("{}\n", out.dump(2));
    return kExitOk;
  }
  fmt::print("model {} at p = ({}, {}, {}) m, moment mapping {}\n", model.name(), p.x(), p.y(),
             p.z(), to_string(mapping));
  fmt::print("segment lengths [m]:");
  for (int j = 0; j < model.num_segments(); ++j) {
    fmt::print(" {}={:.6f}", spec.segments[static_cast<std::size_t>(j)].name, lengths(j));
  }
  fmt::print("\nwinch angles [rad]:  {:.9f} {:.9f} {:.9f}\n", ik.winch_angles(0),
             ik.winch_angles(1), ik.winch_angles(2));
  fmt::print("jacobian [rad/m]:\n");
  for (int i = 0; i < 3; ++i) {
    fmt::print("  {:12.6f} {:12.6f} {:12.6f}\n", ik.jacobian(i, 0), ik.jacobian(i, 1),
               ik.jacobian(i, 2));
  }
  fmt::print("det J = {:.6g}, cond J = {:.6g}\n", cond.determinant, cond.condition_number);
  fmt::print("winch torques [N m]: {:.6f} {:.6f} {:.6f}\n", st.winch_torques(0),
             st.winch_torques(1), st.winch_torques(2));
  fmt::print("rope tensions [N]:  ");
  for (int r = 0; r < model.num_runs(); ++r) {
    fmt::print(" {}={:.6f}", spec.runs[static_cast<std::size_t>(r)].name, st.tensions(r));
  }
  fmt::print("\n");
  if (st.slack_runs > 0) fmt::print("warning: {} rope run(s) slack\n", st.slack_runs);
  fmt::print("moment maps side by side (winch torques [N m] | force residual J^T M - W [N]):\n");
  for (const auto* result : {&st_exact, &st_seed}) {
    const Vec3& M = result->winch_torques;
    const Vec3& e = result->force_residual;
    fmt::print("  {:<12} {:11.6f} {:11.6f} {:11.6f} | {:10.3g} {:10.3g} {:10.3g}\n",
               result == &st_exact ? "exact" : "seed_adapted", M(0), M(1), M(2), e(0), e(1), e(2));
  }
  fmt::print("in workspace: {}\n", ws.in_workspace() ? "yes" : "no");
  return kExitOk;
}

// A point mass with three winches goes to the 3-DOF fk (winch angles); every other model to the
// general cable robot's (general_ik.hpp: cable lengths or winch angles).
int run_fk(const ModelOptions& options, const std::vector<double>& angles,
           const std::vector<double>& lengths, const std::vector<double>& guess,
           const std::optional<double>& tolerance) {
  for (const std::string& error : {check_numbers("fk", "--angles", angles, kMaxCliAngle, "rad"),
                                   check_numbers("fk", "--lengths", lengths, kMaxCliLength, "m"),
                                   check_numbers("fk", "--guess", guess, kMaxCliLength, "m")}) {
    if (!error.empty()) {
      fmt::print(stderr, "{}\n", error);
      return kExitUsage;
    }
  }
  const io::AnyModel any = io::load_any_model(options.model);
  if (!any.point_mass) {
    GeneralFkOptions general;
    general.lengths = lengths;
    general.winch_angles = angles;
    general.guess = guess;
    general.json = options.json;
    if (tolerance) general.fit_tolerance = *tolerance;
    return run_general_fk(any.robot, general);
  }
  if (!lengths.empty() || tolerance || angles.size() != 3 ||
      (!guess.empty() && guess.size() != 3)) {
    fmt::print(stderr,
               "cdprsim fk: '{}' is a point-mass carrier with 3 winches: give --angles T1 T2 T3 "
               "[rad] (and --guess X Y Z [m])\n",
               any.robot.name());
    return kExitUsage;
  }
  const RobotModel& model = *any.point_mass;
  const Vec3 theta(angles[0], angles[1], angles[2]);
  Vec3 start = model.reference_position();
  if (!guess.empty()) start = Vec3(guess[0], guess[1], guess[2]);
  const FkResult fk = forward_kinematics(model, theta, start);
  Json out;
  out["model"] = model.name();
  out["angles"] = to_json(theta);
  out["position"] = to_json(fk.position);
  out["status"] = to_string(fk.status);
  out["iterations"] = fk.iterations;
  out["residual"] = finite_or_null(fk.residual);
  if (options.json) {
    fmt::print("{}\n", out.dump(2));
  } else {
    fmt::print("status {} after {} iterations, residual {:.3g} rad\n", to_string(fk.status),
               fk.iterations, fk.residual);
    fmt::print("position [m]: {:.12f} {:.12f} {:.12f}\n", fk.position.x(), fk.position.y(),
               fk.position.z());
  }
  switch (fk.status) {
    case FkStatus::kConverged:
      return kExitOk;
    case FkStatus::kOutsideBox:
      fmt::print(stderr, "cdprsim fk: the angles place the carrier outside the workspace box {}\n",
                 box_text(model.box()));
      return kExitInfeasible;
    case FkStatus::kUnreachable:
      fmt::print(stderr,
                 "cdprsim fk: no carrier position below the anchors has these winch angles "
                 "(best residual {:.3g} rad)\n",
                 fk.residual);
      return kExitNumerical;
    case FkStatus::kMaxIterations:
      fmt::print(stderr, "cdprsim fk: no convergence in {} iterations (residual {:.3g} rad)\n",
                 fk.iterations, fk.residual);
      return kExitNumerical;
  }
  return kExitInternal;
}

}  // namespace

std::function<int()> register_commands(CLI::App& app) {
  // Option storage lives as long as the app: the returned closure reads it after parsing.
  struct State {
    ModelOptions show, ik, fk;
    std::string validate_file, catalogue_file;
    bool catalogue_json{false};
    std::vector<double> position, force, angles, lengths, guess;
    double fk_tolerance{0.0};  // 0: not given
    IkArguments ik_args;
    RunOptions simulate, compare;
  };
  auto state = std::make_shared<State>();

  auto* models = app.add_subcommand("models", "List the built-in model names, one a line");
  auto* show = app.add_subcommand("show", "Print the resolved model as YAML (or JSON)");
  show->add_option("MODEL", state->show.model, "Built-in model name or path")->required();
  show->add_flag("--json", state->show.json, "Print JSON instead of YAML");

  auto* validate = app.add_subcommand("validate", "Check a model file; exit 2 listing every error");
  validate->add_option("FILE", state->validate_file, "Model file")->required();

  auto* ik =
      app.add_subcommand("ik", "Inverse kinematics, Jacobian and statics at a position or pose");
  ik->add_option("MODEL", state->ik.model, "Built-in model name or path")->required();
  ik->add_option("--position", state->ik_args.position,
                 "Carrier position X Y Z [m] (point-mass models; required there). A hanging "
                 "rigid body (every cable at one point): point A, the orientation solved as the "
                 "static hanging pose (centre of mass below the point, reference yaw)")
      ->expected(3);
  ik->add_option("--pose", state->ik_args.pose,
                 "Rigid-body pose X Y Z [m] RX RY RZ [rad], roll-pitch-yaw about fixed axes "
                 "(default: the model's reference pose). A hanging body keeps X Y Z and RZ; RX "
                 "RY are solved so that gravity balances (the static hanging pose)")
      ->expected(6);
  ik->add_option("--force", state->ik_args.force, "External force on the carrier FX FY FZ [N]")
      ->expected(3);
  ik->add_option("--wrench", state->ik_args.wrench,
                 "Rigid body: external wrench about A, FX FY FZ [N] MX MY MZ [N m]")
      ->expected(6);
  ik->add_option("--method", state->ik_args.method,
                 "Rigid body: tension distribution, exact (default) or closed_form")
      ->check(CLI::IsMember({"exact", "closed_form"}));
  ik->add_flag("--json", state->ik.json, "Print JSON");
  add_mapping_option(ik, state->ik);

  auto* fk = app.add_subcommand(
      "fk", "Direct kinematics: winch angles or cable lengths to the carrier's pose");
  fk->add_option("MODEL", state->fk.model, "Built-in model name or path")->required();
  fk->add_option("--angles,--winch-angles", state->angles,
                 "Winch angles [rad], one per winch (T1 T2 T3 for a point-mass model)")
      ->expected(1, kMaxWinches);
  fk->add_option("--lengths", state->lengths,
                 "Rigid body: cable lengths L1 .. Lm [m], one per cable (as ik prints them). An "
                 "under-constrained (hanging) carrier gets its static equilibrium pose")
      ->expected(1, kMaxCables);
  fk->add_option("--guess", state->guess,
                 "Starting position X Y Z [m], or pose X Y Z RX RY RZ for a rigid body "
                 "(default: the reference pose)")
      ->expected(3, 6);
  fk->add_option("--tolerance", state->fk_tolerance,
                 "Rigid body: accept the least-squares pose when it meets every length to this "
                 "[m] (default 1e-6; lengths rounded in print are redundant)")
      ->check(CLI::Range(1e-15, 1.0));
  fk->add_flag("--json", state->fk.json, "Print JSON");

  auto* simulate =
      app.add_subcommand("simulate", "Run a scenario; write timeseries.csv and summary.json");
  simulate->add_option("SCENARIO", state->simulate.scenario, "Built-in scenario name or path")
      ->required();
  simulate->add_option("--out", state->simulate.out, "Output folder (default cdprsim-out/NAME)");
  simulate->add_flag("--strict", state->simulate.strict, "Exit 5 if any event was flagged");
  simulate->add_flag("--force", state->simulate.force,
                     "Write into a non-empty --out folder that is not a cdprsim result");
  simulate->add_flag("--yes", state->simulate.yes,
                     "Run even when the estimate is very large (> 5e7 steps or > 1 GB)");
  simulate->add_flag("--json", state->simulate.json, "Print the summary as JSON");
  simulate
      ->add_option("--repeat", state->simulate.repeat,
                   "Run N times; wall_time_s is the median (for timing)")
      ->check(CLI::Range(1, 1000));
  simulate->add_option("--mapping", state->simulate.mapping, "Override the moment map")
      ->check(CLI::IsMember({"exact", "seed_adapted"}));

  auto* compare = app.add_subcommand("compare", "The seed's CPR-A..D comparison (sec. 2.3)");
  compare->add_option("--out", state->compare.out, "Output folder (default cdprsim-compare)");
  compare->add_flag("--strict", state->compare.strict, "Exit 5 if any event was flagged");
  compare->add_flag("--force", state->compare.force,
                    "Write into a non-empty --out folder that is not a cdprsim result");
  compare
      ->add_option("--mapping", state->compare.mapping,
                   "Run one moment map only (default: exact and seed_adapted)")
      ->check(CLI::IsMember({"exact", "seed_adapted"}));

  auto* scenarios = app.add_subcommand("scenarios", "List the built-in scenario names");
  auto* catalogue = app.add_subcommand(
      "catalogue", "List the motor and gearbox catalogue (SI), or check a catalogue FILE");
  catalogue->add_option("FILE", state->catalogue_file, "A catalogue file instead of the built-in");
  catalogue->add_flag("--json", state->catalogue_json, "Print JSON");

  const CwuCommand cwu = register_cwu_command(app);
  const ReportCommand report = register_report_command(app);
  const DemoCommand demo = register_demo_command(app);
  const TrackCommand track = register_track_command(app);

  return [&app, state, models, show, validate, ik, fk, simulate, compare, scenarios, catalogue, cwu,
          report, demo, track]() -> int {
    if (cwu.command->parsed()) return cwu.run();
    if (track.command->parsed()) return track.run();
    if (report.command->parsed()) return report.run();
    if (demo.command->parsed()) return demo.run();
    if (simulate->parsed()) return run_simulate(state->simulate);
    if (compare->parsed()) return run_compare(state->compare);
    if (scenarios->parsed()) {
      for (const auto& name : io::builtin_scenario_names()) fmt::print("{}\n", name);
      return kExitOk;
    }
    if (catalogue->parsed()) return run_catalogue(state->catalogue_file, state->catalogue_json);
    if (models->parsed()) return run_models();
    if (show->parsed()) return run_show(state->show);
    if (validate->parsed()) return run_validate(state->validate_file);
    if (ik->parsed()) return run_ik(state->ik, state->ik_args);
    if (fk->parsed()) {
      std::optional<double> tolerance;
      if (state->fk_tolerance > 0.0) tolerance = state->fk_tolerance;
      return run_fk(state->fk, state->angles, state->lengths, state->guess, tolerance);
    }
    fmt::print(stderr, "{}", app.help());
    return kExitUsage;
  };
}

}  // namespace cdpr::cli
