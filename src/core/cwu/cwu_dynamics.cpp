#include "cdpr/cwu/cwu_dynamics.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include "../closed_loop_kernel.hpp"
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

  // The voltage at the motor for the controller's u (the current-limited amplifier).
  [[nodiscard]] double applied(double u, double w) const {
    return d_.current_limited(u, d_.back_emf * w);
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

// The CWU run on the closed-loop kernel (closed_loop_kernel.hpp): the PD law on theta with
// optional feedforward, the amplifier, the checks at the end of every step (boundary crossings,
// the winch's range, the limits) and the samples.
class CwuLoop {
 public:
  using State = std::array<double, kStateSize>;

  CwuLoop(const Plant& plant, ReferenceModel& ref, const CwuDynamicsSettings& settings,
          CwuDynamicsResult& result, CwuSampleSink* sink)
      : plant_(plant),
        ref_(ref),
        settings_(settings),
        c_(settings.controller),
        drive_(plant.drive()),
        bounds_(plant.kin().boundaries()),
        result_(result),
        sink_(sink),
        sum_(result.summary),
        continuous_(settings.controller.period <= 0.0) {
    const DriveLimits& l = drive_.limits;
    sum_.gear_torque.limit = l.gear_torque_peak ? l.gear_torque_peak : l.gear_torque_rated;
    sum_.motor_current.limit = l.current_peak;
    sum_.motor_speed.limit = l.motor_speed_max;
    if (l.gear_input_speed_max &&
        (!sum_.motor_speed.limit || *l.gear_input_speed_max < *sum_.motor_speed.limit)) {
      sum_.motor_speed.limit = l.gear_input_speed_max;
    }
  }

  // At rest at theta = 0; an inductive drive carries the current that holds the load.
  [[nodiscard]] State initial_state() const {
    State x{};
    if (drive_.inductance > 0.0) {
      const Local l = plant_.local(0.0);
      x[2] = settings_.load_mass * l.re * settings_.gravity / drive_.at_rest().torque_constant;
    }
    return x;
  }

  // The kernel's hooks.
  void rhs(const State& x, State& dx, double t) { plant_.rhs(x, u_at(t, x), dx); }
  void control_tick(double t, const State& x, bool last) {
    bool clipped = false;
    held_ = control(t, x, &clipped);
    if (!last) count_control(clipped);  // no period follows the last instant
  }
  void step_start(double t, const State& x) {
    // continuous control: the controller's saturation is counted once a step
    if (!continuous_ || !started_steps_) {
      started_steps_ = true;
      return;
    }
    bool clipped = false;
    held_ = control(t, x, &clipped);
    count_control(clipped);
  }
  bool step_end(double t, double h, const State& xa, const State& x) {
    ++sum_.steps;
    sum_.gear_loss_min = std::min(sum_.gear_loss_min, x[5]);
    const double tb = t + h;
    if (!std::isfinite(x[0]) || !plant_.in_range(x[0])) {
      result_.status = CwuDynamicsStatus::kOutOfRange;
      sum_.out_of_range = 1;
      result_.message = "theta = " + num(x[0]) + " rad at t = " + num(tb) +
                        " s is outside the winch range [" +
                        num(plant_.kin().geometry().theta_min()) + ", " +
                        num(plant_.kin().geometry().theta_max()) + "] rad";
      pending_ |= bit(CwuDynamicsEvent::kOutOfRange);
      held_sample_.add_events(pending_);
      return false;
    }
    if (x[0] != xa[0]) cross_boundaries(t, h, xa[0], x);
    observe(tb, x, u_at(tb, x), smp_);
    track(smp_);
    return true;
  }
  static void accepted(const State&, double) {}  // RK4 only
  void sample(double t, const State& x) {
    if (!started_) start(t, x);
    smp_.events = pending_;
    pending_ = 0;
    // held back one sample: a run that stops adds its events to the last row written
    held_sample_.push(smp_, [this](const CwuDynamicsSample& s) { release(s); });
  }
  static void stopped(internal::KernelStop, double, const State&) {}
  static bool refuses(const InvalidArgument&) { return false; }

  // The summary's totals at the last state, after the last sample went out.
  void finish(const State& x) {
    held_sample_.flush([this](const CwuDynamicsSample& s) { release(s); });
    const CwuDynamicsSample& last = last_;
    phase_.t_end = last.t;
    phase_.theta_end = last.theta;
    sum_.phases.push_back(phase_);
    sum_.theta_total = last.theta - theta_first_;
    sum_.radius_final = last.radius;
    sum_.energy_input = x[3];
    sum_.energy_dissipated = x[4];
    sum_.energy_gear_loss = x[5];
    sum_.jump_energy = jump_energy_;
  }

 private:
  void release(const CwuDynamicsSample& s) {
    last_ = s;
    if (sink_ != nullptr) {
      sink_->write(s);
    } else {
      result_.samples.push_back(s);
    }
  }

  // The first sample: the ledger's origin, the first phase.
  void start(double t0, const State& x) {
    started_ = true;
    if (continuous_) {
      bool clipped = false;
      held_ = control(t0, x, &clipped);
      count_control(clipped);
    }
    {
      const Local l = plant_.local(0.0);
      double i = 0.0, a = 0.0, di = 0.0;
      plant_.accel(x, held_, l, i, a, di);
      energy0_ = plant_.stored(x, l, i);
    }
    observe(t0, x, held_, smp_);
    track(smp_);
    sum_.radius_initial = smp_.radius;
    theta_first_ = smp_.theta;
    phase_ = CwuPhase{smp_.phase, t0, t0, 0.0, 0.0};
  }

  [[nodiscard]] double control(double t, const State& s, bool* clipped) {
    const Reference r = ref_.at(t);
    double u = c_.kp * (r.theta - s[0]) + c_.kv * (r.theta_dot - s[1]);
    if (c_.feedforward) u += ref_.feedforward_voltage(t);
    return drive_.supply_limited(u, clipped);
  }
  [[nodiscard]] double u_at(double t, const State& s) {
    return continuous_ ? control(t, s, nullptr) : held_;
  }
  void count_control(bool clipped) {
    if (clipped) {
      ++sum_.saturated_periods;
      pending_ |= bit(CwuDynamicsEvent::kVoltageSaturation);
    }
  }

  // Phases and jumps of R crossed in the step from theta_a to x[0], in the order met.
  void cross_boundaries(double t, double h, double theta_a, const State& x) {
    if (bounds_.empty()) return;
    const bool forward = x[0] > theta_a;
    const double lo = forward ? theta_a : x[0];
    const double hi = forward ? x[0] : theta_a;
    const auto above = [](double v, const WindingBoundary& w) { return v < w.theta; };
    const auto first = std::upper_bound(bounds_.begin(), bounds_.end(), lo, above);
    const auto last = std::upper_bound(bounds_.begin(), bounds_.end(), hi, above);
    const auto n = std::distance(first, last);
    for (std::ptrdiff_t k = 0; k < n; ++k) {
      const WindingBoundary& w = forward ? *(first + k) : *(last - 1 - k);
      const double tc = t + h * (w.theta - theta_a) / (x[0] - theta_a);
      phase_.t_end = tc;
      phase_.theta_end = w.theta;
      sum_.phases.push_back(phase_);
      phase_ = CwuPhase{forward ? w.after : w.before, tc, tc, w.theta, w.theta};
      if (w.jump()) {
        ++sum_.jumps;
        const double re_before = plant_.kin().effective_radius(plant_.clamp(w.theta - 1e-9));
        const double re_after = plant_.kin().effective_radius(plant_.clamp(w.theta));
        const double re_old = forward ? re_before : re_after;
        const double re_new = forward ? re_after : re_before;
        jump_energy_ +=
            0.5 * settings_.load_mass * x[1] * x[1] * (re_new * re_new - re_old * re_old);
      }
    }
  }

  // Everything at the end of a step (or the start), with the voltage held there.
  void observe(double t, const State& s, double u, CwuDynamicsSample& out) {
    const Local l = plant_.local(s[0]);
    double i = 0.0, a = 0.0, di = 0.0;
    plant_.accel(s, u, l, i, a, di);
    const Reference r = ref_.at(t);
    const double w = s[1];
    const CwuKinematics& kin = plant_.kin();
    out.t = t;
    out.y = ref_.y0() + kin.load_rise(l.s);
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
    out.force = settings_.load_mass * (settings_.gravity + y_ddot);
    out.torque = -out.force * l.re;
    out.gear_torque =
        std::abs(drive_.drum_inertia * a + out.force * l.re) / drive_.limits.belt_ratio;
    out.voltage = plant_.applied(u, w);
    out.current_limited = out.voltage != u;
    out.current = i;
    out.phase = l.s.phase;
    out.energy_residual = plant_.stored(s, l, i) - energy0_ - (s[3] - s[4]) - jump_energy_;
  }

  void track(const CwuDynamicsSample& smp) {
    sum_.theta_dot_max = std::max(sum_.theta_dot_max, std::abs(smp.theta_dot));
    sum_.torque_max = std::max(sum_.torque_max, std::abs(smp.torque));
    sum_.voltage_max = std::max(sum_.voltage_max, std::abs(smp.voltage));
    sum_.current_max = std::max(sum_.current_max, std::abs(smp.current));
    sum_.load_error_max = std::max(sum_.load_error_max, std::abs(smp.y - smp.y_ref));
    sum_.theta_error_max = std::max(sum_.theta_error_max, std::abs(smp.theta - smp.theta_ref));
    sum_.energy_residual_max = std::max(sum_.energy_residual_max, std::abs(smp.energy_residual));
    if (smp.force < 0.0) {
      ++sum_.slack_steps;
      pending_ |= bit(CwuDynamicsEvent::kSlackRope);
    }
    const auto peak = [&](CwuLimitPeak& p, double value, CwuDynamicsEvent event) {
      if (value > p.peak) {
        p.peak = value;
        p.t_peak = smp.t;
      }
      if (p.limit && value > *p.limit) {
        ++p.steps_over;
        pending_ |= bit(event);
      }
    };
    peak(sum_.gear_torque, smp.gear_torque, CwuDynamicsEvent::kTorqueLimit);
    peak(sum_.motor_current, std::abs(smp.current), CwuDynamicsEvent::kCurrentLimit);
    peak(sum_.motor_speed, std::abs(smp.theta_dot) * drive_.limits.motor_ratio,
         CwuDynamicsEvent::kSpeedLimit);
    if (smp.current_limited || (drive_.inductance > 0.0 && drive_.current_max > 0.0 &&
                                std::abs(smp.current) > drive_.current_max * (1 + 1e-9))) {
      ++sum_.current_limited;
      pending_ |= bit(CwuDynamicsEvent::kCurrentSaturation);
    }
  }

  const Plant& plant_;
  ReferenceModel& ref_;
  const CwuDynamicsSettings& settings_;
  const CwuControllerSettings& c_;
  const DriveTrain& drive_;
  const std::vector<WindingBoundary>& bounds_;
  CwuDynamicsResult& result_;
  CwuSampleSink* sink_;  ///< null: the samples go to result_
  CwuDynamicsSummary& sum_;
  bool continuous_;
  bool started_{false};  ///< the first sample was taken
  double theta_first_{0.0};
  internal::HeldSample<CwuDynamicsSample> held_sample_;
  CwuDynamicsSample last_;  ///< the last sample released
  bool started_steps_{false};
  double held_{0.0};  ///< the controller's voltage over the current period [V]
  double energy0_{0.0};
  double jump_energy_{0.0};
  unsigned pending_{0};  ///< events since the last sample
  CwuDynamicsSample smp_;
  CwuPhase phase_;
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
  if (s.controller.period > 0.0) {
    const double ratio = s.output_period / s.controller.period;
    if (!(ratio >= 1.0 - 1e-9 && std::abs(ratio - std::round(ratio)) < 1e-9)) {
      fail("output period " + num(s.output_period) +
           " s must be a whole multiple of the control period " + num(s.controller.period) + " s");
    }
  }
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
    case CwuDynamicsStatus::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

CwuDynamicsResult simulate_cwu(const WinchGeometry& geometry, const DriveTrain& drive,
                               const Trajectory& trajectory, const CwuDynamicsSettings& settings,
                               const CwuRunHooks& hooks) {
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
  CwuLoop loop(plant, ref, settings, result, hooks.sink);
  const double t0 = trajectory.start_time();
  internal::KernelGrid grid;
  grid.t0 = t0;
  grid.duration = settings.run_duration(trajectory);
  grid.control_period = settings.controller.period;
  grid.output_period = settings.output_period;
  grid.integrator.kind = IntegratorKind::kRk4;
  grid.integrator.step = settings.step;
  if (hooks.sink == nullptr) {
    // a hint only (at most 1 M rows ahead): a run of any length fills the vector as it goes
    const double samples =
        grid.duration / std::max(settings.output_period, settings.controller.period);
    result.samples.reserve(static_cast<std::size_t>(std::min(samples + 3, 1e6)));
  }
  State x = loop.initial_state();
  const internal::KernelOutcome run = internal::run_closed_loop(loop, x, grid, hooks.stop);
  if (run.stop == internal::KernelStop::kBlowUp) {
    result.status = CwuDynamicsStatus::kOutOfRange;
    result.summary.out_of_range = 1;
    result.stop_time = run.stop_time;
    result.message =
        "the state blew up (not finite, or beyond 1e6) in the control period after t = " +
        num(run.stop_time) + " s";
  } else if (run.stop == internal::KernelStop::kInterrupted) {
    result.status = CwuDynamicsStatus::kInterrupted;
    result.stop_time = run.stop_time;
    result.message = "interrupted at t = " + num(run.stop_time) + " s";
  } else if (run.stop == internal::KernelStop::kRefused) {
    result.stop_time = run.stop_time;
  }
  loop.finish(x);
  result.summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace cdpr
