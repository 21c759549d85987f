// workspace: the wrench-feasible and wrench-closure workspace of any model on a grid.
#include "workspace_command.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/core.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cdpr/error.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/result_folder.hpp"
#include "cdpr/io/safe_text.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/io/workspace_results.hpp"
#include "cdpr/statics/wrench_workspace.hpp"
#include "cdpr/version.hpp"
#include "exit_codes.hpp"
#include "interrupt.hpp"

namespace cdpr::cli {
namespace {

using Json = nlohmann::ordered_json;

// Largest wrench-box half-width and orientation angle accepted: far beyond any rig, far below
// the overflow of the products formed (as the other commands bound their numbers).
constexpr double kMaxHalfWidth = 1e9;  // [N, N m]
constexpr double kMaxAngle = 1e3;      // [rad]
constexpr int kMaxThreads = 1024;

// Files a workspace run writes: removed first when an earlier result is replaced (the summary
// first, so that the folder stops being a result at once).
constexpr std::string_view kStale[] = {"summary.json", "points.csv"};

struct Options {
  std::string model;
  int resolution{21};
  std::vector<double> wrench_box;
  std::vector<double> orientation;
  std::string out;
  bool force{false};
  bool json{false};
  int threads{0};
  // the actuator criterion
  std::string scenario;
  std::optional<double> v_max, a_max;
  std::vector<double> directions;  // DX DY DZ per --direction
};

// Largest task speed and acceleration accepted (a cable camera moves at a few m/s).
constexpr double kMaxTaskSpeed = 1e3;         // [m/s]
constexpr double kMaxTaskAcceleration = 1e4;  // [m/s^2]

// The peak speed and acceleration of a scenario's reference and the per-axis peak of its
// disturbance, sampled at its control period (or 1 ms) over its duration.
struct ScenarioEnvelope {
  double speed{0.0}, acceleration{0.0};
  Vec3 force{Vec3::Zero()};
};
ScenarioEnvelope scenario_envelope(const io::Scenario& sc) {
  ScenarioEnvelope e;
  const double dt = sc.settings.controller.period > 0 ? sc.settings.controller.period : 1e-3;
  const double t0 = sc.trajectory.start_time();
  const auto steps = static_cast<long>(std::ceil(sc.settings.duration / dt));
  for (long k = 0; k <= steps; ++k) {
    const double t = t0 + std::min(sc.settings.duration, static_cast<double>(k) * dt);
    const TrajectorySample r = sc.trajectory.sample(t);
    e.speed = std::max(e.speed, r.velocity.norm());
    e.acceleration = std::max(e.acceleration, r.acceleration.norm());
    e.force = e.force.cwiseMax(sc.disturbance.force(t).cwiseAbs());
  }
  return e;
}

std::string check_numbers(const char* option, const std::vector<double>& values, double max,
                          bool nonnegative) {
  for (const double x : values) {
    if (!std::isfinite(x)) {
      return fmt::format("cdprsim workspace: {} must be finite numbers, got {}", option, x);
    }
    if (nonnegative && x < 0.0) {
      return fmt::format("cdprsim workspace: {} are half-widths and must be >= 0, got {:g}", option,
                         x);
    }
    if (std::abs(x) > max) {
      return fmt::format(
          "cdprsim workspace: {}: {:g} is out of range: the magnitude must not "
          "exceed {:g}",
          option, x, max);
    }
  }
  return "";
}

void print_text(const CableRobot& robot, const WrenchWorkspaceResult& r, const Json& s) {
  fmt::print("workspace of {} ({}, {} DOF, {} rope runs): {}^3 = {} points\n",
             io::escape_text(robot.name()), robot.is_rigid_body() ? "rigid body" : "point mass",
             r.dof, robot.num_runs(), r.resolution, r.points.size());
  if (robot.is_rigid_body()) {
    fmt::print("orientation rx ry rz = ({:.6f}, {:.6f}, {:.6f}) rad\n", r.orientation.x(),
               r.orientation.y(), r.orientation.z());
  }
  fmt::print("tension bounds [{:g}, {:g}] N per run, {} wrench-box vertex(es)\n", r.min_tension,
             r.max_tension, r.wrench_vertices);
  fmt::print("{:<16} {:>9} {:>13} {:>9}\n", "criterion", "points", "volume [m^3]", "fraction");
  const auto row = [](const char* name, const WorkspaceMeasure& m) {
    fmt::print("{:<16} {:>9} {:>13.6f} {:>9.4f}\n", name, m.points, m.volume_m3, m.fraction);
  };
  row("kinematic", r.kinematic);
  row("wrench_feasible", r.wrench_feasible);
  row("wrench_closure", r.wrench_closure);
  if (r.actuator_evaluated) row("actuator", r.actuator);
  if (r.inscribed.found) {
    const InscribedBox& b = r.inscribed;
    fmt::print(
        "inscribed box (wrench-feasible): x [{:.4f}, {:.4f}] y [{:.4f}, {:.4f}] z [{:.4f}, "
        "{:.4f}] m, {} x {} x {} points, {:.6f} m^3\n",
        b.min_point.x(), b.max_point.x(), b.min_point.y(), b.max_point.y(), b.min_point.z(),
        b.max_point.z(), b.count[0], b.count[1], b.count[2], b.volume_m3);
  } else {
    fmt::print("inscribed box (wrench-feasible): none (no feasible point)\n");
  }
  if (r.actuator_evaluated && !s["actuator_binding"]["limits"].empty()) {
    fmt::print("actuator binding:");
    for (const auto& [name, count] : s["actuator_binding"]["limits"].items()) {
      fmt::print(" {} {}", io::escape_text(name), count.get<std::size_t>());
    }
    fmt::print("\n");
  }
  if (!s["binding"].empty()) {
    fmt::print("binding:");
    for (const auto& [name, count] : s["binding"].items()) {
      fmt::print(" {} {}", io::escape_text(name), count.get<std::size_t>());
    }
    fmt::print("\n");
  }
  fmt::print("{:.3g} points/s on {} thread(s), {:.3f} s\n",
             r.wall_time_s > 0 ? static_cast<double>(r.points.size()) / r.wall_time_s : 0.0,
             r.threads, r.wall_time_s);
}

int run_workspace(const Options& o) {
  if (o.resolution < kMinWorkspaceResolution || o.resolution > kMaxWorkspaceResolution) {
    fmt::print(stderr, "cdprsim workspace: --resolution must be {}..{} points per axis, got {}\n",
               kMinWorkspaceResolution, kMaxWorkspaceResolution, o.resolution);
    return kExitUsage;
  }
  if (o.threads < 0 || o.threads > kMaxThreads) {
    fmt::print(stderr, "cdprsim workspace: --threads must be 0..{} (0: all cores), got {}\n",
               kMaxThreads, o.threads);
    return kExitUsage;
  }
  for (const std::string& error :
       {check_numbers("--wrench-box", o.wrench_box, kMaxHalfWidth, true),
        check_numbers("--orientation", o.orientation, kMaxAngle, false)}) {
    if (!error.empty()) {
      fmt::print(stderr, "{}\n", error);
      return kExitUsage;
    }
  }
  for (const auto& [name, value, max] : {std::tuple{"--v-max", o.v_max, kMaxTaskSpeed},
                                         std::tuple{"--a-max", o.a_max, kMaxTaskAcceleration}}) {
    if (value && !(std::isfinite(*value) && *value >= 0.0 && *value <= max)) {
      fmt::print(stderr, "cdprsim workspace: {} must be a finite number in [0, {:g}], got {}\n",
                 name, max, *value);
      return kExitUsage;
    }
  }
  if (const std::string error = check_numbers("--direction", o.directions, 1e6, false);
      !error.empty()) {
    fmt::print(stderr, "{}\n", error);
    return kExitUsage;
  }
  for (std::size_t k = 0; k + 2 < o.directions.size(); k += 3) {
    if (Vec3(o.directions[k], o.directions[k + 1], o.directions[k + 2]).norm() == 0.0) {
      fmt::print(stderr, "cdprsim workspace: --direction must not be 0 0 0\n");
      return kExitUsage;
    }
  }
  // with a scenario, its model text (the model it runs) and its drives
  std::optional<io::Scenario> scenario;
  if (!o.scenario.empty()) scenario = io::load_scenario(o.scenario);
  io::AnyModel any = io::load_any_model(o.model);
  if (scenario) {
    if (!scenario->model || scenario->model->name() != any.robot.name()) {
      fmt::print(
          stderr,
          "cdprsim workspace: scenario '{}' runs model '{}', not '{}'; the actuator "
          "criterion takes a 3-winch point-mass scenario of the same model\n",
          io::escape_text(scenario->name),
          io::escape_text(scenario->model ? scenario->model->name() : scenario->robot->name()),
          io::escape_text(any.robot.name()));
      return kExitUsage;
    }
    any = io::parse_any_model(scenario->model_text, scenario->file);
  }
  const CableRobot& robot = any.robot;
  WrenchWorkspaceOptions options;
  options.resolution = o.resolution;
  options.threads = o.threads;
  if (!o.wrench_box.empty()) {
    for (std::size_t i = 0; i < 6; ++i) {
      options.wrench_half_widths(static_cast<Eigen::Index>(i)) = o.wrench_box[i];
    }
    if (!robot.is_rigid_body() && options.wrench_half_widths.tail<3>().any()) {
      fmt::print(stderr,
                 "cdprsim workspace: model '{}' is a point-mass carrier, which takes no moment: "
                 "give --wrench-box FX FY FZ 0 0 0\n",
                 io::escape_text(robot.name()));
      return kExitUsage;
    }
  }
  if (!o.orientation.empty()) {
    if (!robot.is_rigid_body()) {
      fmt::print(stderr,
                 "cdprsim workspace: model '{}' is a point-mass carrier: --orientation applies "
                 "to rigid-body models only\n",
                 io::escape_text(robot.name()));
      return kExitUsage;
    }
    options.orientation = Vec3(o.orientation[0], o.orientation[1], o.orientation[2]);
  }

  // the actuator criterion: the scenario's drives and task, or the model's own motors (hold
  // only unless --v-max / --a-max)
  Json actuator_source = nullptr;
  bool model_drives = any.point_mass.has_value();
  if (model_drives) {
    for (const Winch& w : any.point_mass->spec().winches) model_drives = model_drives && w.motor;
  }
  if ((!o.directions.empty() || o.v_max || o.a_max) && !scenario && !model_drives) {
    fmt::print(stderr,
               "cdprsim workspace: --direction, --v-max and --a-max need drives: give --scenario "
               "(model '{}' declares no motors)\n",
               io::escape_text(robot.name()));
    return kExitUsage;
  }
  if (scenario || model_drives) {
    WrenchWorkspaceOptions::Actuators a;
    a.model = &*any.point_mass;
    std::vector<std::string> sources;
    if (scenario) {
      const ScenarioEnvelope e = scenario_envelope(*scenario);
      a.drives = scenario->drives;
      a.task.mapping = scenario->settings.mapping;
      a.task.speed = o.v_max.value_or(e.speed);
      a.task.acceleration = o.a_max.value_or(e.acceleration);
      sources = scenario->actuator_sources;
      if (o.wrench_box.empty()) options.wrench_half_widths.head<3>() = e.force;
    } else {
      try {
        a.drives = model_drive_trains(*any.point_mass);
      } catch (const InvalidArgument& e) {
        fmt::print(stderr, "cdprsim workspace: {}\n", io::escape_text(e.what()));
        return kExitModelError;
      }
      a.task.speed = o.v_max.value_or(0.0);
      a.task.acceleration = o.a_max.value_or(0.0);
      a.task.mapping = any.point_mass->spec().mapping;
      for (const Winch& w : any.point_mass->spec().winches) {
        sources.push_back(w.name + ": model file motor '" + w.motor->name + "'");
      }
    }
    for (std::size_t k = 0; k + 2 < o.directions.size(); k += 3) {
      a.task.directions.emplace_back(o.directions[k], o.directions[k + 1], o.directions[k + 2]);
    }
    Json supply = Json::array();
    for (const DriveTrain& d : a.drives) supply.push_back(d.voltage_max);
    actuator_source = Json{
        {"drives", scenario ? Json("scenario") : Json("model")},
        {"scenario", scenario ? Json(scenario->file) : Json(nullptr)},
        {"sources", sources},
        {"speed_m_per_s", a.task.speed},
        {"acceleration_m_per_s2", a.task.acceleration},
        {"directions", a.task.directions.empty() ? Json("grid26") : Json(a.task.directions.size())},
        {"modes", "hold; start (0, a d); accelerate (v d, a d); brake (v d, -a d)"},
        {"supply_voltage_V", supply},
        {"mapping", to_string(a.task.mapping)}};
    options.actuators = std::move(a);
  }

  if (!o.out.empty()) io::prepare_result_folder(o.out, o.force, kStale);
  const InterruptGuard guard;
  options.stop = &InterruptGuard::flag();
  WrenchWorkspaceResult result;
  std::optional<WrenchWorkspaceEvaluator> evaluator_storage;
  try {
    evaluator_storage.emplace(robot, options);  // the binding texts' directions and vertices
    result = evaluate_wrench_workspace(robot, options);
  } catch (const InvalidArgument& e) {
    fmt::print(stderr, "cdprsim {}\n", io::escape_text(e.what()));
    return kExitUsage;
  }
  if (result.interrupted) {
    fmt::print(stderr, "cdprsim workspace: interrupted; no summary written\n");
    return kExitInterrupted;
  }
  const WrenchWorkspaceEvaluator& evaluator = *evaluator_storage;
  const std::string source =
      io::builtin_model_text(o.model).empty() ? o.model : "builtin:" + o.model;
  std::string points_file;
  if (!o.out.empty()) {
    points_file = "points.csv";
    io::write_workspace_points((std::filesystem::path(o.out) / points_file).string(), robot, result,
                               &evaluator, options.wrench_half_widths);
  }
  const Json summary =
      io::workspace_summary_json(source, robot, result, evaluator, options.wrench_half_widths,
                                 options.max_condition, points_file, actuator_source);
  if (!o.out.empty()) {
    // last and atomically: the folder is a complete result only once this exists
    io::write_file_atomic((std::filesystem::path(o.out) / "summary.json").string(),
                          summary.dump(2) + "\n");
  }
  if (o.json) {
    fmt::print("{}\n", summary.dump(2));
  } else {
    print_text(robot, result, summary);
    if (!o.out.empty()) {
      fmt::print("results: {}/points.csv, {}/summary.json\n", io::escape_text(o.out),
                 io::escape_text(o.out));
    }
  }
  return kExitOk;
}

}  // namespace

WorkspaceCommand register_workspace_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* ws = app.add_subcommand(
      "workspace",
      "Wrench-feasible and wrench-closure workspace on a grid; write points.csv and summary.json");
  ws->add_option("MODEL", o->model, "Built-in model name or path")->required();
  ws->add_option("--resolution", o->resolution,
                 fmt::format("Grid points per axis, {}..{} (default 21)", kMinWorkspaceResolution,
                             kMaxWorkspaceResolution));
  ws->add_option("--wrench-box", o->wrench_box,
                 "Half-widths of the external wrench box about A, FX FY FZ [N] MX MY MZ [N m]: "
                 "every vertex (plus gravity) must be held (default: gravity only)")
      ->expected(6);
  ws->add_option("--orientation", o->orientation,
                 "Rigid body: carrier orientation RX RY RZ [rad], roll-pitch-yaw about fixed axes "
                 "(default: the model's reference orientation)")
      ->expected(3);
  ws->add_option("--out", o->out, "Output folder for points.csv and summary.json (default: none)");
  ws->add_flag("--force", o->force,
               "Write into a non-empty --out folder that is not a cdprsim result");
  ws->add_flag("--json", o->json, "Print the summary as JSON");
  ws->add_option("--threads", o->threads, "Worker threads (default 0: all cores)");
  ws->add_option("--scenario", o->scenario,
                 "Actuator criterion with this scenario's drives (built-in name or path); its "
                 "reference's peak speed and acceleration and its disturbance's peak force are "
                 "the defaults of --v-max, --a-max and --wrench-box");
  ws->add_option("--v-max", o->v_max, "Actuator criterion: carrier speed to move with [m/s]");
  ws->add_option("--a-max", o->a_max,
                 "Actuator criterion: carrier acceleration to move with [m/s^2]");
  ws->add_option("--direction", o->directions,
                 "Actuator criterion: a direction of motion DX DY DZ (repeatable; each also "
                 "reversed; default: the 26 grid directions)")
      ->expected(3)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  return WorkspaceCommand{ws, [o]() { return run_workspace(*o); }};
}

}  // namespace cdpr::cli
