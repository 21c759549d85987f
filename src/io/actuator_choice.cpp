// CPR-ACM: candidate enumeration, the evaluation of one candidate, ranking and the Pareto front
// (docs/choose.md).
#include "cdpr/io/actuator_choice.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include <fmt/format.h>

#include "cdpr/dynamics/cable_plant.hpp"
#include "cdpr/error.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/sim/robot_simulation.hpp"

namespace cdpr::io {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kInsideTolerance = 1e-12;  // [m] a grid point on the required box's face counts

// The events that reject a duty run: a drive limit, the envelope, a slack or overloaded rope, or
// a carrier that left the frame (docs/choose.md sec. 4).
constexpr Event kRejectingEvents[] = {
    Event::kBlowUp,       Event::kLeftWorkspace,     Event::kSlackRope,
    Event::kTensionLimit, Event::kVoltageSaturation, Event::kCurrentSaturation,
    Event::kCurrentLimit, Event::kTorqueLimit,       Event::kSpeedLimit,
};

bool inside(const std::pair<Vec3, Vec3>& box, const Vec3& p) {
  return (p.array() >= box.first.array() - kInsideTolerance).all() &&
         (p.array() <= box.second.array() + kInsideTolerance).all();
}

// A number as the scenario text writes it (round trip).
std::string num(double x) { return Json(x).dump(); }

}  // namespace

// dT (1 - alpha P_25 R) = P(T_amb) R, from dT = P(T_amb + dT) R with P linear in T.
std::optional<double> steady_winding_rise(const WindingLoss& loss, double ambient, double r_total) {
  const double gain = kAlphaCopper * loss.at_reference * r_total;
  if (gain >= 1.0) return std::nullopt;
  return loss.at(ambient) * r_total / (1.0 - gain);
}

double winding_rise_after(const WindingLoss& loss, double ambient, double r1, double r2,
                          double tau_w, double tau_m, double time) {
  const double cw = tau_w / r1, ch = tau_m / r2;
  const double dt = std::min(time / 1000.0, tau_w / 100.0);
  double tw = 0.0, th = 0.0;
  for (double t = 0.0; t < time; t += dt) {
    const double h = std::min(dt, time - t);
    const double flow = (tw - th) / r1;
    tw += h * (loss.at(ambient + tw) - flow) / cw;
    th += h * (flow - th / r2) / ch;
  }
  return tw;
}

std::vector<DriveCandidate> enumerate_candidates(const ChooseTask& task,
                                                 const Catalogue& catalogue) {
  const auto listed = [&](const std::string& a, const std::string& b) {
    const auto it = catalogue.compatible.find(a);
    return it != catalogue.compatible.end() &&
           std::find(it->second.begin(), it->second.end(), b) != it->second.end();
  };
  const auto price = [&](const std::string& id) -> std::optional<double> {
    const auto it = catalogue.price_eur.find(id);
    return it == catalogue.price_eur.end() ? std::nullopt : std::optional(it->second);
  };
  std::vector<DriveCandidate> out;
  for (const std::string& motor_id : task.motors) {
    const Motor& motor = catalogue.motors.at(motor_id);
    std::vector<std::string> gears;
    if (task.direct_drive) gears.emplace_back();
    for (const std::string& g : task.gearboxes) {
      if (listed(motor_id, g) || listed(g, motor_id)) gears.push_back(g);
    }
    for (const std::string& g : gears) {
      for (const DrumOption& drum : task.drums) {
        DriveCandidate c;
        c.index = static_cast<int>(out.size());
        c.motor_id = motor_id;
        c.motor = motor;
        c.gearbox_id = g;
        if (!g.empty()) c.gearbox = catalogue.gearboxes.at(g);
        c.drum = drum;
        c.motor_price = price(motor_id);
        if (!g.empty()) c.gearbox_price = price(g);
        if (const auto it = catalogue.assigned_power_w.find(motor_id);
            it != catalogue.assigned_power_w.end()) {
          c.motor_power = it->second;
        }
        out.push_back(std::move(c));
      }
    }
  }
  return out;
}

namespace {

// The task's spec with every winch on the candidate's drum (a constant drum of its radius) and
// the suspended mass `payload`; a rigid body's inertia scales with the mass. The drives come from
// the candidate (candidate_drives), not from the model file.
ModelSpec candidate_spec(const ChooseTask& task, const DriveCandidate& c, double payload) {
  ModelSpec spec = task.model;
  if (spec.inertia) *spec.inertia *= payload / spec.carrier_mass;
  spec.carrier_mass = payload;
  for (Winch& w : spec.winches) {
    w.radius = c.drum.radius;
    w.drum.reset();
    w.drum_inertia = c.drum.inertia;
    w.motor.reset();
    w.gearbox.reset();
  }
  return spec;
}

}  // namespace

RobotModel candidate_model(const ChooseTask& task, const DriveCandidate& c, double payload) {
  return RobotModel(candidate_spec(task, c, payload));
}

CableRobot candidate_robot(const ChooseTask& task, const DriveCandidate& c, double payload) {
  return CableRobot(candidate_spec(task, c, payload));
}

std::vector<DriveTrain> candidate_robot_drives(const ChooseTask& task, const DriveCandidate& c) {
  Motor motor = c.motor;
  motor.voltage_max = task.supply_voltage;  // the amplifier's supply, whatever the rated voltage
  return std::vector<DriveTrain>(
      task.model.winches.size(),
      make_drive_train(motor, c.gearbox.value_or(Gearbox{}), c.drum.inertia));
}

DriveTrains candidate_drives(const ChooseTask& task, const DriveCandidate& c) {
  const std::vector<DriveTrain> all = candidate_robot_drives(task, c);
  DriveTrains drives;
  std::copy_n(all.begin(), drives.size(), drives.begin());
  return drives;
}

namespace {

// The workspace options both paths share: grid, wrench box, the task's motion.
WrenchWorkspaceOptions task_workspace_options(const ChooseTask& task) {
  WrenchWorkspaceOptions o;
  o.resolution = task.resolution;
  o.threads = 1;
  o.wrench_half_widths.head<3>() = task.disturbance_amplitude.cwiseAbs();
  return o;
}

}  // namespace

CandidateWorkspace::CandidateWorkspace(const ChooseTask& task, const DriveCandidate& c,
                                       double payload, int threads)
    : model(task.general ? std::nullopt : std::optional(candidate_model(task, c, payload))),
      robot(task.general ? candidate_robot(task, c, payload) : CableRobot(model->spec())) {
  if (model) {
    options = candidate_workspace_options(task, *model, candidate_drives(task, c));
  } else {
    options = task_workspace_options(task);
    WrenchWorkspaceOptions::Actuators a;
    a.robot_drives = candidate_robot_drives(task, c);
    a.task.speed = task.v_max;
    a.task.acceleration = task.a_max;
    options.actuators = std::move(a);
  }
  options.threads = threads;
}

WrenchWorkspaceOptions candidate_workspace_options(const ChooseTask& task, const RobotModel& model,
                                                   const DriveTrains& drives) {
  WrenchWorkspaceOptions o = task_workspace_options(task);
  WrenchWorkspaceOptions::Actuators a;
  a.model = &model;
  a.drives = drives;
  a.task.speed = task.v_max;
  a.task.acceleration = task.a_max;
  a.task.mapping = model.spec().mapping;
  o.actuators = std::move(a);
  return o;
}

namespace {

// PD gains (eq. 22) that give each drive, with the carrier's mass m on its drum (inertia
// m R^2, the carrier hanging on one rope: an upper bound of its share), the natural frequency
// w_n and damping zeta of the task: with L = 0 and the mesh motoring (factor eta),
//   I q'' = (eta k_t / R_a) (kp e + kv e' - k_e q') - eta b q',   I = eta I_m + I_d + m R^2,
// so kp = w_n^2 R_a I / (eta k_t), kv = 2 zeta w_n R_a I / (eta k_t) - k_e - R_a b / k_t,
// kv >= 0 (a back-EMF that damps more than zeta asks leaves kv at 0).
std::pair<double, double> placed_gains(const ChooseTask& task, const DriveTrain& d, double mass,
                                       double radius) {
  const double eta = d.gear_model == GearEfficiencyModel::kIdeal ? 1.0 : d.efficiency;
  const LumpedDrive l = d.lumped(eta);
  const double inertia = l.inertia + mass * radius * radius;
  const double wn = 2.0 * std::numbers::pi * task.control.bandwidth;
  const double kp = wn * wn * d.resistance * inertia / l.torque_constant;
  const double kv =
      std::max(0.0, 2.0 * task.control.damping * wn * d.resistance * inertia / l.torque_constant -
                        d.back_emf - d.resistance * l.damping / l.torque_constant);
  return {kp, kv};
}

}  // namespace

RunEstimate estimate_choose_run(const ChooseTask& task) {
  // the duty trajectory of candidate_scenario(), the same for every candidate
  const TrapezoidLegs legs{task.v_max, task.v_max / task.a_max};
  const double duration =
      Trajectory::waypoints(task.duty_waypoints, legs, task.duty_dwell).duration() +
      kAutoSettleTime;
  RunEstimate e;
  e.steps = duration / task.control.step;
  e.rows = std::floor(duration / task.control.period) + 1.0;
  const double cells = task.general ? 120.0 : 60.0;
  e.bytes = e.rows * (cells * kEstimatedCellBytes + 2.0 * kNumEventKinds + 1.0);
  return e;
}

Scenario candidate_scenario(const ChooseTask& task, const DriveCandidate& c) {
  Scenario sc;
  sc.name = fmt::format("{}-{}", task.name, c.index);
  sc.description =
      fmt::format("cdprsim choose {}: candidate {} ({} + {}, drum radius {} m)", task.name, c.index,
                  c.motor_id, c.gearbox_id.empty() ? "direct drive" : c.gearbox_id, c.drum.radius);
  sc.file = "choose:" + task.file + "#" + std::to_string(c.index);
  for (const Winch& w : task.model.winches) {
    sc.actuator_sources.push_back(fmt::format(
        "{}: catalogue motor '{}' ({}); {}", w.name, c.motor_id, c.motor.source,
        c.gearbox ? "catalogue gearbox '" + c.gearbox_id + "' (" + c.gearbox->source + ")"
                  : std::string("direct drive")));
  }
  const TrapezoidLegs legs{task.v_max, task.v_max / task.a_max};
  sc.trajectory = Trajectory::waypoints(task.duty_waypoints, legs, task.duty_dwell);
  sc.disturbance = Disturbance::sinusoid(task.disturbance_amplitude, task.disturbance_frequency);
  const double duration = sc.trajectory.duration() + kAutoSettleTime;
  sc.duration_auto = true;
  std::string controller;
  if (task.general) {
    // computed torque in pose space: the same error dynamics e'' + K_v e' + K_p e = 0 for every
    // candidate (w_n = 2 pi bandwidth, K_p = w_n^2, K_v = 2 zeta w_n)
    CableRobot robot = candidate_robot(task, c, task.payload_max);
    sc.model_text = model_to_yaml(robot);
    sc.robot.emplace(std::move(robot));
    sc.robot_drives = candidate_robot_drives(task, c);
    RobotSimulationSettings& s = sc.robot_settings;
    const double wn = 2.0 * std::numbers::pi * task.control.bandwidth;
    s.controller.law = RobotControlLaw::kComputedTorque;
    s.controller.pose_kp = wn * wn;
    s.controller.pose_kv = 2.0 * task.control.damping * wn;
    s.controller.period = task.control.period;
    s.integrator.kind = IntegratorKind::kRk4;
    s.integrator.step = task.control.step;
    s.duration = duration;
    s.output_period = task.control.period;
    controller = fmt::format(
        "controller:\n  law: computed_torque\n  pose_kp: {}\n  pose_kv: {}\n  period: {}\n",
        num(s.controller.pose_kp), num(s.controller.pose_kv), num(s.controller.period));
  } else {
    RobotModel model = candidate_model(task, c, task.payload_max);
    sc.model_text = model_to_yaml(model);
    sc.model.emplace(std::move(model));
    sc.drives = candidate_drives(task, c);
    SimulationSettings& s = sc.settings;
    s.mapping = sc.model->spec().mapping;
    const auto [kp, kv] = placed_gains(task, sc.drives[0], sc.model->mass(), c.drum.radius);
    s.controller.kp = Vec3::Constant(kp);
    s.controller.kv = Vec3::Constant(kv);
    s.controller.period = task.control.period;
    s.integrator.kind = IntegratorKind::kRk4;
    s.integrator.step = task.control.step;
    s.duration = duration;
    s.output_period = task.control.period;
    choose_reference_pretension(sc);
    controller =
        fmt::format("controller:\n  kp: {}\n  kv: {}\n  feedforward: false\n  period: {}\n",
                    num(kp), num(kv), num(s.controller.period));
  }

  // the scenario file of this run, next to a model.yaml of model_text
  Motor motor = c.motor;
  motor.voltage_max = task.supply_voltage;
  std::string text = fmt::format(
      "# written by cdprsim choose: candidate {} of task '{}'. Units: SI.\n"
      "schema_version: {}\nname: {}\ndescription: {}\nmodel: model.yaml\n"
      "actuators:\n  motor: {}\n",
      c.index, task.name, kScenarioSchemaVersion, Json(sc.name).dump(), Json(sc.description).dump(),
      motor_to_json(motor).dump());
  if (c.gearbox) text += fmt::format("  gearbox: {}\n", gearbox_to_json(*c.gearbox).dump());
  text += "trajectory:\n  type: waypoints\n  points: [";
  for (std::size_t k = 0; k < task.duty_waypoints.size(); ++k) {
    const Vec3& p = task.duty_waypoints[k];
    text += fmt::format("{}[{}, {}, {}]", k ? ", " : "", num(p.x()), num(p.y()), num(p.z()));
  }
  text += fmt::format("]\n  v_max: {}\n  accel_time: {}\n  dwell_time: {}\n", num(legs.v_max),
                      num(legs.accel_time), num(task.duty_dwell));
  const Vec3& a = task.disturbance_amplitude;
  const Vec3& f = task.disturbance_frequency;
  text += fmt::format(
      "disturbance:\n  type: sinusoid\n  amplitude: [{}, {}, {}]\n  frequency: [{}, {}, {}]\n",
      num(a.x()), num(a.y()), num(a.z()), num(f.x()), num(f.y()), num(f.z()));
  text += controller;
  text +=
      fmt::format("integrator:\n  method: rk4\n  step: {}\nduration: auto\noutput:\n  period: {}\n",
                  num(task.control.step), num(task.control.period));
  sc.text = std::move(text);
  return sc;
}

namespace {

// What a duty run gives the verdict, from either loop.
struct DutyRun {
  bool ran{false};        ///< false: refused before it started (`failure` says why)
  bool completed{false};  ///< SimulationStatus::kCompleted
  std::string status;     ///< SimulationStatus, or why it could not run
  std::string failure;    ///< the check that failed when it did not run
  unsigned events{0};     ///< Event bits that held at some step point
  double carrier_error_max{0.0}, carrier_error_rms{0.0};  ///< [m]
  double voltage_peak{0.0}, current_peak{0.0};            ///< [V], [A]
  double current_rms{0.0};                                ///< worst winch [A]
  double simulated_time{0.0};                             ///< [s]
};

unsigned event_bits(const std::array<EventTrace, kNumEventKinds>& events) {
  unsigned bits = 0;
  for (int k = 0; k < kNumEventKinds; ++k) {
    if (events[static_cast<std::size_t>(k)].steps > 0) bits |= 1U << k;
  }
  return bits;
}

// The 3-DOF core: the reference checked as `simulate` checks it, then simulate().
DutyRun run_point_mass_duty(const ChooseTask& task, const Scenario& sc) {
  DutyRun d;
  if (const auto issue =
          check_trajectory(*sc.model, sc.drives, sc.settings.mapping, sc.trajectory, sc.disturbance,
                           task.control.period, sc.settings.duration)) {
    d.status = "refused: " + issue->reason;
    d.failure = "duty:infeasible_reference";
    return d;
  }
  const SimulationResult run =
      simulate(*sc.model, sc.drives, sc.trajectory, sc.disturbance, sc.settings);
  d.ran = true;
  d.status = to_string(run.status);
  d.completed = run.status == SimulationStatus::kCompleted;
  d.events = event_bits(run.events);
  d.carrier_error_max = run.statistics.carrier_error_max;
  d.carrier_error_rms = run.statistics.carrier_error_rms;
  d.voltage_peak = run.statistics.voltage_max;
  d.current_peak = run.statistics.current_max;
  for (const LimitTrace& t : run.limits[static_cast<std::size_t>(LimitKind::kMotorCurrent)]) {
    d.current_rms = std::max(d.current_rms, t.rms);
  }
  d.simulated_time = run.simulated_time;
  return d;
}

// The RMS of |p - p_ref| over the recorded samples (one per control period in a duty run).
class ErrorRms final : public RobotSampleSink {
 public:
  void write(const RobotSample& s) override {
    sum_ += (s.pose.position - s.position_ref).squaredNorm();
    ++count_;
  }
  [[nodiscard]] double value() const {
    return count_ > 0 ? std::sqrt(sum_ / static_cast<double>(count_)) : 0.0;
  }

 private:
  double sum_{0.0};
  long count_{0};
};

// The general plant: simulate_robot() with computed torque; the tension distribution judges
// the reference at every control instant (slack_rope, tension_limit events).
DutyRun run_general_duty(const Scenario& sc) {
  DutyRun d;
  const CableRobot& robot = *sc.robot;
  const CablePlant plant = make_cable_plant(robot, sc.robot_drives);
  ErrorRms rms;
  RobotSimulationResult run;
  try {
    run = simulate_robot(robot, plant, sc.trajectory, sc.disturbance, sc.robot_settings, rms);
  } catch (const InvalidArgument& e) {
    d.status = std::string("refused: ") + e.what();
    d.failure = "duty:infeasible_reference";
    return d;
  }
  d.ran = true;
  d.status = to_string(run.status);
  d.completed = run.status == SimulationStatus::kCompleted;
  d.events = event_bits(run.events);
  d.carrier_error_max = run.position_error_max.value;
  d.carrier_error_rms = rms.value();
  d.voltage_peak = run.voltage_max;
  d.current_peak = run.current_max;
  const auto& current = run.limits[static_cast<std::size_t>(LimitKind::kMotorCurrent)];
  for (int w = 0; w < robot.num_winches(); ++w) {
    d.current_rms = std::max(d.current_rms, current[static_cast<std::size_t>(w)].rms);
  }
  d.simulated_time =
      d.completed ? sc.robot_settings.duration : run.stop_time - sc.trajectory.start_time();
  return d;
}

}  // namespace

ChoiceResult evaluate_candidate(const ChooseTask& task, const DriveCandidate& c, int threads) {
  ChoiceResult r;
  r.index = c.index;
  const std::vector<DriveTrain> drives = candidate_robot_drives(task, c);  // all alike
  const DriveTrain& d = drives[0];
  const double winches = static_cast<double>(drives.size());
  const double radius = c.drum.radius;
  const double eta = d.efficiency;
  r.gear_ratio = c.gearbox ? c.gearbox->ratio : 1.0;
  r.rope_force_per_ampere = eta * d.torque_constant / radius;
  if (d.limits.current_nominal) {
    r.rope_force_continuous = r.rope_force_per_ampere * *d.limits.current_nominal;
  }
  r.rope_speed_no_load = task.supply_voltage / d.back_emf * radius;
  r.reflected_mass = d.motor_inertia / (radius * radius);
  r.motor_mass = c.motor.mass;
  if (c.motor.mass && (!c.gearbox || c.gearbox->mass)) {
    r.drive_mass = winches * (*c.motor.mass + (c.gearbox ? *c.gearbox->mass : 0.0));
  }
  if (c.motor_price && (!c.gearbox || c.gearbox_price)) {
    r.drive_price = winches * (*c.motor_price + (c.gearbox ? *c.gearbox_price : 0.0));
  }
  // constraints first: they need no computation
  if (task.max_motor_mass) {
    if (!c.motor.mass) {
      r.failed.emplace_back("max_motor_mass: mass not in catalogue");
    } else if (*c.motor.mass > *task.max_motor_mass) {
      r.failed.emplace_back("max_motor_mass");
    }
  }
  if (task.budget) {
    if (!r.drive_price) {
      r.failed.emplace_back("budget: price not in catalogue");
    } else if (*r.drive_price > *task.budget) {
      r.failed.emplace_back("budget");
    }
  }

  // the workspace: a point counts when both ends of the payload range pass
  const std::pair<Vec3, Vec3> box = task.required_box.value_or(std::pair<Vec3, Vec3>{
      Vec3(0.0, 0.0, -task.model.box.v), Vec3(task.model.box.d, task.model.box.s, 0.0)});
  std::vector<double> payloads = {task.payload_min};
  if (task.payload_max != task.payload_min) payloads.push_back(task.payload_max);
  std::vector<char> statics, actuator;
  std::vector<std::string> reason;  // the first payload's reason a point fails
  WrenchWorkspaceResult ws;
  for (const double payload : payloads) {
    const CandidateWorkspace cw(task, c, payload, threads);
    const CableRobot& robot = cw.robot;
    const WrenchWorkspaceOptions& o = cw.options;
    const WrenchWorkspaceEvaluator evaluator(robot, o);
    ws = evaluate_wrench_workspace(robot, o);
    if (statics.empty()) {
      statics.assign(ws.points.size(), 1);
      actuator.assign(ws.points.size(), 1);
      reason.assign(ws.points.size(), "");
    }
    for (std::size_t i = 0; i < ws.points.size(); ++i) {
      const WrenchWorkspacePoint& p = ws.points[i];
      if (reason[i].empty() && !p.actuator_feasible) {
        std::string why = p.wrench_feasible
                              ? actuator_binding_text(robot, p, evaluator, o.wrench_half_widths)
                              : "static:" + binding_text(robot, p, o.wrench_half_widths);
        reason[i] = why.substr(0, why.find('@'));
      }
      statics[i] = static_cast<char>(statics[i] && p.wrench_feasible);
      actuator[i] = static_cast<char>(actuator[i] && p.actuator_feasible);
    }
  }
  const std::size_t M = static_cast<std::size_t>(ws.resolution);
  std::size_t in_box = 0, n_static = 0, n_actuator = 0;
  std::map<std::string, std::size_t> reasons;
  for (std::size_t i = 0; i < ws.points.size(); ++i) {
    const Vec3 p = ws.position(static_cast<int>(i % M), static_cast<int>((i / M) % M),
                               static_cast<int>(i / (M * M)));
    if (!inside(box, p)) continue;
    ++in_box;
    n_static += statics[i] ? 1U : 0U;
    n_actuator += actuator[i] ? 1U : 0U;
    if (!actuator[i]) ++reasons[reason[i]];
  }
  if (in_box > 0) {
    r.static_fraction = static_cast<double>(n_static) / static_cast<double>(in_box);
    r.feasible_fraction = static_cast<double>(n_actuator) / static_cast<double>(in_box);
  }
  std::size_t most = 0;
  for (const auto& [why, n] : reasons) {
    if (n > most) most = n, r.workspace_binding = why;
  }
  if (in_box == 0) {
    r.failed.emplace_back("workspace: no grid point inside the required box");
  } else if (r.feasible_fraction < task.min_fraction - 1e-12) {
    r.failed.push_back("workspace:" + r.workspace_binding);
  }

  // the duty run: the heavier payload, the task's disturbance, placed gains
  const Scenario sc = candidate_scenario(task, c);
  const DutyRun duty = task.general ? run_general_duty(sc) : run_point_mass_duty(task, sc);
  r.kp = sc.settings.controller.kp;
  r.kv = sc.settings.controller.kv;
  r.pose_kp = sc.robot_settings.controller.pose_kp;
  r.pose_kv = sc.robot_settings.controller.pose_kv;
  r.duty_status = duty.status;
  if (!duty.ran) {
    r.failed.push_back(duty.failure);
  } else {
    r.duty_events = duty.events;
    if (!duty.completed) r.failed.push_back("duty:" + r.duty_status);
    for (const Event e : kRejectingEvents) {
      if ((r.duty_events & static_cast<unsigned>(e)) != 0) {
        r.failed.push_back(std::string("duty:") +
                           event_name(std::countr_zero(static_cast<unsigned>(e))));
      }
    }
    r.carrier_error_max = duty.carrier_error_max;
    r.carrier_error_rms = duty.carrier_error_rms;
    r.voltage_peak = duty.voltage_peak;
    r.current_peak = duty.current_peak;
    r.current_rms = duty.current_rms;
    r.motor_torque_peak = c.motor.torque_constant * r.current_peak;
    r.motor_torque_rms = c.motor.torque_constant * r.current_rms;
    // the winding: the duty's RMS loss R(T) i_rms^2, R rising with the winding's temperature
    const Motor& m = c.motor;
    r.winding_temperature_max = m.winding_temperature_max;
    if (m.thermal_resistance_winding && m.thermal_resistance_housing) {
      const WindingLoss loss{m.armature_resistance * r.current_rms * r.current_rms};
      r.winding_rise_continuous =
          steady_winding_rise(loss, task.ambient_temperature,
                              *m.thermal_resistance_winding + *m.thermal_resistance_housing);
      if (m.thermal_time_constant_winding && m.thermal_time_constant_motor) {
        r.winding_rise_run =
            winding_rise_after(loss, task.ambient_temperature, *m.thermal_resistance_winding,
                               *m.thermal_resistance_housing, *m.thermal_time_constant_winding,
                               *m.thermal_time_constant_motor, duty.simulated_time);
      }
      r.thermal_runaway = !r.winding_rise_continuous;
      if (r.thermal_runaway) {
        r.failed.emplace_back("thermal:runaway");
      } else if (m.winding_temperature_max &&
                 task.ambient_temperature + *r.winding_rise_continuous >
                     *m.winding_temperature_max) {
        r.failed.emplace_back("thermal:winding_temperature");
      }
    }
  }
  r.feasible = r.failed.empty();
  r.rejected_by = r.feasible ? "" : r.failed.front();
  return r;
}

std::vector<int> rank_choices(const std::vector<ChoiceResult>& results) {
  std::vector<int> order(results.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  const auto key = [](const std::optional<double>& v) {
    return v.value_or(std::numeric_limits<double>::infinity());
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const ChoiceResult& x = results[static_cast<std::size_t>(a)];
    const ChoiceResult& y = results[static_cast<std::size_t>(b)];
    if (x.feasible != y.feasible) return x.feasible;
    if (x.feasible_fraction != y.feasible_fraction)
      return x.feasible_fraction > y.feasible_fraction;
    if (key(x.drive_mass) != key(y.drive_mass)) return key(x.drive_mass) < key(y.drive_mass);
    if (key(x.drive_price) != key(y.drive_price)) return key(x.drive_price) < key(y.drive_price);
    if (x.carrier_error_max != y.carrier_error_max) {
      return x.carrier_error_max < y.carrier_error_max;
    }
    return x.index < y.index;
  });
  return order;
}

std::vector<int> pareto_front(const std::vector<ChoiceResult>& results) {
  const auto key = [](const std::optional<double>& v) {
    return v.value_or(std::numeric_limits<double>::infinity());
  };
  std::vector<int> front;
  for (std::size_t a = 0; a < results.size(); ++a) {
    const ChoiceResult& x = results[a];
    if (!x.feasible) continue;
    bool dominated = false;
    for (std::size_t b = 0; b < results.size() && !dominated; ++b) {
      const ChoiceResult& y = results[b];
      if (b == a || !y.feasible) continue;
      const bool no_worse = y.feasible_fraction >= x.feasible_fraction &&
                            key(y.drive_mass) <= key(x.drive_mass) &&
                            key(y.drive_price) <= key(x.drive_price);
      const bool better = y.feasible_fraction > x.feasible_fraction ||
                          key(y.drive_mass) < key(x.drive_mass) ||
                          key(y.drive_price) < key(x.drive_price);
      dominated = no_worse && better;
    }
    if (!dominated) front.push_back(static_cast<int>(a));
  }
  return front;
}

}  // namespace cdpr::io
