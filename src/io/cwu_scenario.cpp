// CWU scenario files: YAML -> CwuScenario; results -> timeseries.csv + summary.json.
#include "cdpr/io/cwu_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "cdpr/error.hpp"
#include "cdpr/io/catalogue.hpp"
#include "strict_yaml.hpp"

namespace cdpr::internal {
extern const std::pair<std::string_view, std::string_view> kBuiltinCwuScenarios[];
extern const int kBuiltinCwuScenariosCount;
}  // namespace cdpr::internal

namespace cdpr::io {
namespace {

using internal::MapReader;
using internal::ReadContext;
using Json = nlohmann::ordered_json;

std::string scalar_of(const YAML::Node& map, const char* key) {
  if (!map.IsMap()) return "";
  const YAML::Node value = map[key];
  return value.IsDefined() && value.IsScalar() ? value.Scalar() : "";
}

// A number that must be > 0 (or >= 0); the error sits at the key.
double positive(ReadContext& context, const MapReader& map, const char* key, bool required,
                double fallback, bool allow_zero = false) {
  const auto v = map.number(key, required);
  if (!v) return fallback;
  if (allow_zero ? *v < 0.0 : !(*v > 0.0)) {
    context.error(map.get(key, false), map.child_path(key),
                  fmt::format("must be {} 0, got {}", allow_zero ? ">=" : ">", *v));
    return fallback;
  }
  return *v;
}

int integer_or(const MapReader& map, const char* key, bool required, int fallback) {
  return map.integer(key, required).value_or(fallback);
}

std::optional<WinchGeometry> read_winch(ReadContext& context, const MapReader& root) {
  const YAML::Node node = root.get("winch", true);
  if (!node.IsDefined()) return std::nullopt;
  const std::string type = scalar_of(node, "type");
  std::optional<WinchGeometry::Spec> spec;
  // each list lives for the MapReader constructor call only (it checks the keys there)
  const auto make_reader = [&]() -> MapReader {
    if (type == "two_cylinder") {
      return MapReader(context, node, "winch",
                       {"type", "pulley", "small_radius", "large_radius", "rope_diameter", "layers",
                        "initial_layer", "initial_phase"});
    }
    if (type == "standard") {
      return MapReader(context, node, "winch",
                       {"type", "pulley", "core_radius", "rope_diameter", "layers", "initial_layer",
                        "jump_angle"});
    }
    if (type == "spiral") {
      return MapReader(
          context, node, "winch",
          {"type", "pulley", "core_radius", "rope_diameter", "turns", "initial_angle"});
    }
    if (type == "multi_row") {
      return MapReader(
          context, node, "winch",
          {"type", "pulley", "core_radius", "rope_diameter", "drum_width", "flange_height",
           "layers", "initial_angle", "section_cc_angle", "riser_angle"});
    }
    return MapReader(context, node, "winch", {"type", "pulley", "radius"});
  };
  const bool known = type == "two_cylinder" || type == "standard" || type == "spiral" ||
                     type == "multi_row" || type == "constant";
  if (!known) {
    // no field checks without a type: only the type is reported
    const MapReader w(
        context, node, "winch",
        {"type", "pulley", "radius", "small_radius", "large_radius", "core_radius", "rope_diameter",
         "layers", "initial_layer", "initial_phase", "jump_angle", "turns", "initial_angle",
         "drum_width", "flange_height", "section_cc_angle", "riser_angle"});
    if (!w.valid()) return std::nullopt;
    if (!w.has("type")) {
      (void)w.get("type", true);
    } else {
      context.error(w.get("type", true), "winch.type",
                    "unknown winch type '" + type +
                        "' (two_cylinder, standard, spiral, multi_row, constant)");
    }
    return std::nullopt;
  }
  const MapReader w = make_reader();
  if (!w.valid()) return std::nullopt;
  if (type == "two_cylinder") {
    TwoCylinderWinch s;
    s.small_radius = positive(context, w, "small_radius", true, 0.0);
    s.large_radius = positive(context, w, "large_radius", true, 0.0);
    s.rope_diameter = positive(context, w, "rope_diameter", true, 0.0);
    s.layers = integer_or(w, "layers", true, 1);
    s.initial_layer = integer_or(w, "initial_layer", false, 0);
    s.initial_phase = w.number("initial_phase", false).value_or(0.0);
    if (s.small_radius > 0 && s.large_radius > 0 && !(s.large_radius > s.small_radius)) {
      context.error(w.get("large_radius", true), "winch.large_radius",
                    fmt::format("R~_i0 = {} m must be > R_i0 = small_radius = {} m", s.large_radius,
                                s.small_radius));
    }
    spec = s;
  } else if (type == "standard") {
    StandardDrum s;
    s.core_radius = positive(context, w, "core_radius", true, 0.0);
    s.rope_diameter = positive(context, w, "rope_diameter", true, 0.0);
    s.layers = integer_or(w, "layers", true, 1);
    s.initial_layer = integer_or(w, "initial_layer", false, 0);
    s.jump_angle = w.number("jump_angle", false).value_or(s.jump_angle);
    spec = s;
  } else if (type == "spiral") {
    SpiralWinch s;
    s.core_radius = positive(context, w, "core_radius", true, 0.0);
    s.rope_diameter = positive(context, w, "rope_diameter", true, 0.0);
    s.turns = positive(context, w, "turns", true, 0.0);
    s.initial_angle = w.number("initial_angle", false).value_or(0.0);
    spec = s;
  } else if (type == "multi_row") {
    MultiRowWinch s;
    s.core_radius = positive(context, w, "core_radius", true, 0.0);
    s.rope_diameter = positive(context, w, "rope_diameter", true, 0.0);
    s.drum_width = positive(context, w, "drum_width", true, 0.0);
    s.flange_height = positive(context, w, "flange_height", true, 0.0);
    s.layers = integer_or(w, "layers", true, 1);
    s.initial_angle = w.number("initial_angle", false).value_or(0.0);
    s.section_cc_angle = w.number("section_cc_angle", false).value_or(0.0);
    s.riser_angle = w.number("riser_angle", false).value_or(s.riser_angle);
    spec = s;
  } else {
    ConstantDrum s;
    s.radius = positive(context, w, "radius", true, 0.0);
    spec = s;
  }
  PulleyPosition pulley;
  const MapReader p(context, w.get("pulley", true), "winch.pulley", {"a", "b", "branch"});
  if (p.valid()) {
    pulley.a = p.number("a", true).value_or(0.0);
    pulley.b = p.number("b", true).value_or(0.0);
    if (const auto branch = p.string("branch", false)) {
      if (*branch == "plus") {
        pulley.branch = TangentBranch::kPlus;
      } else if (*branch == "minus") {
        pulley.branch = TangentBranch::kMinus;
      } else {
        context.error(p.get("branch", false), "winch.pulley.branch",
                      "unknown branch '" + *branch + "' (plus, minus)");
      }
    }
  }
  if (!context.ok()) return std::nullopt;
  try {
    return WinchGeometry(*spec, pulley);
  } catch (const InvalidArgument& e) {
    context.error_at_path("winch", e.what());
  }
  return std::nullopt;
}

void read_trajectory(ReadContext& context, const MapReader& root, CwuScenario& scenario) {
  const YAML::Node node = root.get("trajectory", true);
  if (!node.IsDefined()) return;
  const MapReader t(context, node, "trajectory",
                    {"type", "start_y", "end_y", "v_max", "duration", "accel_time"});
  if (!t.valid()) return;
  const auto type = t.string("type", true);
  if (type && *type != "trapezoid_line") {
    context.error(t.get("type", true), "trajectory.type",
                  "unknown trajectory type '" + *type + "' (trapezoid_line)");
    return;
  }
  const auto start = t.number("start_y", true), end = t.number("end_y", true);
  const auto v_max = t.number("v_max", true);
  const auto accel = t.number("accel_time", false), total = t.number("duration", false);
  if (accel.has_value() == total.has_value()) {
    context.error(node, "trajectory", "give exactly one of accel_time and duration");
    return;
  }
  if (!(start && end && v_max)) return;
  try {
    scenario.trajectory =
        Trajectory::trapezoid_line(Vec3(0.0, *start, 0.0), Vec3(0.0, *end, 0.0), *v_max,
                                   TrapezoidTiming{accel.value_or(0.0), total.value_or(0.0)});
  } catch (const InvalidArgument& e) {
    context.error(node, "trajectory", e.what());
  }
}

void read_actuator(ReadContext& context, const MapReader& root, CwuScenario& scenario) {
  const MapReader block(context, root.get("actuator", true), "actuator",
                        {"motor", "gearbox", "gear_ratio", "drum_inertia", "neglect_inductance"});
  if (!block.valid()) return;
  std::string motor_label;
  std::optional<Motor> motor = internal::read_motor_reference(context, block.get("motor", true),
                                                              "actuator.motor", motor_label);
  std::string gearbox_label = "no gearbox (ratio 1)";
  Gearbox gearbox = internal::read_gearbox_reference(context, block.get("gearbox", false),
                                                     "actuator.gearbox", gearbox_label)
                        .value_or(Gearbox{});
  if (const auto ratio = block.number("gear_ratio", false)) {
    gearbox.ratio = *ratio;
    gearbox_label += fmt::format(", total ratio set to {}", *ratio);
  }
  const double drum_inertia = positive(context, block, "drum_inertia", false, 0.0, true);
  const bool neglect = block.has("neglect_inductance") &&
                       internal::read_bool(context, block.get("neglect_inductance", false),
                                           "actuator.neglect_inductance")
                           .value_or(false);
  if (!motor || !context.ok()) return;
  if (neglect) motor->armature_inductance = 0.0;
  try {
    scenario.drive = make_drive_train(*motor, gearbox, drum_inertia);
    if (!(scenario.drive.voltage_max > 0.0)) {
      context.error_at_path("actuator.motor", "motor voltage_max must be > 0 V");
    }
    scenario.actuator_source = motor_label + "; " + gearbox_label;
  } catch (const InvalidArgument& e) {
    context.error_at_path("actuator", e.what());
  }
}

void read_settings(ReadContext& context, const MapReader& root, CwuScenario& scenario) {
  CwuDynamicsSettings& s = scenario.settings;
  if (const auto form = root.string("form", false)) {
    if (const auto f = parse_cwu_form(*form)) {
      s.form = *f;
    } else {
      context.error(root.get("form", false), "form",
                    "unknown form '" + *form + "' (physical, seed_literal, moment_arm)");
    }
  }
  const MapReader load(context, root.get("load", true), "load", {"mass"});
  if (load.valid()) {
    if (const auto m = load.number("mass", true)) {
      if (!(*m > 0.0)) {
        context.error(load.get("mass", true), "load.mass",
                      fmt::format("must be > 0 kg, got {}", *m));
      }
      s.load_mass = *m;
    }
  }
  const MapReader c(context, root.get("controller", true), "controller",
                    {"kp", "kv", "feedforward", "period"});
  if (c.valid()) {
    if (const auto kp = c.number("kp", true)) {
      if (!(*kp > 0.0)) {
        context.error(c.get("kp", true), "controller.kp",
                      fmt::format("must be > 0 V/rad, got {}: a zero gain leaves the motor "
                                  "uncontrolled",
                                  *kp));
      }
      s.controller.kp = *kp;
    }
    s.controller.kv = positive(context, c, "kv", true, 0.0, true);
    if (c.has("feedforward")) {
      s.controller.feedforward =
          internal::read_bool(context, c.get("feedforward", false), "controller.feedforward")
              .value_or(false);
    }
    s.controller.period = positive(context, c, "period", true, 0.0, true);
  }
  const MapReader g(context, root.get("integrator", true), "integrator", {"step"});
  if (g.valid()) s.step = positive(context, g, "step", true, s.step);
  s.duration = positive(context, root, "duration", true, 0.0);
  s.output_period = 0.01;
  if (root.has("output")) {
    const MapReader o(context, root.get("output", false), "output", {"period"});
    if (o.valid()) s.output_period = positive(context, o, "period", false, s.output_period);
  }
  if (!context.ok()) return;
  if (s.controller.period > 0.0 && s.step > s.controller.period * (1 + 1e-12)) {
    context.error_at_path(
        "integrator.step",
        fmt::format("must not exceed the control period ({} s)", s.controller.period));
  }
}

Json phases_json(const std::vector<CwuPhase>& phases) {
  Json out = Json::array();
  for (const CwuPhase& p : phases) {
    out.push_back({{"kind", to_string(p.phase.kind)},
                   {"layer", p.phase.layer},
                   {"t_start", p.t_start},
                   {"t_end", p.t_end},
                   {"theta_start", p.theta_start},
                   {"theta_end", p.theta_end}});
  }
  return out;
}

Json finite_or_null(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

double percent(double ours, double theirs) { return 100.0 * (ours / theirs - 1.0); }

}  // namespace

CwuScenario parse_cwu_scenario(std::string_view text, const std::string& file_name) {
  ReadContext context(file_name);
  const auto document = internal::parse_document(context, text);
  context.throw_if_errors();
  const MapReader root(context, *document, "",
                       {"schema_version", "name", "description", "winch", "load", "trajectory",
                        "form", "actuator", "controller", "integrator", "duration", "output"});
  context.throw_if_errors();
  internal::check_schema_version(context, root, kCwuScenarioSchemaVersion);
  CwuScenario scenario;
  scenario.file = file_name;
  scenario.text = std::string(text);
  scenario.name = root.string("name", true).value_or("");
  if (root.has("name") && scenario.name.empty()) {
    context.error(root.get("name", true), "name", "must not be empty");
  }
  scenario.description = root.string("description", false).value_or("");
  scenario.geometry = read_winch(context, root);
  read_trajectory(context, root, scenario);
  read_actuator(context, root, scenario);
  read_settings(context, root, scenario);
  context.throw_if_errors();
  return scenario;
}

CwuScenario load_cwu_scenario(const std::string& name_or_path) {
  for (int i = 0; i < cdpr::internal::kBuiltinCwuScenariosCount; ++i) {
    if (cdpr::internal::kBuiltinCwuScenarios[i].first == name_or_path) {
      return parse_cwu_scenario(cdpr::internal::kBuiltinCwuScenarios[i].second,
                                "builtin:" + name_or_path);
    }
  }
  return parse_cwu_scenario(read_text_file(name_or_path), name_or_path);
}

std::vector<std::string> builtin_cwu_scenario_names() {
  std::vector<std::string> names;
  for (int i = 0; i < cdpr::internal::kBuiltinCwuScenariosCount; ++i) {
    names.emplace_back(cdpr::internal::kBuiltinCwuScenarios[i].first);
  }
  return names;
}

std::string_view builtin_cwu_scenario_text(std::string_view name) {
  for (int i = 0; i < cdpr::internal::kBuiltinCwuScenariosCount; ++i) {
    if (cdpr::internal::kBuiltinCwuScenarios[i].first == name) {
      return cdpr::internal::kBuiltinCwuScenarios[i].second;
    }
  }
  return {};
}

CwuDynamicsResult run_cwu_scenario(const CwuScenario& scenario, std::optional<CwuForm> form) {
  if (!scenario.geometry) throw InvalidArgument("run_cwu_scenario: scenario has no winch");
  CwuDynamicsSettings settings = scenario.settings;
  if (form) settings.form = *form;
  return simulate_cwu(*scenario.geometry, scenario.drive, scenario.trajectory, settings);
}

nlohmann::ordered_json cwu_summary_json(const CwuScenario& scenario,
                                        const CwuDynamicsResult& result) {
  const CwuDynamicsSummary& r = result.summary;
  const CwuSummary& k = result.reference.summary;
  Json out;
  out["scenario"] = scenario.name;
  out["file"] = scenario.file;
  out["form"] = to_string(result.form);
  out["status"] = to_string(result.status);
  if (!result.message.empty()) out["message"] = result.message;
  out["winch_type"] = scenario.geometry ? to_string(scenario.geometry->type()) : "";
  // required top-level keys: the simulated response
  out["theta_total"] = r.theta_total;
  out["theta_dot_max"] = r.theta_dot_max;
  out["phases"] = phases_json(r.phases);
  out["R_initial"] = r.radius_initial;
  out["R_final"] = r.radius_final;
  out["torque_max"] = r.torque_max;
  out["voltage_max"] = r.voltage_max;
  out["current_max"] = r.current_max;
  out["load_error_max"] = r.load_error_max;
  out["theta_error_max"] = r.theta_error_max;
  out["units"] = {{"theta_total", "rad"},  {"theta_dot_max", "rad/s"}, {"R", "m"},
                  {"torque_max", "N m"},   {"voltage_max", "V"},       {"current_max", "A"},
                  {"load_error_max", "m"}, {"theta_error_max", "rad"}, {"t", "s"},
                  {"energy", "J"}};
  out["events"] = {{"voltage_saturation", r.saturated_periods},
                   {"slack_rope", r.slack_steps},
                   {"out_of_range", r.out_of_range},
                   {"jumps", r.jumps}};
  out["energy"] = {{"input_J", r.energy_input},
                   {"dissipated_J", r.energy_dissipated},
                   {"jump_J", r.jump_energy},
                   {"residual_max_J", r.energy_residual_max}};
  out["steps"] = r.steps;
  out["wall_time_s"] = r.wall_time_s;
  out["reference"] = {{"source", "reference kinematics (CWUSOFT subroutine 1)"},
                      {"status", to_string(result.reference.status)},
                      {"theta_total", k.theta_total},
                      {"theta_dot_max", k.theta_dot_max},
                      {"t_theta_dot_max", k.t_theta_dot_max},
                      {"phases", phases_json(k.phases)},
                      {"R_initial", k.radius_initial},
                      {"R_final", k.radius_final},
                      {"torque_max", k.torque_max}};
  out["response"] = {{"source", "simulated closed loop (CWUSOFT subroutines 2, 3)"},
                     {"theta_total", r.theta_total},
                     {"theta_dot_max", r.theta_dot_max},
                     {"phases", phases_json(r.phases)},
                     {"R_initial", r.radius_initial},
                     {"R_final", r.radius_final},
                     {"torque_max", r.torque_max},
                     {"voltage_max", r.voltage_max}};
  out["actuator"] = {{"source", scenario.actuator_source},
                     {"torque_constant", scenario.drive.torque_constant},
                     {"back_emf", scenario.drive.back_emf},
                     {"resistance", scenario.drive.resistance},
                     {"inductance", scenario.drive.inductance},
                     {"inertia", scenario.drive.inertia},
                     {"damping", scenario.drive.damping},
                     {"voltage_max", scenario.drive.voltage_max},
                     {"efficiency", scenario.drive.efficiency}};
  if (scenario.name == "seed-two-cylinder" && scenario.geometry &&
      scenario.geometry->type() == WinchType::kTwoCylinder) {
    using Seed = CwusoftSeedFigures;
    const auto first_of = [](const std::vector<CwuPhase>& phases, PhaseKind kind) {
      for (const CwuPhase& p : phases) {
        if (p.phase.kind == kind) return std::optional<CwuPhase>(p);
      }
      return std::optional<CwuPhase>();
    };
    const auto row = [&](double seed, double reference, double response) {
      return Json{{"seed", seed},
                  {"reference", finite_or_null(reference)},
                  {"response", finite_or_null(response)},
                  {"reference_diff_percent", finite_or_null(percent(reference, seed))},
                  {"response_diff_percent", finite_or_null(percent(response, seed))}};
    };
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const auto kcon = first_of(k.phases, PhaseKind::kCon);
    const auto rcon = first_of(r.phases, PhaseKind::kCon);
    const auto ksm = first_of(k.phases, PhaseKind::kSmvar);
    const auto rsm = first_of(r.phases, PhaseKind::kSmvar);
    out["seed_comparison"] = {
        {"theta_total", row(Seed::theta_total, k.theta_total, r.theta_total)},
        {"theta_total_vs_experiment", row(Seed::theta_experiment, k.theta_total, r.theta_total)},
        {"theta_dot_max", row(Seed::theta_dot_max, k.theta_dot_max, r.theta_dot_max)},
        {"R_first_con", row(Seed::radius_first_con, k.radius_initial, r.radius_initial)},
        {"con_end", row(Seed::con_end, kcon ? kcon->t_end : nan, rcon ? rcon->t_end : nan)},
        {"smvar_start", row(Seed::con_end, ksm ? ksm->t_start : nan, rsm ? rsm->t_start : nan)},
        {"smvar_end", row(Seed::smvar_end, ksm ? ksm->t_end : nan, rsm ? rsm->t_end : nan)}};
  }
  return out;
}

std::string cwu_csv_header() {
  return "t[s],y[m],y_ref[m],y'[m/s],theta[rad],theta_ref[rad],theta'[rad/s],R[m],R'[m/s],"
         "l_w[m],l_w'[m/s],gamma[rad],gamma'[rad/s],c_theta[m],M[N m],u[V],i[A],F[N],phase,"
         "energy_residual[J]";
}

void write_cwu_results(const std::string& dir, const CwuScenario& scenario,
                       const CwuDynamicsResult& result) {
  std::filesystem::create_directories(dir);
  const std::string csv_path = (std::filesystem::path(dir) / "timeseries.csv").string();
  std::ofstream csv(csv_path);
  if (!csv) throw std::runtime_error("cannot write " + csv_path);
  csv << cwu_csv_header() << '\n';
  for (const CwuDynamicsSample& s : result.samples) {
    csv << fmt::format(
        "{:.6g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},"
        "{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{},{:.6g}\n",
        s.t, s.y, s.y_ref, s.y_dot, s.theta, s.theta_ref, s.theta_dot, s.radius, s.radius_dot,
        s.l_w, s.l_w_dot, s.gamma, s.gamma_dot, s.c_theta, s.torque, s.voltage, s.current, s.force,
        to_string(s.phase), s.energy_residual);
  }
  if (!csv) throw std::runtime_error("cannot write " + csv_path);
  const std::string json_path = (std::filesystem::path(dir) / "summary.json").string();
  std::ofstream json(json_path);
  if (!json) throw std::runtime_error("cannot write " + json_path);
  json << cwu_summary_json(scenario, result).dump(2) << '\n';
  if (!json) throw std::runtime_error("cannot write " + json_path);
  // the scenario as loaded, so the folder describes itself (cdprsim report reads it)
  const std::string yaml_path = (std::filesystem::path(dir) / "scenario.yaml").string();
  std::ofstream yaml(yaml_path, std::ios::binary);
  yaml << scenario.text;
  if (!yaml) throw std::runtime_error("cannot write " + yaml_path);
}

}  // namespace cdpr::io
