// timeseries.csv, summary.json and repro.yaml of a simulation run.
#include "cdpr/io/results.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <span>

#include <fmt/format.h>

#include "cdpr/io/model_io.hpp"
#include "cdpr/io/result_folder.hpp"
#include "cdpr/version.hpp"

namespace cdpr::io {
namespace {

using Json = nlohmann::ordered_json;

constexpr std::string_view kStaleRunFilesArray[] = {"summary.json", "repro.yaml"};
constexpr std::span<const std::string_view> kStaleRunFiles = kStaleRunFilesArray;

std::string in_dir(const std::string& dir, const char* name) {
  return (std::filesystem::path(dir) / name).string();
}

// The source texts as loaded, so the folder describes itself (cdprsim report reads them).
// Returns dir, for the member initialiser order of RunFolder.
const std::string& write_sources(const std::string& dir, const Scenario& scenario) {
  write_file(in_dir(dir, "model.yaml"), scenario.model_text);
  write_file(in_dir(dir, "scenario.yaml"), scenario.text);
  return dir;
}

Json vec(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json finite_or_null(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

// The rig's loop tensions and, over every step point, the constant ones that would have kept
// every run taut (the other loops at the rig's values), and the least feasibility margin.
Json pretension_json(const Scenario& scenario, const SimulationResult& result) {
  const RobotModel& model = *scenario.model;
  const RunStatistics& st = result.statistics;
  const int loops = model.num_loops();
  Json value = Json::array(), interval = Json::array();
  for (int j = 0; j < loops; ++j) {
    value.push_back(model.pretension()(j));
    const bool known = st.loop_lower.size() == loops;
    const double lo = known ? st.loop_lower(j) : 0.0, hi = known ? st.loop_upper(j) : -1.0;
    interval.push_back(lo <= hi ? Json::array({finite_or_null(lo), finite_or_null(hi)})
                                : Json(nullptr));
  }
  return {{"loops", loops},
          {"value_N", value},
          {"source", scenario.pretension_source},
          {"feasible_interval_N", interval},
          {"tension_margin_min_N", finite_or_null(st.tension_margin_min)}};
}

Json optional_number(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

Json ratio_or_null(double value, const std::optional<double>& limit) {
  return limit ? Json(value / *limit) : Json(nullptr);
}

// The actuator-limit block of summary.json (docs/scenario-format.md): per limit, per winch, the
// threshold, peak and peak ratio, RMS, and the stretches over the threshold. Adds the run-level
// count events.thermal_limit (winches whose RMS load exceeds a continuous rating).
Json limits_json(const Scenario& scenario, const SimulationResult& result, Json& events) {
  std::vector<std::string> names;
  for (const auto& w : scenario.model->spec().winches) names.push_back(w.name);
  return actuator_limits_json(
      names, scenario.drives,
      [&](LimitKind kind, int i) -> const LimitTrace& {
        return result.limits[static_cast<std::size_t>(kind)][static_cast<std::size_t>(i)];
      },
      result.windings, scenario.settings.ambient_temperature, events);
}

}  // namespace

Json actuator_limits_json(std::span<const std::string> winches, std::span<const DriveTrain> drives,
                          const std::function<const LimitTrace&(LimitKind, int)>& trace,
                          std::span<const WindingTrace> windings, double ambient, Json& events) {
  const int n = static_cast<int>(drives.size());
  struct Kind {
    const char* event;
    LimitKind kind;
    const char* quantity;
    const char* unit;
  };
  const Kind kinds[] = {
      {"torque_limit", LimitKind::kGearTorque, "gearbox output torque", "N m"},
      {"current_limit", LimitKind::kMotorCurrent, "motor current", "A"},
      {"speed_limit", LimitKind::kMotorSpeed, "motor (gearbox input) speed", "rad/s"},
  };
  Json out = Json::object();
  for (const Kind& kind : kinds) {
    Json rows = Json::array();
    std::optional<double> worst;
    for (int i = 0; i < n; ++i) {
      const auto w = static_cast<std::size_t>(i);
      const LimitTrace& tr = trace(kind.kind, i);
      const DriveLimits& l = drives[w].limits;
      Json row = {{"winch", i < static_cast<int>(winches.size()) ? winches[w] : ""},
                  {"limit", optional_number(tr.limit)},
                  {"peak", tr.peak},
                  {"t_peak", tr.t_peak},
                  {"peak_ratio", ratio_or_null(tr.peak, tr.limit)},
                  {"rms", tr.rms}};
      if (kind.kind == LimitKind::kGearTorque) {
        row["limit_is"] =
            l.gear_torque_peak ? "repeated_peak" : (l.gear_torque_rated ? "rated" : "none");
        row["rated"] = optional_number(l.gear_torque_rated);
        row["repeated_peak"] = optional_number(l.gear_torque_peak);
        row["momentary"] = optional_number(l.gear_torque_momentary);
        row["peak_ratio_momentary"] = ratio_or_null(tr.peak, l.gear_torque_momentary);
      } else if (kind.kind == LimitKind::kMotorCurrent) {
        row["nominal"] = optional_number(l.current_nominal);
      } else {
        row["motor_speed_max"] = optional_number(l.motor_speed_max);
        row["gear_input_speed_max"] = optional_number(l.gear_input_speed_max);
        row["limit_is"] = !tr.limit                                              ? "none"
                          : l.motor_speed_max && *tr.limit == *l.motor_speed_max ? "motor"
                                                                                 : "gearbox";
      }
      row["time_over_s"] = tr.time_over;
      row["intervals_total"] = tr.intervals_total;
      Json intervals = Json::array();
      for (int k = 0; k < tr.num_intervals; ++k) {
        const LimitInterval& iv = tr.intervals[static_cast<std::size_t>(k)];
        intervals.push_back(
            {{"t_start", iv.t_start}, {"t_end", iv.t_end}, {"peak_ratio", iv.peak_ratio}});
      }
      row["intervals"] = std::move(intervals);
      if (tr.limit) worst = std::max(worst.value_or(0.0), tr.peak / *tr.limit);
      rows.push_back(std::move(row));
    }
    out[kind.event] = {{"quantity", kind.quantity},
                       {"unit", kind.unit},
                       {"steps", events[kind.event]},
                       {"peak_ratio", optional_number(worst)},
                       {"winches", std::move(rows)}};
  }
  // thermal: the run's RMS motor current against the nominal (continuous) current, the RMS
  // gearbox output torque against the rated torque, and the winding's temperature (a state of the
  // run where the motor's data give its network) against the motor's maximum
  Json rows = Json::array();
  int over = 0;
  std::optional<double> worst;
  for (int i = 0; i < n; ++i) {
    const auto w = static_cast<std::size_t>(i);
    const DriveLimits& l = drives[w].limits;
    const LimitTrace& current = trace(LimitKind::kMotorCurrent, i);
    const LimitTrace& torque = trace(LimitKind::kGearTorque, i);
    const Json motor_ratio = ratio_or_null(current.rms, l.current_nominal);
    const Json gear_ratio = ratio_or_null(torque.rms, l.gear_torque_rated);
    const WindingTrace& winding = windings[w];
    // the rise over the allowed rise: 1 at the maximum temperature, like the other ratios
    const Json winding_ratio =
        winding.modelled && l.winding_temperature_max && *l.winding_temperature_max > ambient
            ? Json((winding.temperature_max - ambient) / (*l.winding_temperature_max - ambient))
            : Json(nullptr);
    bool exceeded = false;
    for (const Json* r : {&motor_ratio, &gear_ratio, &winding_ratio}) {
      if (r->is_null()) continue;
      worst = std::max(worst.value_or(0.0), r->get<double>());
      exceeded = exceeded || r->get<double>() > 1.0;
    }
    const auto degc = [&](double v) { return winding.modelled ? Json(v) : Json(nullptr); };
    over += exceeded ? 1 : 0;
    rows.push_back({{"winch", i < static_cast<int>(winches.size()) ? winches[w] : ""},
                    {"current_rms_A", current.rms},
                    {"current_nominal_A", optional_number(l.current_nominal)},
                    {"current_ratio", motor_ratio},
                    {"gear_torque_rms_Nm", torque.rms},
                    {"gear_torque_rated_Nm", optional_number(l.gear_torque_rated)},
                    {"gear_torque_ratio", gear_ratio},
                    {"winding_temperature_max_degC", degc(winding.temperature_max)},
                    {"t_winding_temperature_max_s", degc(winding.t_max)},
                    {"winding_temperature_end_degC", degc(winding.temperature_end)},
                    {"housing_temperature_end_degC", degc(winding.housing_end)},
                    {"winding_temperature_limit_degC", optional_number(l.winding_temperature_max)},
                    {"winding_rise_ratio", winding_ratio},
                    {"time_over_winding_limit_s", degc(winding.time_over)},
                    {"exceeded", exceeded}});
  }
  events["thermal_limit"] = over;
  out["thermal_limit"] = {{"quantity",
                           "RMS motor current, RMS gearbox output torque and the winding "
                           "temperature (from the ambient temperature at the start)"},
                          {"ambient_temperature_degC", ambient},
                          {"winches_over", over},
                          {"peak_ratio", optional_number(worst)},
                          {"winches", std::move(rows)}};
  return out;
}

namespace {

// Modes of the closed loop linearised at the equilibria at p_start and p_end (reference held,
// F_ext at t0 and at the trajectory's end; continuous time, the zero-order hold ignored).
Json modes_table(const ClosedLoopModes& modes) {
  Json rows = Json::array();
  for (const ClosedLoopMode& mode : modes.modes) {
    rows.push_back({{"eigenvalue", Json::array({mode.eigenvalue.real(), mode.eigenvalue.imag()})},
                    {"natural_frequency_rad_s", mode.natural_frequency},
                    {"damping_ratio", finite_or_null(mode.damping_ratio)}});
  }
  return rows;
}

Json closed_loop_modes_json(const Scenario& scenario) {
  const RobotModel& model = *scenario.model;
  const Trajectory& tr = scenario.trajectory;
  Json out = {{"linearisation",
               "continuous-time closed loop (carrier + drives + PD law, reference held) by "
               "central differences of forward_dynamics about its static equilibrium; the "
               "zero-order hold of the control period is ignored"}};
  // A passive mesh at rest (P = 0) has the slope de/dP = ln(eta) / P_0: a damping of order
  // |ln eta| M^2 / P_0 that exists only inside the blend's band. The modes with every mesh held
  // at eta (the motor driving, as in motion) are given beside them.
  DriveTrains motoring = scenario.drives;
  for (DriveTrain& d : motoring) {
    if (d.gear_model == GearEfficiencyModel::kPassive)
      d.gear_model = GearEfficiencyModel::kConstant;
  }
  Json held_at_eta = Json::object();
  const auto point = [&](const char* key, const Vec3& reference, double t) {
    const Vec3 force = scenario.disturbance.force(t);
    const ClosedLoopModes m =
        closed_loop_modes(model, scenario.drives, scenario.settings, reference, force);
    out[key] = modes_table(m);
    out[std::string(key) + "_equilibrium"] = {{"position", vec(m.equilibrium.position)},
                                              {"droop_m", m.equilibrium.droop},
                                              {"converged", m.equilibrium.converged}};
    held_at_eta[key] =
        modes_table(closed_loop_modes(model, motoring, scenario.settings, reference, force));
  };
  point("p_start", tr.start_position(), tr.start_time());
  point("p_end", tr.end_position(), tr.end_time());
  out["mesh_held_at_eta"] = std::move(held_at_eta);
  return out;
}

}  // namespace

std::string timeseries_header(const RobotModel& model) {
  std::string h = "t[s],x[m],y[m],z[m],x_ref[m],y_ref[m],z_ref[m],ex[m],ey[m],ez[m]";
  for (int i = 1; i <= 3; ++i) h += fmt::format(",q{}[rad]", i);
  for (int i = 1; i <= 3; ++i) h += fmt::format(",q{}_ref[rad]", i);
  for (int i = 1; i <= 3; ++i) h += fmt::format(",eq{}[rad]", i);
  for (const auto& run : model.spec().runs) h += ",T_" + run.name + "[N]";
  for (const auto& run : model.spec().runs) h += ",T_" + run.name + "_ref[N]";
  for (int i = 1; i <= 3; ++i) h += fmt::format(",u{}[V]", i);
  for (int i = 1; i <= 3; ++i) h += fmt::format(",u{}_ref[V]", i);
  for (int i = 1; i <= 3; ++i) h += fmt::format(",i{}[A]", i);
  for (int i = 1; i <= 3; ++i) h += fmt::format(",M{}[N m]", i);
  h += ",Fx[N],Fy[N],Fz[N],energy_residual[J]";
  for (int j = 1; j <= model.num_loops(); ++j)
    h += fmt::format(",loop{0}_min[N],loop{0}_max[N]", j);
  h += ",tension_margin[N]";
  for (int l = 0; l < model.num_lines(); ++l) h += ",F_line_" + model.line_name(l) + "[N]";
  for (int e = 0; e < kNumEventKinds; ++e) h += std::string(",") + event_name(e);
  return h;
}

std::set<std::string> timeseries_unbounded_columns(const RobotModel& model) {
  std::set<std::string> names = {"tension_margin[N]"};
  for (int j = 1; j <= model.num_loops(); ++j) {
    names.insert(fmt::format("loop{}_min[N]", j));
    names.insert(fmt::format("loop{}_max[N]", j));
  }
  return names;
}

int timeseries_number_columns(const RobotModel& model) {
  // t, six Vec3 (p, p_ref, e, theta, theta_ref, e_theta), five Vec3 (u, u_ref, i, M, F), the
  // energy residual and the tension margin; then per run, loop and line
  return 1 + 18 + 15 + 2 + 2 * model.num_runs() + 2 * model.num_loops() + model.num_lines();
}

RobotModel constant_drum_model(const RobotModel& model) {
  ModelSpec spec = model.spec();
  for (std::size_t i = 0; i < spec.winches.size(); ++i) {
    if (!spec.winches[i].drum) continue;
    spec.winches[i].drum.reset();
    spec.winches[i].radius = model.radii()(static_cast<int>(i));
  }
  return RobotModel(std::move(spec));
}

Json constant_drum_comparison(const Scenario& scenario, const SimulationResult& result) {
  if (!scenario.compare_constant_drums || !scenario.model) return nullptr;
  const RobotModel constant = constant_drum_model(*scenario.model);
  const SimulationResult other = simulate(constant, scenario.drives, scenario.trajectory,
                                          scenario.disturbance, scenario.settings);
  struct Figures {
    double error_max{0.0};
    Vec3 torque_max{Vec3::Zero()};
  };
  const auto figures = [](const SimulationResult& r) {
    Figures f;
    for (const auto& s : r.samples) {
      f.error_max = std::max(f.error_max, (s.position - s.position_ref).norm());
      f.torque_max = f.torque_max.cwiseMax(s.torques.cwiseAbs());
    }
    return f;
  };
  const Figures drums = figures(result);
  const Figures plain = figures(other);
  // both runs sample the same times (same settings); compare up to the shorter one
  Vec3 angle_diff = Vec3::Zero();
  const std::size_t n = std::min(result.samples.size(), other.samples.size());
  for (std::size_t k = 0; k < n; ++k) {
    angle_diff =
        angle_diff.cwiseMax((result.samples[k].angles - other.samples[k].angles).cwiseAbs());
  }
  Json events = Json::object();
  for (int e = 0; e < kNumEventKinds; ++e) {
    events[event_name(e)] = other.event_counts[static_cast<std::size_t>(e)];
  }
  return {
      {"reference_radii_m", vec(constant.radii())},
      {"carrier_error_max_m", {{"drums", drums.error_max}, {"constant", plain.error_max}}},
      {"motor_angle_difference_max_rad", vec(angle_diff)},
      {"torque_max_Nm", {{"drums", vec(drums.torque_max)}, {"constant", vec(plain.torque_max)}}},
      {"constant_status", to_string(other.status)},
      {"constant_events", events}};
}

// events: step points where each held; event_detail: where it began, how long, how often
Json events_json(const std::array<EventTrace, kNumEventKinds>& traces) {
  Json events = Json::object();
  for (int e = 0; e < kNumEventKinds; ++e) {
    events[event_name(e)] = traces[static_cast<std::size_t>(e)].steps;
  }
  return events;
}

Json event_detail_json(const std::array<EventTrace, kNumEventKinds>& traces) {
  Json detail = Json::object();
  for (int e = 0; e < kNumEventKinds; ++e) {
    const EventTrace& tr = traces[static_cast<std::size_t>(e)];
    detail[event_name(e)] = {{"steps", tr.steps},
                             {"samples", tr.samples},
                             {"t_first", finite_or_null(tr.t_first)},
                             {"time_s", tr.time},
                             {"intervals", tr.intervals}};
  }
  return detail;
}

Json summary_json(const Scenario& scenario, const SimulationResult& result,
                  const Json& comparison) {
  const RunStatistics& st = result.statistics;
  const double simulated = result.simulated_time;
  const RobotModel& model = *scenario.model;
  Json out;
  out["cdprsim_version"] = kVersion;
  out["scenario"] = scenario.name;
  out["scenario_file"] = scenario.file;
  out["scenario_hash"] = text_hash(scenario.text);
  out["model"] = model.name();
  out["model_hash"] = text_hash(model_to_yaml(model));
  out["moment_mapping"] = to_string(scenario.settings.mapping);
  out["status"] = to_string(result.status);
  // every figure below is over every step point (RunStatistics), not over the recorded samples
  out["carrier_error_max"] = st.carrier_error_max;
  out["t_carrier_error_max"] = st.t_carrier_error_max;
  out["carrier_error_rms"] = st.carrier_error_rms;
  out["motor_error_max"] = st.motor_error_max;
  out["voltage_max"] = st.voltage_max;
  out["current_max"] = st.current_max;
  out["tension_min"] = finite_or_null(st.tension_min);
  out["t_tension_min"] = std::isfinite(st.tension_min) ? Json(st.t_tension_min) : Json(nullptr);
  out["tension_max"] = finite_or_null(st.tension_max);
  out["t_tension_max"] = std::isfinite(st.tension_max) ? Json(st.t_tension_max) : Json(nullptr);
  Json events = events_json(result.events);
  const Json detail = event_detail_json(result.events);
  const Json limits = limits_json(scenario, result, events);
  out["events"] = events;
  out["event_detail"] = detail;
  out["pretension"] = pretension_json(scenario, result);
  out["limits"] = limits;
  out["steps"] = result.integrator_steps;
  out["rhs_evaluations"] = result.rhs_evaluations;
  out["samples"] = result.samples_recorded;
  out["step_points"] = st.step_points;
  out["simulated_time_s"] = simulated;
  out["wall_time_s"] = result.wall_time_s;
  out["realtime_factor"] = result.wall_time_s > 0 ? simulated / result.wall_time_s : 0.0;
  out["energy"] = {{"input_J", result.energy_input},
                   {"dissipated_J", result.energy_dissipated},
                   {"gear_loss_J", result.energy_gear_loss},
                   {"gear_loss_min", result.gear_loss_min},
                   {"gear_energy_created_J", result.gear_energy_created},
                   {"residual_max_J", st.energy_residual_max}};
  out["gear_efficiency"] = to_string(scenario.drives[0].gear_model);
  out["initial_state"] = {{"mode", to_string(scenario.settings.initial_state)},
                          {"position", vec(result.initial_position)},
                          {"droop_m", result.initial_droop},
                          {"equilibrium_converged", result.equilibrium_converged}};
  {
    // the reference is finished when a completed run reached the trajectory's end
    const Trajectory& reference = scenario.trajectory;
    const double run_end = reference.start_time() + scenario.settings.duration;
    const RequiredTension* need =
        scenario.reference_tension ? &*scenario.reference_tension : nullptr;
    out["reference"] = {
        {"end_time_s", reference.end_time()},
        {"finished", result.status == SimulationStatus::kCompleted &&
                         run_end >= reference.end_time() - 1e-9 * std::max(1.0, run_end)},
        {"duration_auto", scenario.duration_auto},
        {"tension_max_required_N", need && need->run >= 0 ? Json(need->value) : Json(nullptr)},
        {"tension_max_required_t_s", need && need->run >= 0 ? Json(need->t) : Json(nullptr)},
        {"tension_max_required_run",
         need && need->run >= 0 ? Json(model.spec().runs[static_cast<std::size_t>(need->run)].name)
                                : Json(nullptr)},
        {"max_tension_N", model.spec().max_tension}};
  }
  out["closed_loop_modes"] = closed_loop_modes_json(scenario);
  Json sources = Json::array();
  for (const auto& s : scenario.actuator_sources) sources.push_back(s);
  out["actuators"] = sources;
  if (!comparison.is_null()) out["constant_drum_comparison"] = comparison;
  if (result.status == SimulationStatus::kOutOfRope) {
    out["stop"] = {{"t", result.stop_time}, {"reason", result.stop_reason}};
  }
  if (result.blow_up_state) {
    out["blow_up"] = {{"t", result.blow_up_time},
                      {"position", vec(result.blow_up_state->position)},
                      {"velocity", vec(result.blow_up_state->velocity)},
                      {"current", vec(result.blow_up_current)}};
  }
  return out;
}

RunFolder::RunFolder(std::string dir, const Scenario& scenario, bool force,
                     const std::vector<std::string>& source_columns)
    : dir_((prepare_result_folder(dir, force, kStaleRunFiles), std::move(dir))),
      scenario_(scenario),
      writer_(write_sources(dir_, scenario), *scenario.model, "timeseries.csv", source_columns) {}

Json RunFolder::finish(const SimulationResult& result, const Json& comparison, const Json& extra) {
  background_.finish();  // every sample in the file, or its write error
  const SeriesInfo series = writer_.close();
  const RobotModel& model = *scenario_.model;
  if (result.blow_up_state) {
    const auto& b = *result.blow_up_state;
    std::string repro = fmt::format(
        "# cdprsim reproduction file: the run blew up at t = {:.17g} s.\n"
        "# Last finite state: position [{:.17g}, {:.17g}, {:.17g}] m, velocity [{:.17g}, {:.17g}, "
        "{:.17g}] m/s, current [{:.17g}, {:.17g}, {:.17g}] A.\n"
        "# Re-run: cdprsim simulate repro.yaml (model: {}, hash {}).\n",
        result.blow_up_time, b.position.x(), b.position.y(), b.position.z(), b.velocity.x(),
        b.velocity.y(), b.velocity.z(), b.current.x(), b.current.y(), b.current.z(), model.name(),
        text_hash(model_to_yaml(model)));
    write_file(in_dir(dir_, "repro.yaml"), repro + scenario_.text);
  }
  Json summary = summary_json(scenario_, result, comparison);
  if (!extra.is_null()) summary.merge_patch(extra);
  if (result.status == SimulationStatus::kInterrupted && !summary.contains("stop")) {
    summary["stop"] = {{"t", result.stop_time}, {"reason", "interrupted (SIGINT or SIGTERM)"}};
  }
  summary["series"] = series_json(series);
  // last and atomic: a folder with a summary.json is complete
  write_file_atomic(in_dir(dir_, "summary.json"), summary.dump(2) + "\n");
  return summary;
}

void write_run(const std::string& dir, const Scenario& scenario, const SimulationResult& result,
               const Json& comparison) {
  RunFolder folder(dir, scenario);
  for (const auto& s : result.samples) folder.sink().write(s);
  folder.finish(result, comparison);
}

bool RunEstimate::needs_confirmation() const noexcept {
  return steps > kMaxStepsUnconfirmed || bytes > kMaxBytesUnconfirmed;
}

std::string RunEstimate::text() const {
  return fmt::format("about {:.3g} integrator steps, {:.3g} rows, {:.3g} GB of timeseries.csv",
                     steps, rows, bytes / 1e9);
}

RunEstimate estimate_run(const Scenario& scenario) {
  const SimulationSettings& s = scenario.settings;
  RunEstimate e;
  if (s.integrator.kind == IntegratorKind::kRk4) {
    e.steps = s.duration / s.integrator.step;
  } else {
    // dopri5 restarts at every control tick and stops at every sample: a lower bound
    const double tick = s.controller.period > 0 ? s.controller.period : s.output_period;
    e.steps = s.duration / std::min(tick, s.output_period);
  }
  e.rows = std::floor(s.duration / s.output_period) + 1.0;
  if (scenario.robot) {
    const CableRobot& robot = *scenario.robot;
    const double numbers = 18.0 + 5.0 * robot.num_winches() + robot.num_cables() + 1.0;
    const double row_bytes = numbers * kEstimatedCellBytes + 2.0 * kNumEventKinds + 1.0;
    e.bytes = static_cast<double>(robot_timeseries_header(robot).size()) + e.rows * row_bytes;
    return e;
  }
  const RobotModel& model = *scenario.model;
  const double row_bytes =
      timeseries_number_columns(model) * kEstimatedCellBytes + 2.0 * kNumEventKinds + 1.0;
  e.bytes = static_cast<double>(timeseries_header(model).size()) + e.rows * row_bytes;
  return e;
}

}  // namespace cdpr::io
