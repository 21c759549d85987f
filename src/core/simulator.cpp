#include "cdpr/sim/simulator.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <Eigen/Dense>

#include "cdpr/error.hpp"
#include "cdpr/kinematics/inverse_kinematics.hpp"
#include "cdpr/kinematics/workspace.hpp"
#include "cdpr/statics/statics.hpp"
#include "closed_loop_kernel.hpp"
#include "limit_monitor.hpp"
#include "number_text.hpp"

namespace cdpr {

const char* to_string(SimulationStatus status) {
  switch (status) {
    case SimulationStatus::kCompleted:
      return "completed";
    case SimulationStatus::kBlowUp:
      return "blow_up";
    case SimulationStatus::kOutOfRope:
      return "out_of_rope";
    case SimulationStatus::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}
const char* to_string(InitialState state) noexcept {
  return state == InitialState::kEquilibrium ? "equilibrium" : "rest_at_reference";
}

std::optional<InitialState> initial_state_from_string(std::string_view text) noexcept {
  if (text == "equilibrium") return InitialState::kEquilibrium;
  if (text == "rest_at_reference") return InitialState::kRestAtReference;
  return std::nullopt;
}

namespace {

// Integrated state: p (0-2), p' (3-5), i (6-8), input energy (9), dissipated energy (10), the
// gear loss energy of each mesh (11-13, a part of 10) and the energy meshes created (14: the
// integral of their negative losses, 0 for passive meshes).
constexpr std::size_t kStateSize = 15;
using State = std::array<double, kStateSize>;

DynamicsState unpack(const State& x) {
  DynamicsState s;
  s.position = Vec3(x[0], x[1], x[2]);
  s.velocity = Vec3(x[3], x[4], x[5]);
  s.current = Vec3(x[6], x[7], x[8]);
  return s;
}

unsigned bit(Event e) { return static_cast<unsigned>(e); }

// The message is built only on failure: validation runs on every simulate() call.
template <typename Message>
void require(bool ok, Message&& message) {
  if (!ok) throw InvalidArgument(std::string(message()));
}

// The closed loop: controller, right-hand side and per-sample bookkeeping. Holds only references
// and fixed-size scratch, so the step loop does not allocate.
class ClosedLoop {
 public:
  using State = std::array<double, kStateSize>;

  ClosedLoop(const RobotModel& model, const DriveTrains& drives, const Trajectory& trajectory,
             const Disturbance& disturbance, const SimulationSettings& settings,
             SimulationResult& result, SampleSink* sink, ReferenceSource* source)
      : result_(result),
        sink_(sink),
        source_(source),
        model_(model),
        drives_(drives),
        trajectory_(trajectory),
        disturbance_(disturbance),
        settings_(settings),
        limits_(drives, kNumWinches, settings.output_period, settings.ambient_temperature) {
    for (const auto& d : drives_) {
      any_inductance_ = any_inductance_ || d.inductance > 0.0;
      any_current_limit_ = any_current_limit_ || (d.inductance == 0.0 && d.current_max > 0.0);
    }
  }

  // The actuator limits on the dynamics in scratch_, i.e. at the state of time t: called at
  // every integration step and recorded sample (LimitMonitor). A stretch over a limit sets its
  // event bit for the next recorded sample.
  void check_limits(double t) {
    limits_.check(t, [this](LimitKind kind, int i) {
      return internal::limit_quantity(kind, drives_[static_cast<std::size_t>(i)],
                                      scratch_.torques(i), scratch_.winch_accel(i),
                                      scratch_.current(i), scratch_.winch_rates(i));
    });
  }

  // The reference at t: the run's ReferenceSource, else the trajectory.
  [[nodiscard]] TrajectorySample reference(double t) const {
    return source_ != nullptr ? source_->sample(t) : trajectory_.sample(t);
  }

  // The disturbance at t, remembered for the last instant asked: RK4's two middle stages share
  // theirs, and a recorded sample's is its step's (a quarter of the sin() calls).
  Vec3 force_at(double t) {
    if (!have_force_ || t != force_t_) {
      force_ = disturbance_.force(t);
      force_t_ = t;
      have_force_ = true;
    }
    return force_;
  }

  // Run tensions without the rig's loop tensions: what tension_feasibility() takes.
  RunVector minimum_norm_tensions_of(const RunVector& tensions) const {
    return model_.num_loops() > 0 ? RunVector(tensions - model_.loop_tensions()) : tensions;
  }

  // observe() at a state the right-hand side has not just evaluated (adaptive steps).
  void observe_at(const State& x, double t) {
    const DynamicsState s = unpack(x);
    const Vec3 u = continuous_ ? control(t, s, nullptr) : held_voltage;
    (void)dynamics(s, u, force_at(t), nullptr);
    observe(t, x);
  }

  // Every check of a step point, on the dynamics in scratch_ (the state x at time t): the
  // actuator limits, every event with its first crossing, and the run's extrema. A recorded
  // sample is flagged with what any step point since the previous sample held.
  void observe(double t, const State& x) {
    check_limits(t);
    if (observed_any_ && t <= observed_t_) return;  // the same instant again (a sample)
    const double dt = observed_any_ ? t - observed_t_ : 0.0;
    RunStatistics& st = statistics_;
    ++st.step_points;
    error_sq_time_ += last_error_ * last_error_ * dt;
    const DynamicsState s = unpack(x);
    if (source_ != nullptr) source_->observe(t, s.position, s.velocity);
    const TrajectorySample ref = reference(t);
    const double error = (s.position - ref.position).norm();
    if (error > st.carrier_error_max) {
      st.carrier_error_max = error;
      st.t_carrier_error_max = t;
    }
    last_error_ = error;
    const Vec3 angles_ref = inverse_kinematics(model_, ref.position).winch_angles;
    st.motor_error_max =
        std::max(st.motor_error_max, (scratch_.winch_angles - angles_ref).cwiseAbs().maxCoeff());
    st.voltage_max = std::max(st.voltage_max, last_applied_.cwiseAbs().maxCoeff());
    st.current_max = std::max(st.current_max, scratch_.current.cwiseAbs().maxCoeff());
    const double t_least = scratch_.tensions.minCoeff();
    const double t_most = scratch_.tensions.maxCoeff();
    if (t_least < st.tension_min) {
      st.tension_min = t_least;
      st.t_tension_min = t;
    }
    if (t_most > st.tension_max) {
      st.tension_max = t_most;
      st.t_tension_max = t;
    }
    const double residual =
        stored_energy(model_, drives_, s, scratch_.winch_rates) - energy0_ - (x[9] - x[10]);
    st.energy_residual_max = std::max(st.energy_residual_max, std::abs(residual));
    residual_ = residual;
    gear_loss_min_ = std::min({gear_loss_min_, x[11], x[12], x[13]});
    feasibility_ = tension_feasibility(model_, minimum_norm_tensions_of(scratch_.tensions));
    st.tension_margin_min = std::min(st.tension_margin_min, feasibility_.margin);
    st.loop_lower = st.loop_lower.cwiseMax(feasibility_.lower);
    st.loop_upper = st.loop_upper.cwiseMin(feasibility_.upper);

    // this point's events, with the margins that locate where they began
    unsigned bits = tick_flags_ | limits_.bits();
    tick_flags_ = 0;
    std::array<double, kNumEventKinds> margin;
    margin.fill(std::numeric_limits<double>::quiet_NaN());
    const auto index = [](Event e) { return static_cast<std::size_t>(std::countr_zero(bit(e))); };
    margin[index(Event::kSlackRope)] = t_least - model_.spec().min_tension;
    if (t_least < model_.spec().min_tension) bits |= bit(Event::kSlackRope);
    const double rated = model_.spec().max_tension;
    margin[index(Event::kTensionLimit)] = 1.0 - t_most / rated;
    if (t_most > rated) bits |= bit(Event::kTensionLimit);
    if (continuous_) (void)control(t, s, &bits);
    if (last_limited_) bits |= bit(Event::kCurrentSaturation);
    for (int i = 0; i < kNumWinches; ++i) {
      const DriveTrain& d = drives_[static_cast<std::size_t>(i)];
      if (d.current_max > 0.0 && std::abs(scratch_.current(i)) > d.current_max * (1 + 1e-9)) {
        bits |= bit(Event::kCurrentSaturation);
      }
    }
    if (!inside_box(model_, s.position) || s.position.z() >= model_.anchor_plane_z()) {
      bits |= bit(Event::kLeftWorkspace);
    }
    const double hadamard = hadamard_ratio(scratch_.jacobian);
    margin[index(Event::kSingularJacobian)] = hadamard - kSingularHadamardRatio;
    if (hadamard < kSingularHadamardRatio) bits |= bit(Event::kSingularJacobian);
    for (int k = 0; k < kNumLimitKinds; ++k) {
      margin[static_cast<std::size_t>(std::countr_zero(limits_.event_bit(k)))] = limits_.margin(k);
    }
    for (std::size_t e = 0; e < kNumEventKinds; ++e) {
      const unsigned b = 1U << e;
      EventTrace& trace = events_[e];
      if (last_bits_ & b) trace.time += dt;
      if (bits & b) {
        ++trace.steps;
        if (!(last_bits_ & b)) {
          ++trace.intervals;
          if (std::isnan(trace.t_first)) {
            // linear interpolation of the margin between the two step points
            const double m0 = last_margin_[e], m1 = margin[e];
            trace.t_first =
                observed_any_ && m0 >= 0.0 && m1 < 0.0 ? observed_t_ + dt * m0 / (m0 - m1) : t;
          }
        }
      }
    }
    last_margin_ = margin;
    last_bits_ = bits;
    sample_bits_ |= bits;
    observed_t_ = t;
    observed_any_ = true;
  }

  // An event the step loop finds itself (a blow-up at the tick starting at t).
  void flag(Event e, double t) {
    EventTrace& trace = events_[static_cast<std::size_t>(std::countr_zero(bit(e)))];
    ++trace.steps;
    ++trace.intervals;
    if (std::isnan(trace.t_first)) trace.t_first = t;
    sample_bits_ |= bit(e);
  }

  // Flags of the amplifier at a control tick t (voltage saturation), counted at its step point;
  // when that point was already seen (it closed the previous tick), they are added to it.
  void add_tick_flags(unsigned flags, double t) {
    if (!(observed_any_ && t <= observed_t_)) {
      tick_flags_ |= flags;
      return;
    }
    for (std::size_t e = 0; e < kNumEventKinds; ++e) {
      const unsigned b = 1U << e;
      if (!(flags & b) || (last_bits_ & b)) continue;
      EventTrace& trace = events_[e];
      ++trace.steps;
      ++trace.intervals;
      if (std::isnan(trace.t_first)) trace.t_first = t;
    }
    last_bits_ |= flags;
    sample_bits_ |= flags;
  }

  void start(double t0, double energy0) {
    limits_.start(t0);
    energy0_ = energy0;
    statistics_.loop_lower =
        LoopVector::Constant(model_.num_loops(), -std::numeric_limits<double>::infinity());
    statistics_.loop_upper =
        LoopVector::Constant(model_.num_loops(), std::numeric_limits<double>::infinity());
  }

  // The run's statistics, RMS over [t0, last point].
  void finish(double t0, SimulationResult& result) {
    result.limits = limits_.finish(t0);
    result.windings = limits_.windings();
    RunStatistics st = statistics_;
    const double span = observed_t_ - t0;
    st.carrier_error_rms = span > 0.0 ? std::sqrt(error_sq_time_ / span) : last_error_;
    result.statistics = st;
    result.simulated_time = span;
    result.events = events_;
    for (int e = 0; e < kNumEventKinds; ++e) {
      result.events[static_cast<std::size_t>(e)].samples =
          result.event_counts[static_cast<std::size_t>(e)];
    }
    result.gear_loss_min = gear_loss_min_;
  }

  // Voltage of the PD law (+ feedforward) at time t, saturated; sets Event bits in *flags.
  Vec3 control(double t, const DynamicsState& s, unsigned* flags) const {
    const TrajectorySample ref = reference(t);
    const Vec3 ff =
        settings_.controller.feedforward ? feedforward(t, ref).voltage : Vec3::Zero().eval();
    Vec3 theta_rate;
    const Vec3 u =
        pd_voltage(model_, settings_.controller, ref, s.position, s.velocity, ff, &theta_rate);
    return amplifier_voltage(drives_, u, theta_rate, flags);
  }

  // Inverse dynamics of the reference; di/dt by central differences when a drive has inductance.
  InverseDynamicsResult feedforward(double t, const TrajectorySample& ref) const {
    Vec3 current_rate = Vec3::Zero();
    if (any_inductance_) {
      // wide enough that an acceleration step of the reference gives a bounded L di/dt
      constexpr double h = 1e-4;
      const TrajectorySample a = reference(t - h);
      const TrajectorySample b = reference(t + h);
      const Vec3 ia = inverse_dynamics(model_, drives_, settings_.mapping, a.position, a.velocity,
                                       a.acceleration, Vec3::Zero())
                          .current;
      const Vec3 ib = inverse_dynamics(model_, drives_, settings_.mapping, b.position, b.velocity,
                                       b.acceleration, Vec3::Zero())
                          .current;
      current_rate = (ib - ia) / (2 * h);
    }
    return inverse_dynamics(model_, drives_, settings_.mapping, ref.position, ref.velocity,
                            ref.acceleration, Vec3::Zero(), current_rate);
  }

  // Forward dynamics into scratch_ with the voltage the motors see. An L = 0 amplifier with a
  // current limit holds |i| <= i_max at every instant (its current loop is far faster than the
  // control period), not only at the control instants: where u would drive more current, u is
  // cut to the band k_e q' -+ R i_max (k_e q' = u - R i from this evaluation), inside the supply.
  // Returns the applied voltage; *limited is set when a cut was made.
  Vec3 dynamics(const DynamicsState& s, const Vec3& u, const Vec3& force, bool* limited) {
    evaluate(s, u, force);
    last_applied_ = u;
    last_limited_ = false;
    if (!any_current_limit_) return u;
    Vec3 applied = u;
    bool cut = false;
    for (int i = 0; i < kNumWinches; ++i) {
      const DriveTrain& d = drives_[static_cast<std::size_t>(i)];
      // k_e q' = u - R i from this evaluation
      applied(i) = d.current_limited(u(i), u(i) - d.resistance * scratch_.current(i));
      cut = cut || applied(i) != u(i);
    }
    if (cut) {
      evaluate(s, applied, force);
      last_applied_ = applied;
      last_limited_ = true;
      if (limited) *limited = true;
    }
    return applied;
  }

  // forward_dynamics() into scratch_, unless scratch_ already holds these very inputs: a
  // recorded sample's state is the next step's first stage, with the same held voltage.
  void evaluate(const DynamicsState& s, const Vec3& u, const Vec3& force) {
    if (have_last_ && s.position == last_input_.position && s.velocity == last_input_.velocity &&
        s.current == last_input_.current && u == last_u_ && force == last_force_) {
      return;
    }
    // warm start of the mesh fixed point from the previous call, a nearby state
    forward_dynamics(model_, drives_, settings_.mapping, s, u, force, scratch_, &mesh_start_);
    mesh_start_ = scratch_.mesh_factor;
    have_last_ = true;
    last_input_ = s;
    last_u_ = u;
    last_force_ = force;
  }

  void rhs(const State& x, State& dxdt, double t) {
    ++rhs_evaluations;
    const DynamicsState s = unpack(x);
    const Vec3 u = continuous_ ? control(t, s, nullptr) : held_voltage;
    (void)dynamics(s, u, force_at(t), nullptr);
    for (int k = 0; k < 3; ++k) {
      const auto uk = static_cast<std::size_t>(k);
      dxdt[uk] = x[uk + 3];
      dxdt[uk + 3] = scratch_.acceleration(k);
      dxdt[uk + 6] = scratch_.current_rate(k);
    }
    dxdt[9] = scratch_.electrical_power + scratch_.external_power;
    dxdt[10] = scratch_.dissipated_power;
    for (int k = 0; k < 3; ++k)
      dxdt[11 + static_cast<std::size_t>(k)] = scratch_.gear_loss_power(k);
    dxdt[14] = -scratch_.gear_loss_power.cwiseMin(0.0).sum();
  }

  // A recorded sample at state x, with the voltage applied there; its event bits are those of
  // every step point since the previous sample (observe()) and `flags`.
  void record(double t, const State& x, const Vec3& u, unsigned flags, SimulationSample& out) {
    const DynamicsState s = unpack(x);
    const Vec3 force = force_at(t);
    const Vec3 applied = dynamics(s, u, force, nullptr);
    observe(t, x);
    if (t != observed_t_) {
      // an earlier instant than the last step point (the tick before a blow-up): its own figures
      feasibility_ = tension_feasibility(model_, minimum_norm_tensions_of(scratch_.tensions));
      residual_ =
          stored_energy(model_, drives_, s, scratch_.winch_rates) - energy0_ - (x[9] - x[10]);
    }
    const TrajectorySample ref = reference(t);
    const InverseDynamicsResult ideal = inverse_dynamics(
        model_, drives_, settings_.mapping, ref.position, ref.velocity, ref.acceleration, force);
    out.t = t;
    out.position = s.position;
    out.position_ref = ref.position;
    out.velocity = s.velocity;
    out.angles = scratch_.winch_angles;
    out.angles_ref = ideal.winch_angles;
    out.voltage = applied;
    out.voltage_ref = ideal.voltage;
    out.current = scratch_.current;
    out.torques = scratch_.torques;
    out.tensions = scratch_.tensions;
    out.tensions_ref = ideal.tensions;
    // observe() skips an instant it has seen: the feasibility is then that of this very state
    out.loop_lower = feasibility_.lower;
    out.loop_upper = feasibility_.upper;
    out.tension_margin = feasibility_.margin;
    out.line_forces = line_forces(model_, scratch_.tensions);
    out.disturbance = force;
    out.energy_residual = residual_;  // observe()'s, of this very instant
    out.events = sample_bits_ | flags;
    sample_bits_ = 0;
    if (source_ != nullptr) (void)source_->columns(t, s.position, out.source_columns);
  }

  // The kernel's hooks (closed_loop_kernel.hpp).
  void control_tick(double t, const State& x, bool /*last*/) {
    if (source_ != nullptr) source_->control_tick(t);
    unsigned flags = 0;
    held_voltage = control(t, unpack(x), &flags);
    add_tick_flags(flags, t);
  }
  void step_start(double t, const State& x) { observe(t, x); }  // the first stage evaluated x
  static bool step_end(double, double, const State&, const State&) { return true; }
  void accepted(const State& x, double t) { observe_at(x, t); }
  void sample(double t, const State& x) {
    record(t, x, continuous_ ? control(t, unpack(x), nullptr) : held_voltage, 0, sample_);
    emit(sample_);
  }
  void stopped(internal::KernelStop why, double t, const State& x) {
    if (why == internal::KernelStop::kBlowUp) {
      flag(Event::kBlowUp, t);
      record(t, x, held_voltage, bit(Event::kBlowUp), sample_);
      result_.blow_up_current = sample_.current;
    } else {
      record(t, x, continuous_ ? control(t, unpack(x), nullptr) : held_voltage, 0, sample_);
    }
    emit(sample_);
  }
  // Only a drum's finite rope makes the kinematics refuse a finite state inside the loop
  // (inverse_kinematics: "beyond what the ... holds"): the run stops, keeping the run so far.
  [[nodiscard]] bool refuses(const InvalidArgument&) const { return model_.drum_count() > 0; }

  // Every recorded sample goes through emit(): held back (internal::HeldSample), then counted
  // and kept or handed to the sink.
  void emit(const SimulationSample& s) {
    held_.push(s, [this](const SimulationSample& r) { keep(r); });
  }
  void release() {
    held_.flush([this](const SimulationSample& r) { keep(r); });
  }
  void keep(const SimulationSample& s) {
    for (int e = 0; e < kNumEventKinds; ++e) {
      if (s.events & (1U << e)) ++result_.event_counts[static_cast<std::size_t>(e)];
    }
    ++result_.samples_recorded;
    if (sink_ != nullptr) {
      sink_->write(s);
    } else {
      result_.samples.push_back(s);
    }
  }

  Vec3 held_voltage{Vec3::Zero()};
  long rhs_evaluations{0};
  bool continuous_{false};

 private:
  SimulationResult& result_;
  SampleSink* sink_;         ///< null: samples kept in result_
  ReferenceSource* source_;  ///< null: the reference is trajectory_
  SimulationSample sample_;
  internal::HeldSample<SimulationSample> held_;
  const RobotModel& model_;
  const DriveTrains& drives_;
  const Trajectory& trajectory_;
  const Disturbance& disturbance_;
  const SimulationSettings& settings_;
  bool any_inductance_{false};
  bool any_current_limit_{false};  ///< some drive has L = 0 and a current limit
  DynamicsOutput scratch_;
  Vec3 mesh_start_{Vec3::Ones()};  ///< the last mesh factors: where the next fixed point starts
  // the inputs scratch_ was computed from (evaluate())
  bool have_last_{false};
  DynamicsState last_input_;
  Vec3 last_u_{Vec3::Zero()};
  Vec3 last_force_{Vec3::Zero()};
  // force_at()'s last instant and force
  bool have_force_{false};
  double force_t_{0.0};
  Vec3 force_{Vec3::Zero()};
  internal::LimitMonitor<kNumWinches> limits_;  ///< actuator limits at every step point
  // observe() bookkeeping
  Vec3 last_applied_{Vec3::Zero()};  ///< the voltage of the last dynamics() call [V]
  bool last_limited_{false};         ///< the last dynamics() call cut the voltage (current limit)
  double energy0_{0.0};
  RunStatistics statistics_;
  std::array<EventTrace, kNumEventKinds> events_{};
  TensionFeasibility feasibility_;  ///< at the last step point
  double residual_{0.0};            ///< energy residual at the last step point [J]
  double observed_t_{0.0};
  bool observed_any_{false};
  double last_error_{0.0};
  double error_sq_time_{0.0};  ///< integral of |p - p_ref|^2 dt [m^2 s]
  double gear_loss_min_{0.0};  ///< the lowest gear loss energy of a mesh since t0 [J]
  unsigned tick_flags_{0};     ///< amplifier flags of the current tick, for its step point
  unsigned last_bits_{0};      ///< events of the last step point
  unsigned sample_bits_{0};    ///< events since the last recorded sample
  std::array<double, kNumEventKinds> last_margin_{};
};

}  // namespace

void validate_simulation_settings(const RobotModel& model, const DriveTrains& drives,
                                  const SimulationSettings& s) {
  require(std::isfinite(s.duration) && s.duration > 0,
          [&] { return "duration must be > 0 s, got " + std::to_string(s.duration); });
  require(std::isfinite(s.output_period) && s.output_period > 0,
          [&] { return "output period must be > 0 s, got " + std::to_string(s.output_period); });
  const ControllerSettings& c = s.controller;
  require(std::isfinite(c.period) && c.period >= 0, [&] {
    return "control period must be >= 0 s (0 = continuous), got " + std::to_string(c.period);
  });
  require(c.kp.allFinite() && c.kv.allFinite(), [&] { return "controller gains must be finite"; });
  for (int i = 0; i < kNumWinches; ++i) {
    require(c.kp(i) > 0, [&] {
      return "controller kp of winch " + std::to_string(i + 1) +
             " must be > 0 V/rad: a zero gain leaves the motor uncontrolled";
    });
    require(c.kv(i) >= 0,
            [&] { return "controller kv of winch " + std::to_string(i + 1) + " must be >= 0"; });
  }
  const IntegratorSettings& g = s.integrator;
  require(std::isfinite(g.step) && g.step > 0,
          [&] { return "integrator step must be > 0 s, got " + std::to_string(g.step); });
  if (c.period > 0) {
    require(g.step <= c.period * (1 + 1e-12),
            [&] { return "integrator step must not exceed the control period"; });
    const double ratio = s.output_period / c.period;
    require(std::abs(ratio - std::round(ratio)) < 1e-9 && ratio >= 1,
            [&] { return "output period must be a whole multiple of the control period"; });
  }
  if (g.kind == IntegratorKind::kDopri5) {
    require(g.rel_tol > 0 && g.abs_tol > 0, [&] { return "integrator tolerances must be > 0"; });
  }
  for (int i = 0; i < kNumWinches; ++i) {
    const DriveTrain& d = drives[static_cast<std::size_t>(i)];
    require(d.resistance > 0 && d.torque_constant > 0 && d.voltage_max > 0 &&
                d.motor_inertia >= 0 && d.drum_inertia >= 0 && d.inductance >= 0 &&
                d.motor_damping >= 0 && d.back_emf >= 0 && d.efficiency > 0 && d.efficiency <= 1 &&
                d.mesh_power_band > 0,
            [&] {
              return "drive train of winch " + std::to_string(i + 1) + " has invalid parameters";
            });
  }
  if (s.initial_position) {
    require(inside_box(model, *s.initial_position),
            [&] { return "initial position must lie inside the box"; });
    require(s.initial_state == InitialState::kRestAtReference, [&] {
      return "an initial position starts the carrier at rest there: it needs the initial state "
             "rest_at_reference";
    });
  }
}

Vec3 pd_voltage(const RobotModel& model, const ControllerSettings& c, const TrajectorySample& ref,
                const Vec3& position, const Vec3& velocity, const Vec3& feedforward,
                Vec3* theta_rate_out) {
  const InverseKinematicsResult ik_ref = inverse_kinematics(model, ref.position);
  const InverseKinematicsResult ik = inverse_kinematics(model, position);
  const Vec3 theta_rate = ik.jacobian * velocity;
  // q = -theta: u = kp (q_ref - q) + kv (q_ref' - q') = -kp (theta_ref - theta) - ...
  Vec3 u = -c.kp.cwiseProduct(ik_ref.winch_angles - ik.winch_angles) -
           c.kv.cwiseProduct(ik_ref.jacobian * ref.velocity - theta_rate);
  if (c.feedforward) u += feedforward;
  if (theta_rate_out) *theta_rate_out = theta_rate;
  return u;
}

Vec3 amplifier_voltage(const DriveTrains& drives, Vec3 u, const Vec3& theta_rate, unsigned* flags) {
  for (int i = 0; i < kNumWinches; ++i) {
    const DriveTrain& d = drives[static_cast<std::size_t>(i)];
    bool saturated = false;
    u(i) = d.supply_limited(u(i), &saturated);
    if (saturated && flags) *flags |= bit(Event::kVoltageSaturation);
    const double limited = d.current_limited(u(i), -d.back_emf * theta_rate(i));  // k_e q'
    if (limited != u(i) && flags) *flags |= bit(Event::kCurrentSaturation);
    u(i) = limited;
  }
  return u;
}

const char* event_name(int k) noexcept {
  static constexpr const char* kNames[kNumEventKinds] = {"slack_rope",         "voltage_saturation",
                                                         "current_saturation", "left_workspace",
                                                         "singular_jacobian",  "blow_up",
                                                         "torque_limit",       "current_limit",
                                                         "speed_limit",        "tension_limit"};
  return k >= 0 && k < kNumEventKinds ? kNames[k] : "unknown";
}

double hadamard_ratio(const Mat3& J) noexcept {
  const double norms = J.row(0).norm() * J.row(1).norm() * J.row(2).norm();
  return norms > 0.0 ? std::abs(J.determinant()) / norms : 0.0;
}

namespace {

// One pass over the reference at the check instants: the first instant that leaves the box, is
// singular, needs a slack rope or a rope over its rated load with the model's pretension, and
// (whatever happens) the constant loop tensions that keep every instant taut and the largest
// tension needed.
struct ReferenceScan {
  std::optional<TrajectoryIssue> issue;  // box or singularity: the scan stops there
  std::optional<TrajectoryIssue> slack;
  std::optional<TrajectoryIssue> overload;
  PretensionRange range;
  RequiredTension peak;
};

// A tension for a message: 0.1 N resolution, no exponent (524123.4 N, not 5.24123e+05).
std::string newtons(double x) {
  char text[64];
  std::snprintf(text, sizeof text, "%.1f N", x);
  return text;
}

ReferenceScan scan_reference(const RobotModel& model, const DriveTrains& drives,
                             MomentMapping mapping, const Trajectory& trajectory,
                             const Disturbance& disturbance, double period, double duration,
                             const std::atomic<bool>* stop = nullptr) {
  require(period > 0 && duration > 0,
          [&] { return "check_trajectory: period and duration must be > 0"; });
  ReferenceScan scan;
  const int loops = model.num_loops();
  scan.range.lower = LoopVector::Constant(loops, -std::numeric_limits<double>::infinity());
  scan.range.upper = LoopVector::Constant(loops, std::numeric_limits<double>::infinity());
  const double t0 = trajectory.start_time();
  const long n = static_cast<long>(std::ceil(duration / period - 1e-9));
  // k = -1: the carrier held at rest at the start, where every run begins, even when the
  // reference starts with an acceleration step
  for (long k = -1; k <= n; ++k) {
    const double t = t0 + std::clamp(static_cast<double>(k) * period, 0.0, duration);
    if (stop != nullptr && (k & 4095) == 0 && stop->load(std::memory_order_relaxed)) {
      scan.issue = TrajectoryIssue{t, trajectory.sample(t).position, "interrupted", true};
      return scan;
    }
    TrajectorySample ref = trajectory.sample(t);
    if (k < 0) ref.velocity = ref.acceleration = Vec3::Zero();
    if (!inside_box(model, ref.position) || ref.position.z() >= model.anchor_plane_z()) {
      scan.issue = TrajectoryIssue{t, ref.position, "the reference leaves the workspace box"};
      return scan;
    }
    const Mat3 J = jacobian(model, ref.position);
    if (hadamard_ratio(J) < kSingularHadamardRatio) {
      scan.issue = TrajectoryIssue{t, ref.position, "the Jacobian is singular at the reference"};
      return scan;
    }
    const InverseDynamicsResult ideal = inverse_dynamics(
        model, drives, mapping, ref.position, ref.velocity, ref.acceleration, disturbance.force(t));
    const double t_min = ideal.tensions.minCoeff();
    Eigen::Index run_max = 0;
    const double t_max = ideal.tensions.maxCoeff(&run_max);
    if (scan.peak.run < 0 || t_max > scan.peak.value) {
      scan.peak = RequiredTension{t_max, t, ref.position, static_cast<int>(run_max)};
    }
    if (!scan.overload && t_max > model.spec().max_tension) {
      scan.overload = TrajectoryIssue{
          t, ref.position,
          "following the reference needs a tension of " + newtons(t_max) + " in rope run '" +
              model.spec().runs[static_cast<std::size_t>(run_max)].name +
              "', above its rated load max_tension = " + newtons(model.spec().max_tension)};
    }
    if (loops > 0) {
      const TensionFeasibility f =
          tension_feasibility(model, ideal.tensions - model.loop_tensions());
      scan.range.lower = scan.range.lower.cwiseMax(f.lower);
      scan.range.upper = scan.range.upper.cwiseMin(f.upper);
      scan.range.feasible_everywhere = scan.range.feasible_everywhere && f.feasible;
    } else {
      scan.range.feasible_everywhere = scan.range.feasible_everywhere && t_min >= 0.0;
    }
    if (!scan.slack && t_min < model.spec().min_tension) {
      scan.slack =
          TrajectoryIssue{t, ref.position,
                          "following the reference needs a rope tension of " +
                              std::to_string(t_min) + " N, below the minimum " +
                              std::to_string(model.spec().min_tension) + " N (slack rope)"};
    }
  }
  return scan;
}

}  // namespace

PretensionRange reference_pretension_range(const RobotModel& model, const DriveTrains& drives,
                                           MomentMapping mapping, const Trajectory& trajectory,
                                           const Disturbance& disturbance, double period,
                                           double duration) {
  return scan_reference(model, drives, mapping, trajectory, disturbance, period, duration).range;
}

std::optional<TrajectoryIssue> check_trajectory(const RobotModel& model, const DriveTrains& drives,
                                                MomentMapping mapping, const Trajectory& trajectory,
                                                const Disturbance& disturbance, double period,
                                                double duration, RequiredTension* peak,
                                                const std::atomic<bool>* stop) {
  ReferenceScan scan =
      scan_reference(model, drives, mapping, trajectory, disturbance, period, duration, stop);
  if (peak != nullptr) *peak = scan.peak;
  if (scan.issue) return scan.issue;
  if (scan.overload) {
    scan.overload->reason += "; the reference's largest is " + newtons(scan.peak.value) +
                             " at t = " + internal::number_text(scan.peak.t) + " s";
    // the earlier of the two physical refusals
    if (!scan.slack || scan.overload->t < scan.slack->t) return scan.overload;
  }
  const int loops = model.num_loops();
  if (scan.slack && loops > 0) {
    const PretensionRange& r = scan.range;
    std::string advice;
    for (int j = 0; j < loops; ++j) {
      advice += (j ? "; " : "") + std::string("loop ") + std::to_string(j + 1) + " (now " +
                std::to_string(model.pretension()(j)) + " N): ";
      advice += r.lower(j) <= r.upper(j)
                    ? "[" + std::to_string(r.lower(j)) + ", " + std::to_string(r.upper(j)) +
                          "] N keeps the whole reference taut"
                    : "no constant value keeps the whole reference taut";
    }
    if (!r.feasible_everywhere) advice += "; at some instant no pretension keeps every rope taut";
    scan.slack->reason += " with the model's pretension; " + advice;
  }
  return scan.slack;
}

SimulationResult simulate(const RobotModel& model, const DriveTrains& drives,
                          const Trajectory& trajectory, const Disturbance& disturbance,
                          const SimulationSettings& settings, const RunHooks& hooks) {
  validate_simulation_settings(model, drives, settings);
  require(hooks.reference == nullptr || settings.controller.period > 0, [] {
    return "a reference source replans at control ticks: it needs a control period > 0";
  });
  const auto wall_start = std::chrono::steady_clock::now();
  SimulationResult result;
  ClosedLoop loop(model, drives, trajectory, disturbance, settings, result, hooks.sink,
                  hooks.reference);
  const bool continuous = settings.controller.period == 0.0;
  loop.continuous_ = continuous;

  // Initial state, at rest: at the closed loop's static equilibrium with the reference held at
  // its start (its currents hold the carrier), or at the reference start, where inductive
  // drives start with the current that holds the carrier and the PD error is still zero.
  const double t0 = trajectory.start_time();
  State x{};
  Vec3 p0 = settings.initial_position.value_or(trajectory.start_position());
  Vec3 i0 = Vec3::Zero();
  bool at_equilibrium = false;
  if (settings.initial_state == InitialState::kEquilibrium) {
    const ClosedLoopEquilibrium eq = closed_loop_equilibrium(
        model, drives, settings, trajectory.start_position(), disturbance.force(t0));
    result.equilibrium_converged = eq.converged;
    if (eq.converged) {
      p0 = eq.position;
      i0 = eq.current;
      at_equilibrium = true;
    }
  }
  if (!at_equilibrium) {
    const Vec3 hold = statics(model, p0, disturbance.force(t0), settings.mapping).winch_torques;
    for (int i = 0; i < kNumWinches; ++i) {
      i0(i) = hold(i) / drives[static_cast<std::size_t>(i)].at_rest().torque_constant;
    }
  }
  for (int k = 0; k < 3; ++k) x[static_cast<std::size_t>(k)] = p0(k);
  for (int i = 0; i < kNumWinches; ++i) {
    if (drives[static_cast<std::size_t>(i)].inductance > 0.0)
      x[static_cast<std::size_t>(6 + i)] = i0(i);
  }
  result.initial_position = p0;
  result.initial_droop = (p0 - trajectory.start_position()).norm();
  const double energy0 = stored_energy(model, drives, unpack(x));
  loop.start(t0, energy0);

  if (hooks.sink == nullptr) {
    const double period = std::max(settings.output_period, settings.controller.period);
    result.samples.reserve(static_cast<std::size_t>(settings.duration / period + 3));
  }
  internal::KernelGrid grid;
  grid.t0 = t0;
  grid.duration = settings.duration;
  grid.control_period = settings.controller.period;
  grid.output_period = settings.output_period;
  grid.integrator = settings.integrator;
  grid.blow_up_limit = settings.blow_up_limit;
  const internal::KernelOutcome run = internal::run_closed_loop(loop, x, grid, hooks.stop);
  result.integrator_steps = run.steps;
  switch (run.stop) {
    case internal::KernelStop::kNone:
      break;
    case internal::KernelStop::kInterrupted:
      result.status = SimulationStatus::kInterrupted;
      result.stop_time = run.stop_time;
      break;
    case internal::KernelStop::kBlowUp:
      result.status = SimulationStatus::kBlowUp;
      result.blow_up_state = unpack(x);
      result.blow_up_time = run.stop_time;
      break;
    case internal::KernelStop::kRefused:
      result.status = SimulationStatus::kOutOfRope;
      result.stop_time = run.stop_time;
      result.stop_reason = run.reason;
      break;
  }

  loop.release();
  loop.finish(t0, result);
  result.rhs_evaluations = loop.rhs_evaluations;
  // x is the last finite state (after a blow-up, the start of the tick that blew up)
  result.energy_input = x[9];
  result.energy_dissipated = x[10];
  result.energy_gear_loss = x[11] + x[12] + x[13];
  result.gear_energy_created = x[14];
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace cdpr
