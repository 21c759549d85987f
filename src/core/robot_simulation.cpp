#include "cdpr/sim/robot_simulation.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "cdpr/error.hpp"
#include "cdpr/kinematics/workspace.hpp"
#include "closed_loop_kernel.hpp"
#include "limit_monitor.hpp"

namespace cdpr {
namespace {

// Integrated state: p (0-2), q = (w, x, y, z) (3-6), v (7-9), omega (10-12), the currents of
// every winch slot (13 .. 13 + kMaxWinches - 1), input, dissipated and gear-loss energy.
constexpr std::size_t kCurrent = 13;
constexpr std::size_t kEnergy = kCurrent + kMaxWinches;
constexpr std::size_t kStateSize = kEnergy + 3;
using State = std::array<double, kStateSize>;

unsigned bit(Event e) { return static_cast<unsigned>(e); }
std::size_t index(Event e) { return static_cast<std::size_t>(std::countr_zero(bit(e))); }

template <typename Message>
void require(bool ok, Message&& message) {
  if (!ok) throw InvalidArgument("simulate_robot: " + std::string(message()));
}

// The rest orientation of the carrier: the model's reference orientation, or for a carrier
// hanging from one point (a pendulum about it) the nearest orientation that puts its centre of
// mass straight below that point, where gravity holds it still.
Quat rest_orientation(const CableRobot& robot) {
  const Quat q = robot.reference_pose().orientation;
  if (!robot.hanging_point()) return q;
  const Vec3 arm = q * (robot.center_of_mass() - *robot.hanging_point());
  if (arm.norm() == 0.0) return q;
  return (Quat::FromTwoVectors(arm, Vec3(0, 0, -1)) * q).normalized();
}

// The closed loop of the general robot, as the kernel's Loop (closed_loop_kernel.hpp).
class RobotLoop {
 public:
  using State = cdpr::State;

  RobotLoop(const CableRobot& robot, const CablePlant& plant, const Trajectory& trajectory,
            const Disturbance& disturbance, const RobotSimulationSettings& settings,
            RobotSampleSink& sink, RobotSimulationResult& result)
      : robot_(robot),
        plant_(plant),
        trajectory_(trajectory),
        disturbance_(disturbance),
        settings_(settings),
        sink_(sink),
        result_(result),
        n_(plant.num_winches()),
        continuous_(settings.controller.period == 0.0),
        q_ref_(rest_orientation(robot)),
        limits_(plant.drives, plant.num_winches(), settings.output_period,
                settings.ambient_temperature) {
    held_ = WinchVector::Zero(n_);
    for (int i = 0; i < n_; ++i) {
      const DriveTrain& d = drive(i);
      any_current_limit_ = any_current_limit_ || (d.inductance == 0.0 && d.current_max > 0.0);
    }
  }

  // Starts at rest at the reference's start in the rest orientation; inductive drives carry the
  // current that holds it (the feedforward's at rest).
  State initial_state() {
    State x{};
    const Pose p = reference_pose(trajectory_.start_time());
    pack(p, Vec6::Zero(), x);
    const PlantInverse hold =
        plant_inverse_dynamics(plant_, p, Vec6::Zero(), Vec6::Zero(), Vec6::Zero(),
                               robot_.min_tension(), robot_.max_tension(), TensionMethod::kExact);
    for (int i = 0; i < n_; ++i) {
      if (drive(i).inductance > 0.0) x[kCurrent + static_cast<std::size_t>(i)] = hold.current(i);
    }
    return x;
  }

  void start(double t0, const State& x) {
    const PlantState s = unpack(x);
    evaluate(s, control(t0, s, nullptr), t0);
    energy0_ = plant_energy(plant_, s, out_.winch_rates);
    observed_t_ = t0;
    limits_.start(t0);
  }

  // The actuator-limit traces, RMS over the run.
  void finish_limits(double t0) {
    const auto traces = limits_.finish(t0);
    result_.windings = limits_.windings();
    for (int k = 0; k < kNumLimitKinds; ++k) {
      for (int i = 0; i < n_; ++i) {
        result_.limits[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)] =
            traces[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
      }
    }
  }

  // The kernel's hooks.
  void rhs(const State& x, State& dx, double t) {
    const PlantState s = unpack(x);
    (void)evaluate(s, continuous_ ? control(t, s, nullptr) : held_, t);
    dx.fill(0.0);
    for (int k = 0; k < 3; ++k) dx[static_cast<std::size_t>(k)] = s.twist(k);
    if (plant_.dof == 6) {
      const Eigen::Vector4d qd = quaternion_rate(s.pose.orientation, s.twist.tail<3>());
      for (int k = 0; k < 4; ++k) dx[3 + static_cast<std::size_t>(k)] = qd(k);
    }
    for (int k = 0; k < 6; ++k) dx[7 + static_cast<std::size_t>(k)] = out_.acceleration(k);
    for (int i = 0; i < n_; ++i) dx[kCurrent + static_cast<std::size_t>(i)] = out_.current_rate(i);
    dx[kEnergy] = out_.electrical_power + out_.external_power;
    dx[kEnergy + 1] = out_.dissipated_power;
    dx[kEnergy + 2] = out_.gear_loss_power.sum();
  }
  void control_tick(double t, const State& x, bool /*last*/) {
    unsigned flags = 0;
    held_ = control(t, unpack(x), &flags);
    tick_flags_ |= flags;
  }
  void step_start(double t, const State& x) { observe(t, x); }
  static bool step_end(double, double, const State&, const State&) { return true; }
  void accepted(const State& x, double t) {
    const PlantState s = unpack(x);
    (void)evaluate(s, continuous_ ? control(t, s, nullptr) : held_, t);
    observe(t, x);
  }
  void sample(double t, const State& x) { record(t, x, 0); }
  void stopped(internal::KernelStop why, double t, const State& x) {
    record(t, x, why == internal::KernelStop::kBlowUp ? bit(Event::kBlowUp) : 0U);
  }
  // Only a drum's finite rope makes the plant refuse a finite state (winch_kinematics: "beyond
  // what the ... holds"): the run stops there, keeping the run so far.
  [[nodiscard]] bool refuses(const InvalidArgument&) const {
    for (const Winding& w : plant_.windings) {
      if (!w.is_constant()) return true;
    }
    return false;
  }

 private:
  [[nodiscard]] const DriveTrain& drive(int i) const {
    return plant_.drives[static_cast<std::size_t>(i)];
  }

  [[nodiscard]] Pose reference_pose(double t) const {
    Pose p;
    p.position = trajectory_.sample(t).position;
    p.orientation = q_ref_;
    return p;
  }

  static void pack(const Pose& pose, const Vec6& twist, State& x) {
    for (int k = 0; k < 3; ++k) x[static_cast<std::size_t>(k)] = pose.position(k);
    x[3] = pose.orientation.w();
    x[4] = pose.orientation.x();
    x[5] = pose.orientation.y();
    x[6] = pose.orientation.z();
    for (int k = 0; k < 6; ++k) x[7 + static_cast<std::size_t>(k)] = twist(k);
  }

  // The plant's state; the integrated quaternion is used normalised (its drift is reported).
  [[nodiscard]] PlantState unpack(const State& x) const {
    PlantState s;
    s.pose.position = Vec3(x[0], x[1], x[2]);
    s.pose.orientation = Quat(x[3], x[4], x[5], x[6]);
    const double norm = s.pose.orientation.norm();
    if (norm > 0.0) s.pose.orientation.coeffs() /= norm;
    for (int k = 0; k < 6; ++k) s.twist(k) = x[7 + static_cast<std::size_t>(k)];
    s.current = WinchVector::Zero(n_);
    for (int i = 0; i < n_; ++i) s.current(i) = x[kCurrent + static_cast<std::size_t>(i)];
    return s;
  }

  [[nodiscard]] Vec6 disturbance_wrench(double t) const {
    Vec6 w = Vec6::Zero();
    w.head<3>() = disturbance_.force(t);
    return w;
  }

  // The PD law on every winch angle (+ the feedforward) and the amplifier; Event bits in *flags.
  WinchVector control(double t, const PlantState& s, unsigned* flags) {
    const TrajectorySample ref = trajectory_.sample(t);
    Pose pose_ref;
    pose_ref.position = ref.position;
    pose_ref.orientation = q_ref_;
    Vec6 twist_ref = Vec6::Zero();
    twist_ref.head<3>() = ref.velocity;
    ref_cables_ = cable_state(plant_.cables, pose_ref);
    winch_kinematics(plant_, ref_cables_, twist_ref, ref_winches_);
    angles_ref_ = ref_winches_.angles;
    const WinchVector& rate_ref = ref_winches_.rates;
    now_cables_ = cable_state(plant_.cables, s.pose);
    Vec6 twist = s.twist;
    if (plant_.dof == 3) twist.tail<3>().setZero();
    winch_kinematics(plant_, now_cables_, twist, now_winches_);
    const WinchVector& angles = now_winches_.angles;
    const WinchVector& rate = now_winches_.rates;
    const RobotControllerSettings& c = settings_.controller;
    WinchVector u(n_);
    if (c.law == RobotControlLaw::kComputedTorque) {
      Vec6 acc = Vec6::Zero();
      acc.head<3>() = ref.acceleration;
      const Vec6 e = difference(s.pose, pose_ref);  // from the carrier to the reference
      acc += c.pose_kv * (twist_ref - twist) + c.pose_kp * e;
      if (plant_.dof == 3) acc.tail<3>().setZero();
      u = plant_inverse_dynamics(plant_, s.pose, twist, acc, Vec6::Zero(), robot_.min_tension(),
                                 robot_.max_tension(), TensionMethod::kExact)
              .voltage;
    } else {
      u = -c.kp.head(n_).cwiseProduct(angles_ref_ - angles) -
          c.kv.head(n_).cwiseProduct(rate_ref - rate);
    }
    if (c.law == RobotControlLaw::kWinchPd && c.feedforward) {
      Vec6 acc_ref = Vec6::Zero();
      acc_ref.head<3>() = ref.acceleration;
      u += plant_inverse_dynamics(plant_, pose_ref, twist_ref, acc_ref, Vec6::Zero(),
                                  robot_.min_tension(), robot_.max_tension(), TensionMethod::kExact)
               .voltage;
    }
    for (int i = 0; i < n_; ++i) {
      const DriveTrain& d = drive(i);
      bool saturated = false;
      u(i) = d.supply_limited(u(i), &saturated);
      const double limited = d.current_limited(u(i), -d.back_emf * rate(i));  // k_e q'
      if (flags != nullptr) {
        if (saturated) *flags |= bit(Event::kVoltageSaturation);
        if (limited != u(i)) *flags |= bit(Event::kCurrentSaturation);
      }
      u(i) = limited;
    }
    return u;
  }

  // Forward dynamics into out_ with the voltage the motors see: an L = 0 amplifier with a
  // current limit cuts u to its band at every instant (DriveTrain::current_limited).
  const WinchVector& evaluate(const PlantState& s, const WinchVector& u, double t) {
    const Vec6 w = disturbance_wrench(t);
    plant_forward_dynamics(plant_, s, u, w, out_, have_mesh_ ? &mesh_start_ : nullptr);
    mesh_start_ = out_.mesh_factor;
    have_mesh_ = true;
    applied_ = u;
    limited_ = false;
    if (!any_current_limit_) return applied_;
    for (int i = 0; i < n_; ++i) {
      const DriveTrain& d = drive(i);
      applied_(i) = d.current_limited(u(i), u(i) - d.resistance * out_.current(i));
      limited_ = limited_ || applied_(i) != u(i);
    }
    if (limited_) plant_forward_dynamics(plant_, s, applied_, w, out_, &mesh_start_);
    return applied_;
  }

  // Cable forces of the drum torques (one cable per winch: M_i / R_eff,i) [N].
  [[nodiscard]] CableVector tensions() const {
    return cable_forces(plant_, out_.torques, out_.winding_radius);
  }

  // Every check at a step point, on the dynamics in out_ (the state x at t).
  void observe(double t, const State& x) {
    limits_.check(t, [this](LimitKind kind, int i) {
      return internal::limit_quantity(kind, drive(i), out_.torques(i), out_.winch_accel(i),
                                      out_.current(i), out_.winch_rates(i));
    });
    if (observed_any_ && t <= observed_t_) return;
    const double dt = observed_any_ ? t - observed_t_ : 0.0;
    RobotSimulationResult& r = result_;
    ++r.step_points;
    const PlantState s = unpack(x);
    const Pose ref = reference_pose(t);
    const Mat3 R = s.pose.rotation();
    const double position_error = (s.pose.position - ref.position).norm();
    const double orientation_error = ref.orientation.angularDistance(s.pose.orientation);
    const double tilt = std::acos(std::clamp(R(2, 2), -1.0, 1.0));
    const Vec3 camera = s.pose.position + R * robot_.center_of_mass();
    const Vec3 camera_ref = ref.position + ref.orientation * robot_.center_of_mass();
    const auto peak = [t](RunPeak& p, double v) {
      if (v > p.value) p = {v, t};
    };
    peak(r.position_error_max, position_error);
    peak(r.orientation_error_max, orientation_error);
    peak(r.tilt_max, tilt);
    peak(r.camera_error_max, (camera - camera_ref).norm());
    const double qnorm = Eigen::Vector4d(x[3], x[4], x[5], x[6]).norm();
    r.quaternion_norm_error_max = std::max(r.quaternion_norm_error_max, std::abs(qnorm - 1.0));
    const CableVector f = tensions();
    const double least = f.minCoeff(), most = f.maxCoeff();
    r.tension_min = std::min(r.tension_min, least);
    r.tension_max = std::max(r.tension_max, most);
    r.voltage_max = std::max(r.voltage_max, applied_.cwiseAbs().maxCoeff());
    r.current_max = std::max(r.current_max, out_.current.cwiseAbs().maxCoeff());
    residual_ =
        plant_energy(plant_, s, out_.winch_rates) - energy0_ - (x[kEnergy] - x[kEnergy + 1]);
    r.energy_residual_max = std::max(r.energy_residual_max, std::abs(residual_));

    unsigned bits = tick_flags_ | limits_.bits();
    tick_flags_ = 0;
    if (least < robot_.min_tension()) bits |= bit(Event::kSlackRope);
    if (most > robot_.max_tension()) bits |= bit(Event::kTensionLimit);
    if (limited_) bits |= bit(Event::kCurrentSaturation);
    if (continuous_) (void)control(t, s, &bits);
    const Box& box = robot_.box();
    const Vec3& p = s.pose.position;
    if (p.x() < 0.0 || p.x() > box.d || p.y() < 0.0 || p.y() > box.s || p.z() < -box.v ||
        p.z() > 0.0) {
      bits |= bit(Event::kLeftWorkspace);
    }
    for (std::size_t e = 0; e < kNumEventKinds; ++e) {
      const unsigned b = 1U << e;
      EventTrace& trace = r.events[e];
      if (last_bits_ & b) trace.time += dt;
      if (bits & b) {
        ++trace.steps;
        if (!(last_bits_ & b)) {
          ++trace.intervals;
          if (std::isnan(trace.t_first)) trace.t_first = t;
        }
      }
    }
    last_bits_ = bits;
    sample_bits_ |= bits;
    observed_t_ = t;
    observed_any_ = true;
    last_ = {s.pose, ref.position, camera, camera_ref, tilt, orientation_error};
  }

  void record(double t, const State& x, unsigned flags) {
    const PlantState s = unpack(x);
    const WinchVector u = continuous_ ? control(t, s, nullptr) : held_;
    (void)evaluate(s, u, t);
    observe(t, x);
    if (flags & bit(Event::kBlowUp)) {
      EventTrace& trace = result_.events[index(Event::kBlowUp)];
      ++trace.steps;
      ++trace.intervals;
      if (std::isnan(trace.t_first)) trace.t_first = t;
    }
    sample_.t = t;
    sample_.pose = last_.pose;
    sample_.position_ref = last_.position_ref;
    sample_.camera = last_.camera;
    sample_.camera_ref = last_.camera_ref;
    sample_.tilt = last_.tilt;
    sample_.orientation_error = last_.orientation_error;
    sample_.angles = out_.winch_angles;
    (void)control(t, s, nullptr);  // the reference angles of this instant
    sample_.angles_ref = angles_ref_;
    sample_.voltage = applied_;
    sample_.current = out_.current;
    sample_.torques = out_.torques;
    sample_.tensions = tensions();
    sample_.energy_residual = residual_;
    sample_.events = sample_bits_ | flags;
    sample_bits_ = 0;
    held_sample_.push(sample_, [this](const RobotSample& r) { keep(r); });
  }

 public:
  // The last sample to the sink (the kernel has returned).
  void finish() {
    held_sample_.flush([this](const RobotSample& r) { keep(r); });
  }

 private:
  void keep(const RobotSample& s) {
    for (std::size_t e = 0; e < kNumEventKinds; ++e) {
      if (s.events & (1U << e)) ++result_.events[e].samples;
    }
    ++result_.samples_recorded;
    sink_.write(s);
  }

  struct Observed {
    Pose pose;
    Vec3 position_ref{Vec3::Zero()};
    Vec3 camera{Vec3::Zero()};
    Vec3 camera_ref{Vec3::Zero()};
    double tilt{0.0};
    double orientation_error{0.0};
  };

  const CableRobot& robot_;
  const CablePlant& plant_;
  const Trajectory& trajectory_;
  const Disturbance& disturbance_;
  const RobotSimulationSettings& settings_;
  RobotSampleSink& sink_;
  RobotSimulationResult& result_;
  int n_;
  bool continuous_;
  Quat q_ref_;
  bool any_current_limit_{false};
  WinchVector held_;
  PlantOutput out_;
  WinchVector mesh_start_;
  bool have_mesh_{false};
  WinchVector applied_;
  bool limited_{false};
  CableState ref_cables_, now_cables_;
  WinchKinematics ref_winches_, now_winches_;
  WinchVector angles_ref_;
  double energy0_{0.0};
  double residual_{0.0};
  double observed_t_{0.0};
  bool observed_any_{false};
  unsigned tick_flags_{0};
  unsigned last_bits_{0};
  unsigned sample_bits_{0};
  Observed last_;
  RobotSample sample_;
  internal::HeldSample<RobotSample> held_sample_;
  internal::LimitMonitor<kMaxWinches> limits_;
};

void validate(const CableRobot& robot, const CablePlant& plant, const RobotSimulationSettings& s) {
  const int n = plant.num_winches();
  require(n == robot.num_winches(), [&] {
    return "the plant has " + std::to_string(n) + " winches, the robot " +
           std::to_string(robot.num_winches());
  });
  require(std::isfinite(s.duration) && s.duration > 0,
          [&] { return "duration must be > 0 s, got " + std::to_string(s.duration); });
  require(std::isfinite(s.output_period) && s.output_period > 0,
          [&] { return "output period must be > 0 s, got " + std::to_string(s.output_period); });
  const RobotControllerSettings& c = s.controller;
  if (c.law == RobotControlLaw::kComputedTorque) {
    require(std::isfinite(c.pose_kp) && c.pose_kp > 0,
            [&] { return "computed torque needs pose_kp > 0 1/s^2"; });
    require(std::isfinite(c.pose_kv) && c.pose_kv >= 0,
            [&] { return "computed torque needs pose_kv >= 0 1/s"; });
  }
  require(c.law == RobotControlLaw::kComputedTorque || (c.kp.size() >= n && c.kv.size() >= n), [&] {
    return "the controller needs a gain for each of the " + std::to_string(n) + " winches";
  });
  for (int i = 0; c.law == RobotControlLaw::kWinchPd && i < n; ++i) {
    require(std::isfinite(c.kp(i)) && c.kp(i) > 0, [&] {
      return "controller kp of winch " + std::to_string(i + 1) +
             " must be > 0 V/rad: a zero gain leaves the motor uncontrolled";
    });
    require(std::isfinite(c.kv(i)) && c.kv(i) >= 0,
            [&] { return "controller kv of winch " + std::to_string(i + 1) + " must be >= 0"; });
  }
  require(std::isfinite(c.period) && c.period >= 0,
          [&] { return "control period must be >= 0 s (0 = continuous)"; });
  require(std::isfinite(s.integrator.step) && s.integrator.step > 0,
          [&] { return "integrator step must be > 0 s"; });
  if (c.period > 0) {
    require(s.integrator.step <= c.period * (1 + 1e-12),
            [&] { return "integrator step must not exceed the control period"; });
    const double ratio = s.output_period / c.period;
    require(std::abs(ratio - std::round(ratio)) < 1e-9 && ratio >= 1,
            [&] { return "output period must be a whole multiple of the control period"; });
  }
  if (robot.num_runs() != robot.num_cables()) {
    // the loop tensions of routed ropes are modelled only for the 3-DOF point mass
    require(!robot.is_rigid_body() || robot.hanging_point(), [&] {
      return "model '" + robot.name() +
             "': rope runs that pass several cables of a rigid carrier with spread attachment "
             "points are not simulated (their loop tensions are not modelled)";
    });
  }
}

}  // namespace

const char* to_string(RobotControlLaw law) noexcept {
  return law == RobotControlLaw::kComputedTorque ? "computed_torque" : "winch_pd";
}

RobotSimulationResult simulate_robot(const CableRobot& robot, const CablePlant& plant,
                                     const Trajectory& trajectory, const Disturbance& disturbance,
                                     const RobotSimulationSettings& settings, RobotSampleSink& sink,
                                     const std::atomic<bool>* stop) {
  validate(robot, plant, settings);
  const auto wall_start = std::chrono::steady_clock::now();
  RobotSimulationResult result;
  RobotLoop loop(robot, plant, trajectory, disturbance, settings, sink, result);
  State x = loop.initial_state();
  const double t0 = trajectory.start_time();
  loop.start(t0, x);
  internal::KernelGrid grid;
  grid.t0 = t0;
  grid.duration = settings.duration;
  grid.control_period = settings.controller.period;
  grid.output_period = settings.output_period;
  grid.integrator = settings.integrator;
  grid.blow_up_limit = settings.blow_up_limit;
  const internal::KernelOutcome run = internal::run_closed_loop(loop, x, grid, stop);
  loop.finish();
  loop.finish_limits(t0);
  result.integrator_steps = run.steps;
  result.stop_time = run.stop_time;
  if (run.stop == internal::KernelStop::kInterrupted) {
    result.status = SimulationStatus::kInterrupted;
  } else if (run.stop == internal::KernelStop::kBlowUp) {
    result.status = SimulationStatus::kBlowUp;
  } else if (run.stop == internal::KernelStop::kRefused) {
    result.status = SimulationStatus::kOutOfRope;
    result.stop_reason = run.reason;
  }
  result.energy_input = x[kEnergy];
  result.energy_dissipated = x[kEnergy + 1];
  result.energy_gear_loss = x[kEnergy + 2];
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace cdpr
