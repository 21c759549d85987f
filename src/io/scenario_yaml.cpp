// Scenario files: YAML -> Scenario (model, drives, trajectory, disturbance, settings).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "cdpr/io/catalogue.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/safe_text.hpp"
#include "cdpr/io/scenario.hpp"
#include "embedded_table.hpp"
#include "strict_yaml.hpp"
#include "tracking_yaml.hpp"

namespace cdpr::internal {
extern const std::pair<std::string_view, std::string_view> kBuiltinScenarios[];
extern const int kBuiltinScenariosCount;
}  // namespace cdpr::internal

namespace cdpr::io {
namespace {

const std::span<const internal::EmbeddedFile> kScenarios(
    cdpr::internal::kBuiltinScenarios,
    static_cast<std::size_t>(cdpr::internal::kBuiltinScenariosCount));

using internal::MapReader;
using internal::ReadContext;

std::string resolve_path(const std::string& base_dir, const std::string& path) {
  if (path.empty() || path.front() == '/' || base_dir.empty()) return path;
  return (std::filesystem::path(base_dir) / path).string();
}

// The scalar text of map[key], or "" when the key is absent or not a scalar. (yaml-cpp throws on
// IsScalar() of a missing key's node, so test IsDefined() first.)
std::string scalar_of(const YAML::Node& map, const char* key) {
  if (!map.IsMap()) return "";
  const YAML::Node value = map[key];
  return value.IsDefined() && value.IsScalar() ? value.Scalar() : "";
}

// A gain given as one number (all winches) or as [k1, k2, k3].
std::optional<Vec3> read_gain(ReadContext& context, const MapReader& map, std::string_view key) {
  const YAML::Node node = map.get(key, true);
  if (!node.IsDefined()) return std::nullopt;
  if (node.IsScalar()) {
    const auto x = internal::read_number(context, node, map.child_path(key));
    if (x) return Vec3::Constant(*x);
    return std::nullopt;
  }
  return internal::read_vec3(context, node, map.child_path(key));
}

// A gain for each of n winches: one number for all, or a list of n [V/rad, V s/rad].
WinchVector read_gains(ReadContext& context, const MapReader& map, std::string_view key, int n) {
  WinchVector gains = WinchVector::Zero(n);
  const YAML::Node node = map.get(key, true);
  if (!node.IsDefined()) return gains;
  if (node.IsScalar()) {
    if (const auto x = internal::read_number(context, node, map.child_path(key))) {
      gains.setConstant(*x);
    }
    return gains;
  }
  if (!node.IsSequence() || static_cast<int>(node.size()) != n) {
    context.error(
        node, map.child_path(key),
        fmt::format("give one number for every winch, or a list of {} (one per winch)", n));
    return gains;
  }
  for (int i = 0; i < n; ++i) {
    const std::string path = fmt::format("{}[{}]", map.child_path(key), i);
    gains(i) =
        internal::read_number(context, node[static_cast<std::size_t>(i)], path).value_or(0.0);
  }
  return gains;
}

// The model: a built-in name or a path relative to the scenario.
void read_model(ReadContext& context, const MapReader& root, const std::string& base_dir,
                const ModelText* given, Scenario& scenario) {
  const auto reference = root.string("model", true);
  if (!reference) return;
  try {
    // the text is kept so a result folder carries the model it ran (model.yaml)
    std::string text;
    std::string name = *reference;
    if (given != nullptr) {
      text = given->text;
      name = given->file_name;
    } else if (const auto builtin = builtin_model_text(*reference); !builtin.empty()) {
      text = std::string(builtin);
      name = "builtin:" + *reference;
    } else {
      name = resolve_path(base_dir, *reference);
      text = read_text_file(name);
    }
    AnyModel any = parse_any_model(text, name);
    if (any.point_mass) {
      scenario.model.emplace(std::move(*any.point_mass));
    } else {
      scenario.robot.emplace(std::move(any.robot));
    }
    scenario.model_text = std::move(text);
  } catch (const FileError& e) {
    for (const auto& d : e.diagnostics()) {
      context.error(root.get("model", true), "model", "in " + d.str());
    }
  }
}

// One winch's drive as a scenario names it: a motor, a gearbox, the total ratio with a belt after
// the gearbox, the drum inertia (absent: the model's).
struct DriveChoice {
  std::optional<Motor> motor;
  std::string motor_label;
  std::optional<Gearbox> box;
  std::string box_label;
  std::optional<double> ratio;
  std::optional<double> drum_inertia;

  [[nodiscard]] Gearbox gearbox() const {
    Gearbox g = box.value_or(Gearbox{});
    if (ratio) {
      // the belt sits after the gearbox: its output torque is the drum's over the belt ratio
      if (!g.stage_ratio) g.stage_ratio = g.ratio;
      g.ratio = *ratio;
    }
    return g;
  }
  [[nodiscard]] std::string gearbox_label() const {
    std::string label = box ? box_label : std::string("no gearbox (ratio 1)");
    if (ratio) label += fmt::format(", total ratio set to {} (belt included)", *ratio);
    return label;
  }
};

// Reads the motor, gearbox, gear_ratio and drum_inertia keys of block into choice: a key that is
// there replaces what choice holds.
void read_drive_choice(ReadContext& context, const MapReader& block, const std::string& path,
                       bool motor_required, DriveChoice& choice) {
  if (block.has("motor") || motor_required) {
    choice.motor = internal::read_motor_reference(context, block.get("motor", motor_required),
                                                  path + ".motor", choice.motor_label);
  }
  if (block.has("gearbox")) {
    choice.box = internal::read_gearbox_reference(context, block.get("gearbox", false),
                                                  path + ".gearbox", choice.box_label);
  }
  if (block.has("gear_ratio")) {
    choice.ratio = internal::positive(context, block, "gear_ratio", false, 1.0);
  }
  if (block.has("drum_inertia")) {
    choice.drum_inertia = internal::positive(context, block, "drum_inertia", false, 0.0, true);
  }
}

// Drive trains: the actuators block for all winches, or each winch's own motor blocks.
void read_actuators(ReadContext& context, const MapReader& root, Scenario& scenario) {
  if (!scenario.model && !scenario.robot) return;
  const ModelSpec& spec = scenario.model ? scenario.model->spec() : scenario.robot->spec();
  const std::size_t winches = spec.winches.size();
  // the drive trains found, into the 3-DOF core's array or the general robot's list
  const auto assign = [&](const std::vector<DriveTrain>& drives) {
    if (scenario.model) {
      std::copy(drives.begin(), drives.end(), scenario.drives.begin());
    } else {
      scenario.robot_drives = drives;
    }
  };
  if (!root.has("actuators")) {
    try {
      std::vector<DriveTrain> drives;
      for (std::size_t i = 0; i < winches; ++i) {
        const Winch& w = spec.winches[i];
        if (!w.motor) {
          throw InvalidArgument("winches[" + std::to_string(i) + "] (" + w.name +
                                ") declares no motor: the dynamics need one per winch");
        }
        drives.push_back(make_drive_train(*w.motor, w.gearbox.value_or(Gearbox{}), w.drum_inertia));
        scenario.actuator_sources.push_back(w.name + ": model file motor '" + w.motor->name +
                                            "' (" + w.motor->source + ")");
      }
      assign(drives);
    } catch (const InvalidArgument& e) {
      context.error_at_path("model",
                            std::string(e.what()) + "; add an actuators block to the scenario");
    }
    return;
  }
  const MapReader block(context, root.get("actuators", false), "actuators",
                        {"motor", "gearbox", "gear_ratio", "drum_inertia", "neglect_inductance",
                         "coefficients", "gear_efficiency", "gear_power_band", "winches"});
  if (!block.valid()) return;
  if (block.has("coefficients")) {
    for (const char* key : {"motor", "gearbox", "gear_ratio", "neglect_inductance", "drum_inertia",
                            "gear_efficiency", "gear_power_band", "winches"}) {
      if (block.has(key)) {
        context.error(block.get(key, false), block.child_path(key),
                      "not allowed with coefficients (G_v, L_v, S_v given directly)");
      }
    }
    const MapReader c(context, block.get("coefficients", false), "actuators.coefficients",
                      {"gv", "lv", "sv", "voltage_max"});
    const auto gv = c.number("gv", true), lv = c.number("lv", true), sv = c.number("sv", true),
               vmax = c.number("voltage_max", true);
    if (gv && lv && sv && vmax) {
      try {
        const DriveTrain d = drive_train_from_coefficients(*gv, *lv, *sv, *vmax);
        assign(std::vector<DriveTrain>(winches, d));
        scenario.actuator_sources.assign(winches, "G_v, L_v, S_v given directly in the scenario");
      } catch (const InvalidArgument& e) {
        context.error_at_path("actuators.coefficients", e.what());
      }
    }
    return;
  }
  // the drive every winch gets, then each `winches.NAME` block's changes to it
  const bool per_winch = block.has("winches");
  DriveChoice base;
  read_drive_choice(context, block, "actuators", !per_winch, base);
  const GearOptions gear = internal::read_gear_options(context, block);
  const bool neglect = block.has("neglect_inductance") &&
                       internal::read_bool(context, block.get("neglect_inductance", false),
                                           "actuators.neglect_inductance")
                           .value_or(false);
  std::vector<DriveChoice> choices(winches, base);
  if (per_winch) {
    const YAML::Node node = block.get("winches", false);
    if (!node.IsMap()) {
      context.error(node, "actuators.winches",
                    "expected a mapping from winch names to {motor, gearbox, gear_ratio, "
                    "drum_inertia} blocks");
      return;
    }
    if (!internal::check_named_map(context, node, "actuators.winches")) return;
    std::string known;
    for (const Winch& w : spec.winches) known += (known.empty() ? "" : ", ") + w.name;
    for (const auto& item : node) {
      const std::string name = item.first.Scalar();
      const std::string path = "actuators.winches." + name;
      const auto it = std::find_if(spec.winches.begin(), spec.winches.end(),
                                   [&](const Winch& w) { return w.name == name; });
      if (it == spec.winches.end()) {
        context.error(
            item.first, path,
            "the model has no winch '" + excerpt(name) + "' (its winches: " + known + ")");
        continue;
      }
      const MapReader w(context, item.second, path,
                        {"motor", "gearbox", "gear_ratio", "drum_inertia"});
      if (!w.valid()) continue;
      DriveChoice& choice = choices[static_cast<std::size_t>(it - spec.winches.begin())];
      // a winch that names its own gearbox takes no belt ratio from the shared block
      if (w.has("gearbox")) choice.ratio.reset();
      read_drive_choice(context, w, path, false, choice);
    }
    std::string missing;
    for (std::size_t i = 0; i < winches; ++i) {
      if (!choices[i].motor) missing += (missing.empty() ? "" : ", ") + spec.winches[i].name;
    }
    if (!missing.empty() && !block.has("motor")) {
      context.error(block.get("winches", false), "actuators.winches",
                    "winch(es) " + missing +
                        " have no motor: give actuators.motor for all, or a motor in each "
                        "winch's block");
    }
  }
  for (const DriveChoice& c : choices) {
    if (!c.motor) return;  // reported above
  }
  try {
    std::vector<DriveTrain> drives;
    for (std::size_t i = 0; i < winches; ++i) {
      DriveChoice& c = choices[i];
      if (neglect) c.motor->armature_inductance = 0.0;
      const double inertia = c.drum_inertia.value_or(spec.winches[i].drum_inertia);
      drives.push_back(make_drive_train(*c.motor, c.gearbox(), inertia, gear));
      scenario.actuator_sources.push_back(c.motor_label + "; " + c.gearbox_label());
    }
    assign(drives);
  } catch (const InvalidArgument& e) {
    context.error_at_path("actuators", e.what());
  }
}

void read_trajectory(ReadContext& context, const MapReader& root, const std::string& base_dir,
                     Scenario& scenario) {
  const YAML::Node node = root.get("trajectory", true);
  if (!node.IsDefined()) return;
  const std::string type = scalar_of(node, "type");
  const auto build = [&](auto&& make) {
    try {
      scenario.trajectory = make();
    } catch (const InvalidArgument& e) {
      context.error(node, "trajectory", e.what());
    }
  };
  if (type == "trapezoid_line") {
    const MapReader t(context, node, "trajectory",
                      {"type", "start", "end", "v_max", "accel_time", "duration"});
    const auto start = t.vec3("start", true), end = t.vec3("end", true);
    const auto v_max = t.number("v_max", true);
    const auto accel = t.number("accel_time", false), total = t.number("duration", false);
    if (accel.has_value() == total.has_value()) {
      context.error(node, "trajectory", "give exactly one of accel_time and duration");
      return;
    }
    if (start && end && v_max) {
      build([&] {
        return Trajectory::trapezoid_line(
            *start, *end, *v_max, TrapezoidTiming{accel.value_or(0.0), total.value_or(0.0)});
      });
    }
  } else if (type == "scurve_line") {
    const MapReader t(context, node, "trajectory",
                      {"type", "start", "end", "v_max", "a_max", "j_max"});
    const auto start = t.vec3("start", true), end = t.vec3("end", true);
    const auto v = t.number("v_max", true), a = t.number("a_max", true),
               j = t.number("j_max", true);
    if (start && end && v && a && j) {
      build([&] { return Trajectory::scurve_line(*start, *end, *v, *a, *j); });
    }
  } else if (type == "waypoints") {
    const MapReader t(
        context, node, "trajectory",
        {"type", "points", "profile", "v_max", "accel_time", "a_max", "j_max", "dwell_time"});
    std::vector<Vec3> points;
    const YAML::Node list = t.get("points", true);
    if (list.IsDefined() && !list.IsSequence()) {
      context.error(list, "trajectory.points", "expected a sequence of [x, y, z] points");
    } else if (list.IsDefined()) {
      for (std::size_t k = 0; k < list.size(); ++k) {
        if (const auto p = internal::read_vec3(context, list[k],
                                               "trajectory.points[" + std::to_string(k) + "]")) {
          points.push_back(*p);
        }
      }
    }
    const std::string profile = t.string("profile", false).value_or("trapezoid");
    const auto refuse = [&](std::initializer_list<const char*> keys) {
      for (const char* key : keys) {
        if (t.has(key)) {
          context.error(t.get(key, false), t.child_path(key),
                        "not used by profile '" + excerpt(profile) + "'");
        }
      }
    };
    if (profile == "trapezoid") refuse({"a_max", "j_max"});
    if (profile == "scurve") refuse({"accel_time"});
    const double dwell = t.number("dwell_time", false).value_or(0.0);
    const auto v = t.number("v_max", true);
    if (profile == "trapezoid") {
      const auto accel = t.number("accel_time", true);
      if (v && accel && context.ok()) {
        build([&] { return Trajectory::waypoints(points, TrapezoidLegs{*v, *accel}, dwell); });
      }
    } else if (profile == "scurve") {
      const auto a = t.number("a_max", true), j = t.number("j_max", true);
      if (v && a && j && context.ok()) {
        build([&] { return Trajectory::waypoints(points, SCurveLimits{*v, *a, *j}, dwell); });
      }
    } else {
      context.error(t.get("profile", false), "trajectory.profile",
                    "unknown profile '" + excerpt(profile) + "' (trapezoid, scurve)");
    }
  } else if (type == "csv") {
    const MapReader t(context, node, "trajectory", {"type", "file", "spline_end"});
    const auto file = t.string("file", true);
    const std::string end = t.string("spline_end", false).value_or("clamped");
    if (end != "clamped" && end != "natural") {
      context.error(t.get("spline_end", false), "trajectory.spline_end",
                    "unknown end condition '" + excerpt(end) + "' (clamped, natural)");
      return;
    }
    if (!file) return;
    try {
      const auto cols =
          read_csv_columns(resolve_path(base_dir, *file), {"t[s]", "x[m]", "y[m]", "z[m]"});
      std::vector<Vec3> points;
      for (std::size_t k = 0; k < cols[0].size(); ++k) {
        points.emplace_back(cols[1][k], cols[2][k], cols[3][k]);
      }
      build([&] {
        return Trajectory::sampled(
            cols[0], points, end == "natural" ? SplineEnd::kNatural : SplineEnd::kClampedAtRest);
      });
    } catch (const FileError& e) {
      for (const auto& d : e.diagnostics())
        context.error(t.get("file", true), "trajectory.file", d.str());
    }
  } else {
    context.error(node.IsMap() && node["type"].IsDefined() ? YAML::Node(node["type"]) : node,
                  "trajectory.type",
                  "unknown or missing trajectory type '" + excerpt(type) +
                      "' (trapezoid_line, scurve_line, waypoints, csv)");
  }
}

void read_disturbance(ReadContext& context, const MapReader& root, const std::string& base_dir,
                      Scenario& scenario) {
  if (!root.has("disturbance")) return;  // none
  const YAML::Node node = root.get("disturbance", false);
  const std::string type = scalar_of(node, "type");
  try {
    if (type == "none") {
      const MapReader d(context, node, "disturbance", {"type"});
    } else if (type == "constant") {
      const MapReader d(context, node, "disturbance", {"type", "force"});
      if (const auto f = d.vec3("force", true)) scenario.disturbance = Disturbance::constant(*f);
    } else if (type == "sinusoid") {
      const MapReader d(context, node, "disturbance",
                        {"type", "amplitude", "frequency", "phase", "offset"});
      const auto a = d.vec3("amplitude", true), f = d.vec3("frequency", true);
      const Vec3 phase = d.vec3("phase", false).value_or(Vec3::Zero());
      const Vec3 offset = d.vec3("offset", false).value_or(Vec3::Zero());
      if (a && f) scenario.disturbance = Disturbance::sinusoid(*a, *f, phase, offset);
    } else if (type == "csv") {
      const MapReader d(context, node, "disturbance", {"type", "file"});
      if (const auto file = d.string("file", true)) {
        try {
          const auto cols =
              read_csv_columns(resolve_path(base_dir, *file), {"t[s]", "Fx[N]", "Fy[N]", "Fz[N]"});
          std::vector<Vec3> forces;
          for (std::size_t k = 0; k < cols[0].size(); ++k) {
            forces.emplace_back(cols[1][k], cols[2][k], cols[3][k]);
          }
          scenario.disturbance = Disturbance::sampled(cols[0], forces);
        } catch (const FileError& e) {
          for (const auto& diag : e.diagnostics()) {
            context.error(d.get("file", true), "disturbance.file", diag.str());
          }
        }
      }
    } else {
      context.error(node.IsMap() && node["type"].IsDefined() ? YAML::Node(node["type"]) : node,
                    "disturbance.type",
                    "unknown or missing disturbance type '" + excerpt(type) +
                        "' (none, constant, sinusoid, csv)");
    }
  } catch (const InvalidArgument& e) {
    context.error(node, "disturbance", e.what());
  }
}

// A model that gives no pretension gets the loop tension a rigger would set for this task: the
// middle of the constant values that keep the whole reference taut (exact map, as the check
// before a run). One loop only (for more, the per-loop intervals are slices, not the feasible
// set) and a bounded scan; otherwise the model's own default stays.
void choose_pretension(Scenario& scenario) {
  const RobotModel& model = *scenario.model;
  scenario.pretension_source = model.num_loops() == 0 ? "no internal loop"
                               : model.spec().pretension.empty()
                                   ? "model default: the largest least-run-tension margin "
                                     "at the reference position"
                                   : "model file";
  if (model.num_loops() != 1 || !model.spec().pretension.empty()) return;
  const SimulationSettings& s = scenario.settings;
  const double period = s.controller.period > 0 ? s.controller.period : s.output_period;
  constexpr double kMaxChecks = 2e5;
  if (!(s.duration / period <= kMaxChecks)) return;
  const PretensionRange range =
      reference_pretension_range(model, scenario.drives, MomentMapping::kExact, scenario.trajectory,
                                 scenario.disturbance, period, s.duration);
  const double lo = range.lower(0), hi = range.upper(0);
  if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi)) return;
  ModelSpec spec = model.spec();
  spec.pretension = {0.5 * (lo + hi)};
  scenario.model.emplace(std::move(spec));
  scenario.pretension_source = fmt::format(
      "scenario default: the middle of [{:.6g}, {:.6g}] N, the constant loop tensions that keep "
      "this reference taut",
      lo, hi);
}

// How long the reference moves: the trajectory's duration, or the tracked object's.
double reference_duration(const Scenario& scenario) {
  if (scenario.tracking) {
    return scenario.tracking->track.end_time() - scenario.tracking->track.start_time();
  }
  return scenario.trajectory.duration();
}

// `duration`: a number of seconds, or `auto` for the trajectory's end plus kAutoSettleTime. A
// number that stops before the trajectory's end is kept, with a warning.
void read_duration(ReadContext& context, const MapReader& root, Scenario& scenario) {
  SimulationSettings& s = scenario.settings;
  const YAML::Node node = root.get("duration", true);
  if (!node.IsDefined()) return;
  if (node.IsScalar() && node.Tag() != "!" && node.Scalar() == "auto") {  // unquoted only
    scenario.duration_auto = true;
    s.duration = reference_duration(scenario) + kAutoSettleTime;
    return;
  }
  s.duration = internal::read_number(context, node, "duration").value_or(0.0);
  const double end = reference_duration(scenario);  // counted from the trajectory's start
  if (s.duration > 0 && s.duration < end * (1 - 1e-12)) {
    scenario.warnings.push_back(
        Diagnostic{context.file(), node.Mark().line + 1, node.Mark().column + 1, "duration",
                   fmt::format("warning: the run ends {:.6g} s after the trajectory's start, "
                               "before its end ({:.6g} s): the reference is not finished "
                               "(summary.json reference.finished: false); `duration: auto` runs "
                               "to the end plus {} s to settle",
                               s.duration, end, kAutoSettleTime)}
            .str());
  }
}

void read_settings(ReadContext& context, const MapReader& root, Scenario& scenario) {
  SimulationSettings& s = scenario.settings;
  if (const auto mode = root.string("moment_mapping", false)) {
    if (const auto mapping = moment_mapping_from_string(*mode)) {
      s.mapping = *mapping;
    } else {
      context.error(root.get("moment_mapping", false), "moment_mapping",
                    "unknown mode '" + excerpt(*mode) + "' (exact, seed_adapted)");
    }
  } else if (scenario.model) {
    s.mapping = scenario.model->spec().mapping;
  }
  const MapReader c(context, root.get("controller", true), "controller",
                    {"kp", "kv", "feedforward", "period", "law", "pose_kp", "pose_kv"});
  if (c.valid()) {
    const std::string law = c.string("law", false).value_or("winch_pd");
    if (law != "winch_pd" && law != "computed_torque") {
      context.error(c.get("law", false), "controller.law",
                    "unknown control law '" + excerpt(law) + "' (winch_pd, computed_torque)");
    }
    if (!scenario.robot) {
      for (const char* key : {"law", "pose_kp", "pose_kv"}) {
        if (c.has(key)) {
          context.error(c.get(key, false), c.child_path(key),
                        "for models run as the general cable robot (a rigid body); the 3-DOF "
                        "core runs the seed's winch PD law");
        }
      }
    }
    if (scenario.robot && law == "computed_torque") {
      RobotControllerSettings& rc = scenario.robot_settings.controller;
      rc.law = RobotControlLaw::kComputedTorque;
      for (const char* key : {"kp", "kv", "feedforward"}) {
        if (c.has(key)) {
          context.error(c.get(key, false), c.child_path(key),
                        "not used by computed_torque (its gains are pose_kp and pose_kv, its "
                        "feedforward the inverse dynamics)");
        }
      }
      // a missing gain is reported as missing, not also as out of range
      const auto kp = c.number("pose_kp", true), kv = c.number("pose_kv", true);
      rc.pose_kp = kp.value_or(0.0);
      rc.pose_kv = kv.value_or(0.0);
      if (kp && !(*kp > 0)) {
        context.error(c.get("pose_kp", true), "controller.pose_kp", "must be > 0 1/s^2");
      }
      if (kv && !(*kv >= 0)) {
        context.error(c.get("pose_kv", true), "controller.pose_kv", "must be >= 0 1/s");
      }
    } else if (scenario.robot) {
      for (const char* key : {"pose_kp", "pose_kv"}) {
        if (c.has(key)) {
          context.error(c.get(key, false), c.child_path(key),
                        "only with law: computed_torque (the winch PD law takes kp and kv)");
        }
      }
      const int n = scenario.robot->num_winches();
      scenario.robot_settings.controller.kp = read_gains(context, c, "kp", n);
      scenario.robot_settings.controller.kv = read_gains(context, c, "kv", n);
    } else {
      s.controller.kp = read_gain(context, c, "kp").value_or(Vec3::Zero());
      s.controller.kv = read_gain(context, c, "kv").value_or(Vec3::Zero());
    }
    if (c.has("feedforward")) {
      s.controller.feedforward =
          internal::read_bool(context, c.get("feedforward", false), "controller.feedforward")
              .value_or(false);
    }
    s.controller.period = c.number("period", true).value_or(0.0);
  }
  const MapReader g(context, root.get("integrator", true), "integrator",
                    {"method", "step", "rel_tol", "abs_tol"});
  if (g.valid()) {
    const std::string method = g.string("method", true).value_or("rk4");
    if (method == "rk4") {
      s.integrator.kind = IntegratorKind::kRk4;
    } else if (method == "dopri5") {
      s.integrator.kind = IntegratorKind::kDopri5;
    } else {
      context.error(g.get("method", true), "integrator.method",
                    "unknown method '" + excerpt(method) + "' (rk4, dopri5)");
    }
    s.integrator.step = g.number("step", true).value_or(0.0);
    s.integrator.rel_tol = g.number("rel_tol", false).value_or(s.integrator.rel_tol);
    s.integrator.abs_tol = g.number("abs_tol", false).value_or(s.integrator.abs_tol);
  }
  read_duration(context, root, scenario);
  if (root.has("output")) {
    const MapReader o(context, root.get("output", false), "output", {"period"});
    s.output_period = o.number("period", false).value_or(s.output_period);
  }
  if (const auto p = root.vec3("initial_position", false)) {
    s.initial_position = *p;
    s.initial_state = InitialState::kRestAtReference;  // at rest there, unless told otherwise
  }
  if (const auto text = root.string("initial_state", false)) {
    if (const auto state = initial_state_from_string(*text)) {
      if (*state == InitialState::kEquilibrium && s.initial_position) {
        context.error(root.get("initial_state", false), "initial_state",
                      "equilibrium finds the start position itself: drop initial_position, or "
                      "use rest_at_reference to start at rest there");
      } else {
        s.initial_state = *state;
      }
    } else {
      context.error(
          root.get("initial_state", false), "initial_state",
          "unknown initial state '" + excerpt(*text) + "' (equilibrium, rest_at_reference)");
    }
  }
}

}  // namespace

void choose_reference_pretension(Scenario& scenario) { choose_pretension(scenario); }

namespace {

Scenario parse_scenario_with(std::string_view text, const std::string& file_name,
                             const std::string& base_dir, const ModelText* model) {
  ReadContext context(file_name);
  const auto document = internal::parse_document(context, text);
  context.throw_if_errors();
  internal::check_file_kind(context, *document, internal::FileKind::kScenario);
  context.throw_if_errors();
  const MapReader root(context, *document, "",
                       {"schema_version", "name", "description", "model", "moment_mapping",
                        "actuators", "trajectory", "disturbance", "controller", "integrator",
                        "duration", "output", "initial_state", "initial_position",
                        "compare_constant_drums", "tracking", "ambient_temperature"});
  context.throw_if_errors();
  internal::check_schema_version(context, root, kScenarioSchemaVersion);
  Scenario scenario;
  scenario.file = file_name;
  scenario.text = std::string(text);
  scenario.name = root.string("name", true).value_or("");
  if (root.has("name") && scenario.name.empty()) {
    context.error(root.get("name", true), "name", "must not be empty");
  }
  scenario.description = root.string("description", false).value_or("");
  read_model(context, root, base_dir, model, scenario);
  read_actuators(context, root, scenario);
  if (root.has("tracking")) {
    internal::read_tracking(context, root, base_dir, scenario);  // the reference is made online
  } else {
    read_trajectory(context, root, base_dir, scenario);
  }
  read_disturbance(context, root, base_dir, scenario);
  read_settings(context, root, scenario);
  if (const auto ambient = root.number("ambient_temperature", false)) {
    // around the motors and their windings' start temperature (WindingTrace) [degC]
    if (!(*ambient > -273.15) || *ambient > 1000.0) {
      context.error(root.get("ambient_temperature", false), "ambient_temperature",
                    fmt::format("must be above -273.15 and at most 1000 degC, got {}", *ambient));
    } else {
      scenario.settings.ambient_temperature = *ambient;
    }
  }
  internal::finish_tracking(context, scenario);
  if (root.has("compare_constant_drums")) {
    scenario.compare_constant_drums =
        internal::read_bool(context, root.get("compare_constant_drums", false),
                            "compare_constant_drums")
            .value_or(false);
    if (scenario.compare_constant_drums && scenario.model && scenario.model->drum_count() == 0) {
      context.error(root.get("compare_constant_drums", false), "compare_constant_drums",
                    "the model '" + scenario.model->name() +
                        "' has only constant drums: there is nothing to compare");
    }
  }
  context.throw_if_errors();

  // Settings the simulator would refuse, reported against the file.
  if (scenario.robot) {
    RobotSimulationSettings& r = scenario.robot_settings;
    const SimulationSettings& s = scenario.settings;
    r.controller.feedforward = s.controller.feedforward;
    r.controller.period = s.controller.period;
    r.integrator = s.integrator;
    r.duration = s.duration;
    r.output_period = s.output_period;
    r.blow_up_limit = s.blow_up_limit;
    r.ambient_temperature = s.ambient_temperature;
    if (s.initial_position) {
      context.error_at_path("initial_position",
                            "not taken by a rigid-body robot's run (it starts at rest at the "
                            "reference's start)");
    }
  }
  if (scenario.model || scenario.robot) {
    const SimulationSettings& s = scenario.settings;
    if (!(s.duration > 0)) {
      context.error_at_path("duration", fmt::format("must be > 0 s, got {}", s.duration));
    }
    const Eigen::VectorXd kp = scenario.robot
                                   ? Eigen::VectorXd(scenario.robot_settings.controller.kp)
                                   : Eigen::VectorXd(s.controller.kp);
    const Eigen::VectorXd kv = scenario.robot
                                   ? Eigen::VectorXd(scenario.robot_settings.controller.kv)
                                   : Eigen::VectorXd(s.controller.kv);
    for (Eigen::Index i = 0; i < kp.size(); ++i) {
      if (!(kp(i) > 0)) {
        context.error_at_path("controller.kp",
                              fmt::format("must be > 0 V/rad for every winch (winch {} has {}): a "
                                          "zero gain leaves its motor uncontrolled",
                                          i + 1, kp(i)));
        break;
      }
    }
    if ((kv.array() < 0).any()) {
      context.error_at_path("controller.kv", "must be >= 0 V s/rad");
    }
    if (!(s.controller.period >= 0)) {
      context.error_at_path("controller.period", "must be >= 0 s (0 = continuous control)");
    }
    if (!(s.integrator.step > 0)) context.error_at_path("integrator.step", "must be > 0 s");
    if (!(s.output_period > 0)) context.error_at_path("output.period", "must be > 0 s");
    // tolerances a double cannot reach would shrink the dopri5 step to nothing
    if (!(s.integrator.rel_tol >= kMinRelTol)) {
      context.error_at_path(
          "integrator.rel_tol",
          fmt::format("must be >= {:g}, got {:g}: double precision (2.2e-16) cannot meet a "
                      "smaller relative tolerance",
                      kMinRelTol, s.integrator.rel_tol));
    }
    if (!(s.integrator.abs_tol >= kMinAbsTol)) {
      context.error_at_path(
          "integrator.abs_tol",
          fmt::format("must be >= {:g}, got {:g}: double precision (2.2e-16) cannot meet a "
                      "smaller absolute tolerance on states of order 1",
                      kMinAbsTol, s.integrator.abs_tol));
    }
    context.throw_if_errors();
    if (s.controller.period > 0 && s.integrator.step > s.controller.period * (1 + 1e-12)) {
      context.error_at_path("integrator.step",
                            fmt::format("integrator step must not exceed the control period ({} s)",
                                        s.controller.period));
    }
    if (s.controller.period > 0) {
      const double ratio = s.output_period / s.controller.period;
      if (!(std::abs(ratio - std::round(ratio)) < 1e-9 && ratio >= 1)) {
        context.error_at_path("output.period",
                              fmt::format("output period must be a whole multiple of the control "
                                          "period ({} s)",
                                          s.controller.period));
      }
    }
    context.throw_if_errors();
    try {
      // the remaining cross-field rules of the 3-DOF core (simulate_robot checks its own)
      if (scenario.model) validate_simulation_settings(*scenario.model, scenario.drives, s);
    } catch (const InvalidArgument& e) {
      context.error_at_path("", e.what());
    }
  }
  context.throw_if_errors();
  if (scenario.model) choose_pretension(scenario);
  return scenario;
}

}  // namespace

Scenario parse_scenario(std::string_view text, const std::string& file_name,
                        const std::string& base_dir) {
  return parse_scenario_with(text, file_name, base_dir, nullptr);
}

Scenario parse_scenario(std::string_view text, const std::string& file_name,
                        const std::string& base_dir, const ModelText& model) {
  return parse_scenario_with(text, file_name, base_dir, &model);
}

Scenario load_scenario(const std::string& name_or_path) {
  if (const std::string_view text = builtin_scenario_text(name_or_path); !text.empty()) {
    return parse_scenario(text, "builtin:" + name_or_path, "");
  }
  const std::string text = read_text_file(name_or_path);
  return parse_scenario(text, name_or_path,
                        std::filesystem::path(name_or_path).parent_path().string());
}

std::vector<std::string> builtin_scenario_names() { return internal::embedded_names(kScenarios); }

std::string_view builtin_scenario_text(std::string_view name) {
  return internal::embedded_text(kScenarios, name);
}

std::string text_hash(std::string_view text) {
  std::uint64_t h = 14695981039346656037ULL;  // FNV-1a 64-bit offset basis
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return fmt::format("{:016x}", h);
}

std::vector<std::vector<double>> read_csv_columns(const std::string& path,
                                                  const std::vector<std::string>& columns) {
  // as the YAML reader, accept the byte-order mark Excel writes
  std::istringstream in(std::string(strip_bom(read_text_file(path))));
  std::string line;
  if (!std::getline(in, line)) throw FileError({{path, 1, 1, "(root)", "empty CSV file"}});
  std::vector<std::string> header;
  {
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) {
      while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
      while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
      header.push_back(cell);
    }
  }
  std::vector<std::size_t> index;
  for (const auto& name : columns) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) {
      throw FileError({{path, 1, 1, "(header)", "missing column '" + name + "'"}});
    }
    index.push_back(static_cast<std::size_t>(it - header.begin()));
  }
  std::vector<std::vector<double>> out(columns.size());
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line == "\r") continue;
    std::vector<std::string> cells;
    std::istringstream row(line);
    std::string cell;
    while (std::getline(row, cell, ',')) cells.push_back(cell);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const std::size_t k = index[c];
      double value = 0.0;
      std::size_t used = 0;
      bool ok = k < cells.size();
      if (ok) {
        try {
          value = std::stod(cells[k], &used);
        } catch (const std::exception&) {
          ok = false;
        }
      }
      // the whole cell must be the number (trailing blanks or CR allowed)
      if (ok && cells[k].find_first_not_of(" \t\r", used) != std::string::npos) ok = false;
      if (!ok || !std::isfinite(value)) {
        throw FileError({{path, line_number, static_cast<int>(k) + 1, columns[c],
                          "expected a finite number, got '" +
                              (k < cells.size() ? excerpt(cells[k]) : "") + "'"}});
      }
      out[c].push_back(value);
    }
  }
  return out;
}

}  // namespace cdpr::io
