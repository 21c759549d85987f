// One workspace grid, from its settings to its summary and folder (docs/workspace.md).
#include "cdpr/io/workspace_run.hpp"

#include <cmath>
#include <filesystem>
#include <tuple>

#include <fmt/format.h>

#include "cdpr/error.hpp"
#include "cdpr/io/result_folder.hpp"
#include "cdpr/io/results.hpp"
#include "cdpr/io/safe_text.hpp"
#include "cdpr/io/workspace_results.hpp"

namespace cdpr::io {
namespace {

using Json = nlohmann::ordered_json;

// Largest wrench-box half-width and orientation angle accepted: far beyond any rig, far below
// the overflow of the products formed (as the other commands bound their numbers).
constexpr double kMaxHalfWidth = 1e9;  // [N, N m]
constexpr double kMaxAngle = 1e3;      // [rad]
constexpr int kMaxThreads = 1024;
// Largest task speed and acceleration accepted (a cable camera moves at a few m/s).
constexpr double kMaxTaskSpeed = 1e3;         // [m/s]
constexpr double kMaxTaskAcceleration = 1e4;  // [m/s^2]

// Files a workspace run writes: removed first when an earlier result is replaced (the summary
// first, so that the folder stops being a result at once).
constexpr std::string_view kStale[] = {"summary.json", "points.csv"};

// The peak speed and acceleration of a scenario's reference and the per-axis peak of its
// disturbance, sampled at its control period (or 1 ms) over its duration.
struct ScenarioEnvelope {
  double speed{0.0}, acceleration{0.0};
  Vec3 force{Vec3::Zero()};
};
ScenarioEnvelope scenario_envelope(const Scenario& sc) {
  ScenarioEnvelope e;
  const double dt = sc.settings.controller.period > 0 ? sc.settings.controller.period : 1e-3;
  const double t0 = sc.trajectory.start_time();
  // every control instant is sampled: a reference too long for that is refused, not thinned
  // (the bound `cdprsim simulate` asks to confirm at)
  if (!(sc.settings.duration / dt <= kMaxStepsUnconfirmed)) {
    throw InvalidArgument(fmt::format(
        "--scenario '{}': its {:g} s at a {:g} s control period are {:.3g} instants, over the "
        "{:g} the actuator criterion samples for the reference's peak speed and acceleration",
        escape_text(sc.name), sc.settings.duration, dt, sc.settings.duration / dt,
        kMaxStepsUnconfirmed));
  }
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

void check_numbers(const char* option, const std::vector<double>& values, double max,
                   bool nonnegative) {
  for (const double x : values) {
    if (!std::isfinite(x)) {
      throw InvalidArgument(fmt::format("{} must be finite numbers, got {}", option, x));
    }
    if (nonnegative && x < 0.0) {
      throw InvalidArgument(
          fmt::format("{} are half-widths and must be >= 0, got {:g}", option, x));
    }
    if (std::abs(x) > max) {
      throw InvalidArgument(fmt::format(
          "{}: {:g} is out of range: the magnitude must not exceed {:g}", option, x, max));
    }
  }
}

}  // namespace

void prepare_workspace(const WorkspaceRequest& o, WorkspaceSetup& setup) {
  if (o.resolution < kMinWorkspaceResolution || o.resolution > kMaxWorkspaceResolution) {
    throw InvalidArgument(fmt::format("--resolution must be {}..{} points per axis, got {}",
                                      kMinWorkspaceResolution, kMaxWorkspaceResolution,
                                      o.resolution));
  }
  if (o.threads < 0 || o.threads > kMaxThreads) {
    throw InvalidArgument(
        fmt::format("--threads must be 0..{} (0: all cores), got {}", kMaxThreads, o.threads));
  }
  if (!o.wrench_box.empty() && o.wrench_box.size() != 6) {
    throw InvalidArgument(fmt::format("--wrench-box takes 6 numbers, got {}", o.wrench_box.size()));
  }
  if (!o.orientation.empty() && o.orientation.size() != 3) {
    throw InvalidArgument(
        fmt::format("--orientation takes 3 numbers, got {}", o.orientation.size()));
  }
  if (o.directions.size() % 3 != 0) {
    throw InvalidArgument("--direction takes 3 numbers (DX DY DZ) per direction");
  }
  check_numbers("--wrench-box", o.wrench_box, kMaxHalfWidth, true);
  check_numbers("--orientation", o.orientation, kMaxAngle, false);
  for (const auto& [name, value, max] : {std::tuple{"--v-max", o.v_max, kMaxTaskSpeed},
                                         std::tuple{"--a-max", o.a_max, kMaxTaskAcceleration}}) {
    if (value && !(std::isfinite(*value) && *value >= 0.0 && *value <= max)) {
      throw InvalidArgument(
          fmt::format("{} must be a finite number in [0, {:g}], got {}", name, max, *value));
    }
  }
  check_numbers("--direction", o.directions, 1e6, false);
  for (std::size_t k = 0; k + 2 < o.directions.size(); k += 3) {
    if (Vec3(o.directions[k], o.directions[k + 1], o.directions[k + 2]).norm() == 0.0) {
      throw InvalidArgument("--direction must not be 0 0 0");
    }
  }
  // with a scenario, its model text (the model it runs) and its drives
  std::optional<Scenario> scenario;
  if (!o.scenario.empty()) {
    if (o.model_text) {  // a sweep's variant of the scenario's model
      const std::string_view builtin = builtin_scenario_text(o.scenario);
      scenario = builtin.empty()
                     ? parse_scenario(read_text_file(o.scenario), o.scenario,
                                      std::filesystem::path(o.scenario).parent_path().string(),
                                      *o.model_text)
                     : parse_scenario(builtin, "builtin:" + o.scenario, "", *o.model_text);
    } else {
      scenario = load_scenario(o.scenario);
    }
  }
  setup.any = o.model_text ? parse_any_model(o.model_text->text, o.model_text->file_name)
                           : load_any_model(o.model);
  if (scenario) {
    const std::string& runs = scenario->model ? scenario->model->name() : scenario->robot->name();
    if (runs != setup.any->robot.name()) {
      throw InvalidArgument(fmt::format(
          "scenario '{}' runs model '{}', not '{}'; the actuator criterion takes a scenario of "
          "the same model (its drives)",
          escape_text(scenario->name), escape_text(runs), escape_text(setup.any->robot.name())));
    }
    setup.any = parse_any_model(scenario->model_text, scenario->file);
  }
  const AnyModel& any = *setup.any;
  const CableRobot& robot = any.robot;
  WrenchWorkspaceOptions& options = setup.options;
  options.resolution = o.resolution;
  options.threads = o.threads;
  if (!o.wrench_box.empty()) {
    for (std::size_t i = 0; i < 6; ++i) {
      options.wrench_half_widths(static_cast<Eigen::Index>(i)) = o.wrench_box[i];
    }
    if (!robot.is_rigid_body() && options.wrench_half_widths.tail<3>().any()) {
      throw InvalidArgument(
          fmt::format("model '{}' is a point-mass carrier, which takes no moment: give "
                      "--wrench-box FX FY FZ 0 0 0",
                      escape_text(robot.name())));
    }
  }
  if (!o.orientation.empty()) {
    if (!robot.is_rigid_body()) {
      throw InvalidArgument(fmt::format(
          "model '{}' is a point-mass carrier: --orientation applies to rigid-body models only",
          escape_text(robot.name())));
    }
    options.orientation = Vec3(o.orientation[0], o.orientation[1], o.orientation[2]);
  }

  // the actuator criterion: the scenario's drives and task, or the model's own motors (hold
  // only unless --v-max / --a-max); a 3-winch point mass on its RobotModel (the moment map),
  // every other robot on the general plant
  setup.actuator_source = nullptr;
  const ModelSpec& spec = any.point_mass ? any.point_mass->spec() : robot.spec();
  bool model_drives = !spec.winches.empty();
  for (const Winch& w : spec.winches) model_drives = model_drives && w.motor;
  if ((!o.directions.empty() || o.v_max || o.a_max) && !scenario && !model_drives) {
    throw InvalidArgument(fmt::format(
        "--direction, --v-max and --a-max need drives: give --scenario (model '{}' declares no "
        "motors)",
        escape_text(robot.name())));
  }
  if (scenario || model_drives) {
    WrenchWorkspaceOptions::Actuators a;
    a.model = any.point_mass ? &*any.point_mass : nullptr;
    std::vector<std::string> sources;
    if (scenario) {
      const ScenarioEnvelope e = scenario_envelope(*scenario);
      a.drives = scenario->drives;
      a.robot_drives = scenario->robot_drives;
      a.task.mapping = scenario->settings.mapping;
      a.task.speed = o.v_max.value_or(e.speed);
      a.task.acceleration = o.a_max.value_or(e.acceleration);
      sources = scenario->actuator_sources;
      if (o.wrench_box.empty()) options.wrench_half_widths.head<3>() = e.force;
    } else {
      try {
        if (any.point_mass) {
          a.drives = model_drive_trains(*any.point_mass);
        } else {
          a.robot_drives = model_drive_trains(spec);
        }
      } catch (const InvalidArgument& e) {
        throw FileError({{o.model, 0, 0, "winches", e.what()}});
      }
      a.task.speed = o.v_max.value_or(0.0);
      a.task.acceleration = o.a_max.value_or(0.0);
      a.task.mapping = spec.mapping;
      for (const Winch& w : spec.winches) {
        sources.push_back(w.name + ": model file motor '" + w.motor->name + "'");
      }
    }
    for (std::size_t k = 0; k + 2 < o.directions.size(); k += 3) {
      a.task.directions.emplace_back(o.directions[k], o.directions[k + 1], o.directions[k + 2]);
    }
    Json supply = Json::array();
    if (a.model != nullptr) {
      for (const DriveTrain& d : a.drives) supply.push_back(d.voltage_max);
    } else {
      for (const DriveTrain& d : a.robot_drives) supply.push_back(d.voltage_max);
    }
    setup.actuator_source = Json{
        {"drives", scenario ? Json("scenario") : Json("model")},
        {"scenario", scenario ? Json(scenario->file) : Json(nullptr)},
        {"sources", sources},
        {"speed_m_per_s", a.task.speed},
        {"acceleration_m_per_s2", a.task.acceleration},
        {"directions", a.task.directions.empty() ? Json("grid26") : Json(a.task.directions.size())},
        {"modes", "hold; start (0, a d); accelerate (v d, a d); brake (v d, -a d)"},
        {"supply_voltage_V", supply},
        {"mapping", to_string(a.model != nullptr ? a.task.mapping : MomentMapping::kExact)}};
    options.actuators = std::move(a);
  }
  setup.source = builtin_model_text(o.model).empty() ? o.model : "builtin:" + o.model;
}

WorkspaceRun run_workspace(const WorkspaceSetup& setup, const std::string& out_dir, bool force,
                           const std::atomic<bool>* stop) {
  if (!out_dir.empty()) prepare_result_folder(out_dir, force, kStale);
  const CableRobot& robot = setup.any->robot;
  WrenchWorkspaceOptions options = setup.options;
  options.stop = stop;
  WorkspaceRun run;
  const WrenchWorkspaceEvaluator evaluator(robot, options);  // the binding texts' directions
  run.result = evaluate_wrench_workspace(robot, options);
  if (run.result.interrupted) {
    run.interrupted = true;
    return run;
  }
  run.summary = out_dir.empty()
                    ? workspace_summary_json(setup.source, robot, run.result, evaluator,
                                             options.wrench_half_widths, options.max_condition, "",
                                             setup.actuator_source)
                    : write_workspace_folder(out_dir, setup.source, robot, run.result, evaluator,
                                             options, setup.actuator_source);
  return run;
}

}  // namespace cdpr::io
