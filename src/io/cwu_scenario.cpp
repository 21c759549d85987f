// CWU scenario files: YAML -> CwuScenario; results -> timeseries.csv + summary.json.
#include "cdpr/io/cwu_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "cdpr/error.hpp"
#include "cdpr/io/catalogue.hpp"
#include "cdpr/io/result_folder.hpp"
#include "cdpr/io/safe_text.hpp"
#include "cdpr/io/series_writer.hpp"
#include "cdpr/version.hpp"
#include "embedded_table.hpp"
#include "shortest_double.hpp"
#include "strict_yaml.hpp"
#include "winch_yaml.hpp"

namespace cdpr::internal {
extern const std::pair<std::string_view, std::string_view> kBuiltinCwuScenarios[];
extern const int kBuiltinCwuScenariosCount;
}  // namespace cdpr::internal

namespace cdpr::io {
namespace {

const std::span<const internal::EmbeddedFile> kCwuScenarios(
    cdpr::internal::kBuiltinCwuScenarios,
    static_cast<std::size_t>(cdpr::internal::kBuiltinCwuScenariosCount));

using internal::MapReader;
using internal::positive;
using internal::ReadContext;
using Json = nlohmann::ordered_json;

void read_trajectory(ReadContext& context, const MapReader& root, CwuScenario& scenario) {
  const YAML::Node node = root.get("trajectory", true);
  if (!node.IsDefined()) return;
  const MapReader t(context, node, "trajectory",
                    {"type", "start_y", "end_y", "v_max", "duration", "accel_time"});
  if (!t.valid()) return;
  const auto type = t.string("type", true);
  if (type && *type != "trapezoid_line") {
    context.error(t.get("type", true), "trajectory.type",
                  "unknown trajectory type '" + excerpt(*type) + "' (trapezoid_line)");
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
                        {"motor", "gearbox", "gear_ratio", "drum_inertia", "neglect_inductance",
                         "gear_efficiency", "gear_power_band"});
  if (!block.valid()) return;
  std::string motor_label;
  std::optional<Motor> motor = internal::read_motor_reference(context, block.get("motor", true),
                                                              "actuator.motor", motor_label);
  std::string gearbox_label = "no gearbox (ratio 1)";
  Gearbox gearbox = internal::read_gearbox_reference(context, block.get("gearbox", false),
                                                     "actuator.gearbox", gearbox_label)
                        .value_or(Gearbox{});
  if (const auto ratio = block.number("gear_ratio", false)) {
    if (!gearbox.stage_ratio) gearbox.stage_ratio = gearbox.ratio;  // the belt follows it
    gearbox.ratio = *ratio;
    gearbox_label += fmt::format(", total ratio set to {}", *ratio);
  }
  const double drum_inertia = positive(context, block, "drum_inertia", false, 0.0, true);
  const bool neglect = block.has("neglect_inductance") &&
                       internal::read_bool(context, block.get("neglect_inductance", false),
                                           "actuator.neglect_inductance")
                           .value_or(false);
  const GearOptions gear = internal::read_gear_options(context, block);
  if (!motor || !context.ok()) return;
  if (neglect) motor->armature_inductance = 0.0;
  try {
    scenario.drive = make_drive_train(*motor, gearbox, drum_inertia, gear);
    if (!(scenario.drive.voltage_max > 0.0)) {
      context.error_at_path("actuator.motor", "motor voltage_max must be > 0 V");
    }
    if (!(scenario.drive.total_inertia() > 0.0)) {
      context.error_at_path("actuator",
                            fmt::format("the drum-referred inertia N^2 (J_rotor + J_gear) + "
                                        "drum_inertia must be > 0 kg m^2, got {}",
                                        scenario.drive.total_inertia()));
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
                    "unknown form '" + excerpt(*form) + "' (exact, physical, seed_literal)");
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
  if (s.controller.period > 0.0) {
    // samples are taken at control instants (as a scenario's, scenario_yaml.cpp)
    const double ratio = s.output_period / s.controller.period;
    if (!(std::abs(ratio - std::round(ratio)) < 1e-9 && ratio >= 1)) {
      context.error_at_path(root.has("output") ? "output.period" : "controller.period",
                            fmt::format("output period must be a whole multiple of the control "
                                        "period ({} s), got {} s",
                                        s.controller.period, s.output_period));
    }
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
  internal::check_file_kind(context, *document, internal::FileKind::kCwuScenario);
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
  if (const YAML::Node winch = root.get("winch", true); winch.IsDefined()) {
    scenario.geometry = internal::read_winch_geometry(context, winch, "winch");
  }
  read_trajectory(context, root, scenario);
  read_actuator(context, root, scenario);
  read_settings(context, root, scenario);
  context.throw_if_errors();
  return scenario;
}

CwuScenario load_cwu_scenario(const std::string& name_or_path) {
  if (const std::string_view text = builtin_cwu_scenario_text(name_or_path); !text.empty()) {
    return parse_cwu_scenario(text, "builtin:" + name_or_path);
  }
  return parse_cwu_scenario(read_text_file(name_or_path), name_or_path);
}

std::vector<std::string> builtin_cwu_scenario_names() {
  return internal::embedded_names(kCwuScenarios);
}

std::string_view builtin_cwu_scenario_text(std::string_view name) {
  return internal::embedded_text(kCwuScenarios, name);
}

CwuDynamicsResult run_cwu_scenario(const CwuScenario& scenario, std::optional<CwuForm> form,
                                   const CwuRunHooks& hooks) {
  if (!scenario.geometry) throw InvalidArgument("run_cwu_scenario: scenario has no winch");
  CwuDynamicsSettings settings = scenario.settings;
  if (form) settings.form = *form;
  return simulate_cwu(*scenario.geometry, scenario.drive, scenario.trajectory, settings, hooks);
}

RunEstimate estimate_cwu_run(const CwuScenario& scenario) {
  const CwuDynamicsSettings& s = scenario.settings;
  const double duration = s.run_duration(scenario.trajectory);
  RunEstimate e;
  // the reference kinematics (CWUSOFT part 1) first solves the whole trajectory at the output
  // period, and keeps those samples: a step each
  e.steps = duration / s.step + scenario.trajectory.duration() / s.output_period;
  e.rows = std::floor(duration / s.output_period) + 1.0;
  // 19 shortest round-trip numbers, the phase's name, four 0/1 flags: the built-in CWU
  // scenarios write 290-362 bytes a row
  constexpr double kRowBytes = 370.0;
  e.bytes = static_cast<double>(cwu_csv_header().size()) + 1.0 + e.rows * kRowBytes;
  return e;
}

nlohmann::ordered_json cwu_summary_json(const CwuScenario& scenario,
                                        const CwuDynamicsResult& result) {
  const CwuDynamicsSummary& r = result.summary;
  const CwuSummary& k = result.reference.summary;
  Json out;
  out["cdprsim_version"] = kVersion;
  out["scenario"] = scenario.name;
  out["file"] = scenario.file;
  out["form"] = to_string(result.form);
  out["status"] = to_string(result.status);
  if (!result.message.empty()) out["message"] = result.message;
  if (result.status == CwuDynamicsStatus::kInterrupted) {
    out["stop"] = {{"t", result.stop_time}, {"reason", "interrupted (SIGINT or SIGTERM)"}};
  }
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
                   {"current_saturation", r.current_limited},
                   {"slack_rope", r.slack_steps},
                   {"out_of_range", r.out_of_range},
                   {"jumps", r.jumps},
                   {"torque_limit", r.gear_torque.steps_over},
                   {"current_limit", r.motor_current.steps_over},
                   {"speed_limit", r.motor_speed.steps_over}};
  const auto limit_json = [](const CwuLimitPeak& p, const char* unit) {
    return Json{{"limit", p.limit ? Json(*p.limit) : Json(nullptr)},
                {"peak", p.peak},
                {"t_peak", p.t_peak},
                {"peak_ratio", p.limit ? Json(p.peak / *p.limit) : Json(nullptr)},
                {"steps_over", p.steps_over},
                {"unit", unit}};
  };
  out["limits"] = {{"torque_limit", limit_json(r.gear_torque, "N m")},
                   {"current_limit", limit_json(r.motor_current, "A")},
                   {"speed_limit", limit_json(r.motor_speed, "rad/s")}};
  out["energy"] = {{"input_J", r.energy_input},        {"dissipated_J", r.energy_dissipated},
                   {"jump_J", r.jump_energy},          {"gear_loss_J", r.energy_gear_loss},
                   {"gear_loss_min", r.gear_loss_min}, {"residual_max_J", r.energy_residual_max}};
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
                     {"motor_inertia", scenario.drive.motor_inertia},
                     {"drum_inertia", scenario.drive.drum_inertia},
                     {"motor_damping", scenario.drive.motor_damping},
                     {"voltage_max", scenario.drive.voltage_max},
                     {"efficiency", scenario.drive.efficiency},
                     {"gear_efficiency", to_string(scenario.drive.gear_model)}};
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
         "energy_residual[J],voltage_saturation,current_saturation,slack_rope,out_of_range";
}

namespace {
// 0/1 event column of a sample (events seen since the previous sample).
int flag(const CwuDynamicsSample& s, CwuDynamicsEvent e) {
  return (s.events & static_cast<unsigned>(e)) != 0 ? 1 : 0;
}
}  // namespace

// timeseries.csv of a CWU run, a row per sample as it arrives.
class CwuRunFolder::Rows final : public CwuSampleSink {
 public:
  explicit Rows(const std::string& dir) : csv_(dir, "timeseries.csv") {
    csv_.write_line(cwu_csv_header());
  }
  void write(const CwuDynamicsSample& s) override {
    // 20 numbers of at most 24 characters and their commas, the phase, four flags, and the
    // scratch room shortest_double() may write past the last cell
    constexpr std::size_t kMaxRow = 20 * 25 + 64 + 8 + 48;
    char* out = csv_.reserve(kMaxRow);
    const auto number = [&out](double v) {
      out = internal::shortest_double(out, v);
      *out++ = ',';
    };
    // the cells as timeseries.csv's: shortest round-trip digits, read back to the same double
    for (const double v : {s.t, s.y, s.y_ref, s.y_dot, s.theta, s.theta_ref, s.theta_dot, s.radius,
                           s.radius_dot, s.l_w, s.l_w_dot, s.gamma, s.gamma_dot, s.c_theta,
                           s.torque, s.voltage, s.current, s.force}) {
      number(v);
    }
    const std::string phase = to_string(s.phase);
    out = std::copy(phase.begin(), phase.end(), out);
    *out++ = ',';
    number(s.energy_residual);
    for (const CwuDynamicsEvent e :
         {CwuDynamicsEvent::kVoltageSaturation, CwuDynamicsEvent::kCurrentSaturation,
          CwuDynamicsEvent::kSlackRope, CwuDynamicsEvent::kOutOfRange}) {
      *out++ = static_cast<char>('0' + flag(s, e));
      *out++ = ',';
    }
    out[-1] = '\n';
    csv_.commit(out);
    csv_.count_row();
  }
  SeriesInfo close() { return csv_.close(); }

 private:
  SeriesFile csv_;
};

namespace {
// The folder claimed and its scenario.yaml written, before the series opens.
std::string claim_cwu_folder(std::string dir, const CwuScenario& scenario, bool force) {
  static constexpr std::string_view kStale[] = {"summary.json"};
  prepare_result_folder(dir, force, kStale);
  // the scenario as loaded, so the folder describes itself (cdprsim report reads it)
  write_file((std::filesystem::path(dir) / "scenario.yaml").string(), scenario.text);
  return dir;
}
}  // namespace

CwuRunFolder::CwuRunFolder(std::string dir, const CwuScenario& scenario, bool force)
    : dir_(claim_cwu_folder(std::move(dir), scenario, force)),
      scenario_(scenario),
      rows_(std::make_unique<Rows>(dir_)) {}

CwuRunFolder::~CwuRunFolder() = default;

CwuSampleSink& CwuRunFolder::sink() noexcept { return *rows_; }

Json CwuRunFolder::finish(const CwuDynamicsResult& result) {
  const SeriesInfo series = rows_->close();
  Json summary = cwu_summary_json(scenario_, result);
  summary["series"] = series_json(series);
  // last and atomic: a folder with a summary.json is complete
  write_file_atomic((std::filesystem::path(dir_) / "summary.json").string(),
                    summary.dump(2) + "\n");
  return summary;
}

Json write_cwu_results(const std::string& dir, const CwuScenario& scenario,
                       const CwuDynamicsResult& result, bool force) {
  CwuRunFolder folder(dir, scenario, force);
  for (const CwuDynamicsSample& s : result.samples) folder.sink().write(s);
  return folder.finish(result);
}

}  // namespace cdpr::io
