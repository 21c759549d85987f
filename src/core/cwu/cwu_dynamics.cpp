#include "cdpr/cwu/cwu_dynamics.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include "cdpr/error.hpp"

namespace cdpr {
namespace {

constexpr double kDerivativeStep = 1e-6;  // h of the R_eff,theta difference [rad]
constexpr double kFeedforwardDt = 1e-4;   // central difference of i_ff in time [s]

std::string num(double x) {
  std::ostringstream out;
  out.precision(6);
  out << x;
  return out.str();
}

[[noreturn]] void fail(const std::string& what) { throw InvalidArgument("simulate_cwu: " + what); }

unsigned bit(CwuDynamicsEvent e) { return static_cast<unsigned>(e); }

// theta, theta', i, E_in, E_diss, E_gear (a part of E_diss)
constexpr std::size_t kStateSize = 6;
using State = std::array<double, kStateSize>;

// The winch + load + drive, evaluated at one angle.
struct Local {
  WinchState s;
  double re{0.0};   // R_eff [m]
  double dre{0.0};  // dR_eff/dtheta [m/rad]
};

class Plant {
 public:
  Plant(const CwuKinematics& kin, const DriveTrain& drive, double mass, double gravity)
      : kin_(kin), d_(drive), m_(mass), g_(gravity) {
    lo_ = kin.geometry().theta_min();
    hi_ = kin.geometry().theta_max();
    for (const WindingBoundary& b : kin.boundaries()) {
      if (b.jump()) jumps_.push_back(b.theta);
    }
  }

  [[nodiscard]] double clamp(double theta) const { return std::clamp(theta, lo_, hi_); }
  [[nodiscard]] bool in_range(double theta) const {
    return theta >= lo_ - 1e-9 && theta <= hi_ + 1e-9;
  }
  [[nodiscard]] const std::vector<double>& jumps() const { return jumps_; }

  // A jump with a < theta_j <= b.
  [[nodiscard]] bool jump_in(double a, double b) const {
    const auto it = std::upper_bound(jumps_.begin(), jumps_.end(), a);
    return it != jumps_.end() && *it <= b;
  }

  [[nodiscard]] Local local(double theta) const {
    Local out;
    const double th = clamp(theta);
    out.s = kin_.geometry().evaluate(th);
    out.re = kin_.effective_radius(out.s);
    const double h = kDerivativeStep;
    const bool up_ok = th + h <= hi_ && !jump_in(th, th + h);
    const bool down_ok = th - h >= lo_ && !jump_in(th - h, th);
    if (up_ok && down_ok) {
      out.dre = (kin_.effective_radius(th + h) - kin_.effective_radius(th - h)) / (2 * h);
    } else if (up_ok) {
      out.dre = (kin_.effective_radius(th + h) - out.re) / h;
    } else if (down_ok) {
      out.dre = (out.re - kin_.effective_radius(th - h)) / h;
    }
    return out;
  }

  // The voltage at the motor for the controller's u: an L = 0 amplifier with a current limit
  // keeps |i| = |u - k_e theta'| / R <= i_max at all times (its current loop is much faster than
  // the controller's period); the supply limit still wins when the back-EMF alone exceeds it.
  [[nodiscard]] double applied(double u, double w) const {
    if (!(d_.current_max > 0.0 && d_.inductance == 0.0)) return u;
    const double emf = d_.back_emf * w;
    const double band = d_.resistance * d_.current_max;
    if (u >= emf - band && u <= emf + band) return u;
    return std::clamp(std::clamp(u, emf - band, emf + band), -d_.voltage_max, d_.voltage_max);
  }

  // theta'' and the current for state x and controller voltage u (applied() to it), with the
  // gear loss power of the mesh factor that agrees with the mesh power (solve_mesh_factors).
  void accel(const State& x, double u_ctrl, const Local& l, double& current, double& theta_ddot,
             double& current_rate, double* gear_loss = nullptr) const {
    const double w = x[1];
    const double u = applied(u_ctrl, w);
    if (d_.inductance > 0.0) {
      current = x[2];
      current_rate = (u - d_.resistance * current - d_.back_emf * w) / d_.inductance;
    } else {
      current = (u - d_.back_emf * w) / d_.resistance;
      current_rate = 0.0;
    }
    const double load = m_ * l.re * (g_ + l.dre * w * w);
    const double load_inertia = m_ * l.re * l.re;
    std::array<double, 1> e{}, power{};
    (void)solve_mesh_factors(std::array<const DriveTrain*, 1>{&d_}, e, power,
                             [&](const std::array<double, 1>& f, std::array<double, 1>& p) {
                               const LumpedDrive d = d_.lumped(f[0]);
                               theta_ddot = (d.torque_constant * current - d.damping * w - load) /
                                            (d.inertia + load_inertia);
                               // tau_out = I_d theta'' + the load's torque, times theta'
                               p[0] = ((d_.drum_inertia + load_inertia) * theta_ddot + load) * w;
                             });
    if (gear_loss) *gear_loss = DriveTrain::gear_loss(power[0], e[0]);
  }

  void rhs(const State& x, double u, State& dx) const {
    const Local l = local(x[0]);
    double i = 0.0, a = 0.0, di = 0.0, gear = 0.0;
    accel(x, u, l, i, a, di, &gear);
    const double w = x[1];
    dx[0] = w;
    dx[1] = a;
    dx[2] = di;
    dx[3] = applied(u, w) * i;
    // datasheet k_e and k_t differ by a few %: (k_e - k_t) i theta' leaves the ledger there
    dx[4] = d_.resistance * i * i + d_.motor_damping * w * w + gear +
            (d_.back_emf - d_.torque_constant) * i * w;
    dx[5] = gear;
  }

  // Stored energy E (the potential relative to theta = 0).
  [[nodiscard]] double stored(const State& x, const Local& l, double current) const {
    const double w = x[1];
    const double yd = l.re * w;
    return 0.5 * d_.total_inertia() * w * w + 0.5 * m_ * yd * yd + m_ * g_ * kin_.load_rise(l.s) +
           0.5 * d_.inductance * current * current;
  }

  [[nodiscard]] const CwuKinematics& kin() const { return kin_; }
  [[nodiscard]] const DriveTrain& drive() const { return d_; }
  [[nodiscard]] double mass() const { return m_; }
  [[nodiscard]] double gravity() const { return g_; }

 private:
  const CwuKinematics& kin_;
  const DriveTrain& d_;
  double m_;
  double g_;
  double lo_{0.0};
  double hi_{0.0};
  std::vector<double> jumps_;
};

// The reference (CWUSOFT part 1) at time t, by inversion of G, with the inverse model.
struct Reference {
  double y{0.0};
  double theta{0.0};
  double theta_dot{0.0};
  double current{0.0};  // i_ff (without L di/dt)
};

class ReferenceModel {
 public:
  ReferenceModel(const Plant& plant, const Trajectory& trajectory)
      : plant_(plant), traj_(trajectory) {
    y0_ = traj_.sample(traj_.start_time()).position.y();
  }

  [[nodiscard]] double y0() const { return y0_; }

  Reference at(double t) {
    const TrajectorySample s = traj_.sample(t);
    Reference r;
    r.y = s.position.y();
    WinchState ws;
    const CwuSolution sol = plant_.kin().theta_for_rise(r.y - y0_, guess_, ws);
    r.theta = sol.theta;
    guess_ = sol.theta;
    const Local l = plant_.local(sol.theta);
    r.theta_dot = s.velocity.y() / l.re;
    const double theta_ddot = (s.acceleration.y() - l.dre * r.theta_dot * r.theta_dot) / l.re;
    const DriveTrain& drive = plant_.drive();
    const double m = plant_.mass();
    const double load = m * l.re * (plant_.gravity() + l.dre * r.theta_dot * r.theta_dot);
    const double load_inertia = m * l.re * l.re;
    // the motion fixes the mesh power, hence the mesh factor
    const double power = ((drive.drum_inertia + load_inertia) * theta_ddot + load) * r.theta_dot;
    const LumpedDrive d = drive.lumped(drive.mesh_factor(power));
    r.current = ((d.inertia + load_inertia) * theta_ddot + d.damping * r.theta_dot + load) /
                d.torque_constant;
    return r;
  }

  [[nodiscard]] double feedforward_voltage(double t) {
    const double keep = guess_;
    const Reference r = at(t);
    const DriveTrain& d = plant_.drive();
    double u = d.resistance * r.current + d.back_emf * r.theta_dot;
    if (d.inductance > 0.0) {
      const double ia = at(t - kFeedforwardDt).current;
      const double ib = at(t + kFeedforwardDt).current;
      u += d.inductance * (ib - ia) / (2 * kFeedforwardDt);
    }
    guess_ = keep;
    return u;
  }

 private:
  const Plant& plant_;
  const Trajectory& traj_;
  double y0_{0.0};
  double guess_{0.0};
};

void validate(const DriveTrain& d, const CwuDynamicsSettings& s) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(s.load_mass)) fail("load mass must be > 0 kg, got " + num(s.load_mass));
  if (!std::isfinite(s.gravity)) fail("gravity must be finite, got " + num(s.gravity));
  if (!positive(s.controller.kp)) {
    fail("controller kp must be > 0 V/rad, got " + num(s.controller.kp) +
         " (a zero gain leaves the motor uncontrolled)");
  }
  if (!std::isfinite(s.controller.kv) || s.controller.kv < 0.0) {
    fail("controller kv must be >= 0 V s/rad, got " + num(s.controller.kv));
  }
  if (!std::isfinite(s.controller.period) || s.controller.period < 0.0) {
    fail("controller period must be >= 0 s, got " + num(s.controller.period));
  }
  if (!positive(s.step)) fail("integrator step must be > 0 s, got " + num(s.step));
  if (s.controller.period > 0.0 && s.step > s.controller.period * (1 + 1e-12)) {
    fail("integrator step " + num(s.step) + " s must not exceed the control period " +
         num(s.controller.period) + " s");
  }
  if (!positive(s.output_period)) fail("output period must be > 0 s, got " + num(s.output_period));
  if (!std::isfinite(s.duration) || s.duration < 0.0) {
    fail("duration must be >= 0 s, got " + num(s.duration));
  }
  if (!positive(d.resistance)) fail("drive resistance must be > 0 ohm, got " + num(d.resistance));
  if (!positive(d.torque_constant)) {
    fail("drive torque constant must be > 0 N m/A, got " + num(d.torque_constant));
  }
  if (!positive(d.total_inertia())) {
    fail("drive inertia must be > 0 kg m^2, got " + num(d.total_inertia()));
  }
  if (!positive(d.voltage_max)) fail("drive voltage_max must be > 0 V, got " + num(d.voltage_max));
  if (!(d.efficiency > 0.0 && d.efficiency <= 1.0)) {
    fail("drive efficiency must be in (0, 1], got " + num(d.efficiency));
  }
  if (!std::isfinite(d.inductance) || d.inductance < 0.0) {
    fail("drive inductance must be >= 0 H, got " + num(d.inductance));
  }
}

}  // namespace

std::string to_string(CwuDynamicsStatus status) {
  switch (status) {
    case CwuDynamicsStatus::kCompleted:
      return "completed";
    case CwuDynamicsStatus::kOutOfRange:
      return "out_of_range";
  }
  return "unknown";
}

CwuDynamicsResult simulate_cwu(const WinchGeometry& geometry, const DriveTrain& drive,
                               const Trajectory& trajectory, const CwuDynamicsSettings& settings) {
  const auto wall_start = std::chrono::steady_clock::now();
  validate(drive, settings);
  CwuDynamicsResult result;
  result.form = settings.form;

  // CWUSOFT part 1: the reference kinematics.
  CwuSettings ks;
  ks.form = settings.form;
  ks.output_period = settings.output_period;
  ks.load_mass = settings.load_mass;
  ks.gravity = settings.gravity;
  result.reference = cwu_kinematics(geometry, trajectory, ks);
  if (result.reference.status != CwuStatus::kCompleted) {
    result.status = CwuDynamicsStatus::kOutOfRange;
    result.message = "reference kinematics: " + to_string(result.reference.status) +
                     (result.reference.message.empty() ? "" : ": " + result.reference.message);
    return result;
  }

  const CwuKinematics kin(geometry, settings.form);
  const Plant plant(kin, drive, settings.load_mass, settings.gravity);
  ReferenceModel ref(plant, trajectory);
  const CwuControllerSettings& c = settings.controller;

  // Time grid: the step divides the control period; output every n_out steps.
  const double t0 = trajectory.start_time();
  const double span =
      settings.duration > 0.0 ? settings.duration : trajectory.end_time() - trajectory.start_time();
  long per_control = 1;
  double h = settings.step;
  if (c.period > 0.0) {
    per_control = std::max(1L, static_cast<long>(std::ceil(c.period / settings.step - 1e-9)));
    h = c.period / static_cast<double>(per_control);
  }
  const long n_out = std::max(1L, std::lround(settings.output_period / h));
  const long n_steps = std::max(1L, std::lround(span / h));
  result.samples.reserve(static_cast<std::size_t>(n_steps / n_out + 2));

  State x{};
  {
    const Local l = plant.local(0.0);
    if (drive.inductance > 0.0) {
      x[2] = settings.load_mass * l.re * settings.gravity / drive.at_rest().torque_constant;
    }
  }
  const auto control = [&](double t, const State& s, bool* clipped) {
    const Reference r = ref.at(t);
    double u = c.kp * (r.theta - s[0]) + c.kv * (r.theta_dot - s[1]);
    if (c.feedforward) u += ref.feedforward_voltage(t);
    if (std::abs(u) > drive.voltage_max) {
      u = std::copysign(drive.voltage_max, u);
      if (clipped) *clipped = true;
    }
    return u;
  };

  CwuDynamicsSummary& sum = result.summary;
  {
    const DriveLimits& l = drive.limits;
    sum.gear_torque.limit = l.gear_torque_peak ? l.gear_torque_peak : l.gear_torque_rated;
    sum.motor_current.limit = l.current_peak;
    sum.motor_speed.limit = l.motor_speed_max;
    if (l.gear_input_speed_max &&
        (!sum.motor_speed.limit || *l.gear_input_speed_max < *sum.motor_speed.limit)) {
      sum.motor_speed.limit = l.gear_input_speed_max;
    }
  }
  double energy0 = 0.0;
  double jump_energy = 0.0;
  unsigned pending = 0;

  // Everything at the end of a step (or the start), with the voltage held there.
  const auto observe = [&](double t, const State& s, double u, CwuDynamicsSample& out) {
    const Local l = plant.local(s[0]);
    double i = 0.0, a = 0.0, di = 0.0;
    plant.accel(s, u, l, i, a, di);
    const Reference r = ref.at(t);
    const double w = s[1];
    out.t = t;
    out.y = ref.y0() + kin.load_rise(l.s);
    out.y_ref = r.y;
    out.y_dot = l.re * w;
    out.theta = s[0];
    out.theta_ref = r.theta;
    out.theta_dot = w;
    out.theta_dot_ref = r.theta_dot;
    out.radius = l.s.radius;
    out.radius_dot = l.s.dradius_dtheta * w;
    out.effective_radius = l.re;
    out.l_w = l.s.l_w;
    out.l_w_dot = l.s.dl_w_dtheta * w;
    out.gamma = l.s.gamma;
    out.gamma_dot = l.s.dgamma_dtheta * w;
    out.c_theta = l.s.c_theta;
    const double y_ddot = l.re * a + l.dre * w * w;
    out.force = settings.load_mass * (settings.gravity + y_ddot);
    out.torque = -out.force * l.re;
    out.gear_torque = std::abs(drive.drum_inertia * a + out.force * l.re) / drive.limits.belt_ratio;
    out.voltage = plant.applied(u, w);
    out.current_limited = out.voltage != u;
    out.current = i;
    out.phase = l.s.phase;
    out.energy_residual = plant.stored(s, l, i) - energy0 - (s[3] - s[4]) - jump_energy;
  };

  const auto track = [&](const CwuDynamicsSample& smp) {
    sum.theta_dot_max = std::max(sum.theta_dot_max, std::abs(smp.theta_dot));
    sum.torque_max = std::max(sum.torque_max, std::abs(smp.torque));
    sum.voltage_max = std::max(sum.voltage_max, std::abs(smp.voltage));
    sum.current_max = std::max(sum.current_max, std::abs(smp.current));
    sum.load_error_max = std::max(sum.load_error_max, std::abs(smp.y - smp.y_ref));
    sum.theta_error_max = std::max(sum.theta_error_max, std::abs(smp.theta - smp.theta_ref));
    sum.energy_residual_max = std::max(sum.energy_residual_max, std::abs(smp.energy_residual));
    if (smp.force < 0.0) {
      ++sum.slack_steps;
      pending |= bit(CwuDynamicsEvent::kSlackRope);
    }
    const auto peak = [&](CwuLimitPeak& p, double value, CwuDynamicsEvent event) {
      if (value > p.peak) {
        p.peak = value;
        p.t_peak = smp.t;
      }
      if (p.limit && value > *p.limit) {
        ++p.steps_over;
        pending |= bit(event);
      }
    };
    peak(sum.gear_torque, smp.gear_torque, CwuDynamicsEvent::kTorqueLimit);
    peak(sum.motor_current, std::abs(smp.current), CwuDynamicsEvent::kCurrentLimit);
    peak(sum.motor_speed, std::abs(smp.theta_dot) * drive.limits.motor_ratio,
         CwuDynamicsEvent::kSpeedLimit);
    if (smp.current_limited || (drive.inductance > 0.0 && drive.current_max > 0.0 &&
                                std::abs(smp.current) > drive.current_max * (1 + 1e-9))) {
      ++sum.current_limited;
      pending |= bit(CwuDynamicsEvent::kCurrentSaturation);
    }
  };
  const auto count_control = [&](bool clip) {
    if (clip) {
      ++sum.saturated_periods;
      pending |= bit(CwuDynamicsEvent::kVoltageSaturation);
    }
  };

  bool clipped = false;
  double held = control(t0, x, &clipped);
  {
    const Local l = plant.local(0.0);
    double i = 0.0, a = 0.0, di = 0.0;
    plant.accel(x, held, l, i, a, di);
    energy0 = plant.stored(x, l, i);
  }
  count_control(clipped);
  CwuDynamicsSample smp;
  observe(t0, x, held, smp);
  track(smp);
  smp.events = pending;
  pending = 0;
  result.samples.push_back(smp);
  sum.radius_initial = smp.radius;
  CwuPhase phase{smp.phase, t0, t0, 0.0, 0.0};
  const std::vector<WindingBoundary>& bounds = kin.boundaries();

  const bool continuous = c.period <= 0.0;
  const auto u_at = [&](double t, const State& s) {
    if (!continuous) return held;
    return control(t, s, nullptr);
  };

  State k1, k2, k3, k4, tmp;
  for (long n = 0; n < n_steps; ++n) {
    const double t = t0 + static_cast<double>(n) * h;
    if (n > 0 && (continuous || n % per_control == 0)) {
      clipped = false;
      held = control(t, x, &clipped);
      count_control(clipped);
    }
    const State xa = x;
    plant.rhs(x, u_at(t, x), k1);
    for (std::size_t j = 0; j < kStateSize; ++j) tmp[j] = x[j] + 0.5 * h * k1[j];
    plant.rhs(tmp, u_at(t + 0.5 * h, tmp), k2);
    for (std::size_t j = 0; j < kStateSize; ++j) tmp[j] = x[j] + 0.5 * h * k2[j];
    plant.rhs(tmp, u_at(t + 0.5 * h, tmp), k3);
    for (std::size_t j = 0; j < kStateSize; ++j) tmp[j] = x[j] + h * k3[j];
    plant.rhs(tmp, u_at(t + h, tmp), k4);
    for (std::size_t j = 0; j < kStateSize; ++j) {
      x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    }
    ++sum.steps;
    sum.gear_loss_min = std::min(sum.gear_loss_min, x[5]);
    const double tb = t + h;
    if (!std::isfinite(x[0]) || !plant.in_range(x[0])) {
      result.status = CwuDynamicsStatus::kOutOfRange;
      sum.out_of_range = 1;
      result.message = "theta = " + num(x[0]) + " rad at t = " + num(tb) +
                       " s is outside the winch range [" + num(geometry.theta_min()) + ", " +
                       num(geometry.theta_max()) + "] rad";
      pending |= bit(CwuDynamicsEvent::kOutOfRange);
      if (!result.samples.empty()) result.samples.back().events |= pending;
      break;
    }
    // Boundary crossings: phases and jumps.
    if (x[0] != xa[0] && !bounds.empty()) {
      const bool forward = x[0] > xa[0];
      const double lo = forward ? xa[0] : x[0];
      const double hi = forward ? x[0] : xa[0];
      auto first = std::upper_bound(bounds.begin(), bounds.end(), lo,
                                    [](double v, const WindingBoundary& w) { return v < w.theta; });
      auto last = std::upper_bound(bounds.begin(), bounds.end(), hi,
                                   [](double v, const WindingBoundary& w) { return v < w.theta; });
      std::vector<const WindingBoundary*> crossed;
      for (auto it = first; it != last; ++it) crossed.push_back(&*it);
      if (!forward) std::reverse(crossed.begin(), crossed.end());
      for (const WindingBoundary* w : crossed) {
        const double tc = t + h * (w->theta - xa[0]) / (x[0] - xa[0]);
        phase.t_end = tc;
        phase.theta_end = w->theta;
        sum.phases.push_back(phase);
        phase = CwuPhase{forward ? w->after : w->before, tc, tc, w->theta, w->theta};
        if (w->jump()) {
          ++sum.jumps;
          const double re_before = kin.effective_radius(plant.clamp(w->theta - 1e-9));
          const double re_after = kin.effective_radius(plant.clamp(w->theta));
          const double re_old = forward ? re_before : re_after;
          const double re_new = forward ? re_after : re_before;
          jump_energy +=
              0.5 * settings.load_mass * x[1] * x[1] * (re_new * re_new - re_old * re_old);
        }
      }
    }
    observe(tb, x, continuous ? u_at(tb, x) : held, smp);
    track(smp);
    if ((n + 1) % n_out == 0 || n + 1 == n_steps) {
      smp.events = pending;
      pending = 0;
      result.samples.push_back(smp);
    }
  }
  const CwuDynamicsSample& last = result.samples.back();
  phase.t_end = last.t;
  phase.theta_end = last.theta;
  sum.phases.push_back(phase);
  sum.theta_total = last.theta - result.samples.front().theta;
  sum.radius_final = last.radius;
  sum.energy_input = x[3];
  sum.energy_dissipated = x[4];
  sum.energy_gear_loss = x[5];
  sum.jump_energy = jump_energy;
  sum.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace cdpr
