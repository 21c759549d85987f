/// @file
/// Closed-loop simulation: carrier + drive trains (dynamics.hpp), the seed's local PD law per
/// motor (eq. 22) with optional inverse-dynamics feedforward, zero-order hold between control
/// ticks, RK4 or adaptive Dormand-Prince integration, and per-step event flags.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "cdpr/dynamics/dynamics.hpp"
#include "cdpr/sim/disturbance.hpp"
#include "cdpr/trajectory/trajectory.hpp"

namespace cdpr {

/// Events flagged per output sample (bit mask) and counted in the summary.
enum class Event : unsigned {
  kSlackRope = 1U << 0,          ///< a rope-run tension below the model's min_tension
  kVoltageSaturation = 1U << 1,  ///< the controller asked for more than the supply voltage
  kCurrentSaturation = 1U << 2,  ///< the current limit cut the voltage (or was exceeded, L > 0)
  kLeftWorkspace = 1U << 3,      ///< the carrier left the box or rose to the anchor plane
  kSingularJacobian = 1U << 4,   ///< J numerically singular
  kBlowUp = 1U << 5,             ///< NaN or a state beyond the blow-up limit: the run stops
  /// Actuator limits (DriveLimits), checked at every integration step; a sample is flagged when
  /// some step since the previous sample was over the limit.
  kTorqueLimit = 1U << 6,   ///< gearbox output torque over its repeated peak (or rated) torque
  kCurrentLimit = 1U << 7,  ///< motor current over its peak (stall) current
  kSpeedLimit = 1U << 8,    ///< motor speed over its max., or over the gearbox's max. input speed
};
inline constexpr int kNumEventKinds = 9;
/// snake_case name of event bit k (0..kNumEventKinds-1): "slack_rope", "voltage_saturation", ...
[[nodiscard]] const char* event_name(int k) noexcept;

/// The seed's local PD law per motor (eq. 22), on winding-positive angles q = -theta:
/// u_i = K_lp,i (q_i_ref - q_i) + K_lv,i (q_i_ref' - q_i') [+ u_ff,i], saturated at the supply.
struct ControllerSettings {
  Vec3 kp{Vec3::Zero()};    ///< K_lp [V/rad]
  Vec3 kv{Vec3::Zero()};    ///< K_lv [V s/rad]
  bool feedforward{false};  ///< add the inverse-dynamics voltage of the reference (eq. 21)
  double period{1e-3};      ///< control period [s]; 0 = continuous-time control
};

enum class IntegratorKind { kRk4, kDopri5 };

struct IntegratorSettings {
  IntegratorKind kind{IntegratorKind::kRk4};
  double step{1e-4};      ///< RK4 step, or the first trial step of Dormand-Prince [s]
  double rel_tol{1e-8};   ///< Dormand-Prince relative tolerance
  double abs_tol{1e-10};  ///< Dormand-Prince absolute tolerance
};

struct SimulationSettings {
  MomentMapping mapping{MomentMapping::kExact};
  ControllerSettings controller;
  IntegratorSettings integrator;
  double duration{0.0};                  ///< simulated time from the trajectory's start [s]
  double output_period{1e-3};            ///< time between recorded samples [s]
  std::optional<Vec3> initial_position;  ///< default: the trajectory's start, at rest
  double blow_up_limit{1e6};             ///< |state| beyond this counts as a blow-up
};

/// One recorded instant.
struct SimulationSample {
  double t{0.0};                    ///< [s]
  Vec3 position{Vec3::Zero()};      ///< carrier [m]
  Vec3 position_ref{Vec3::Zero()};  ///< [m]
  Vec3 velocity{Vec3::Zero()};      ///< [m/s]
  Vec3 angles{Vec3::Zero()};        ///< winch angles theta [rad]
  Vec3 angles_ref{Vec3::Zero()};    ///< [rad]
  Vec3 voltage{Vec3::Zero()};       ///< applied u [V]
  Vec3 voltage_ref{Vec3::Zero()};   ///< inverse-dynamics voltage of the reference [V]
  Vec3 current{Vec3::Zero()};       ///< [A]
  Vec3 torques{Vec3::Zero()};       ///< rope load torques M [N m]
  RunVector tensions;               ///< with the model's pretension [N]
  RunVector tensions_ref;           ///< inverse-dynamics tensions of the reference [N]
  /// Per internal loop: the loop tensions that would keep every run taut here, the other loops
  /// at the model's pretension (TensionFeasibility::lower/upper) [N].
  LoopVector loop_lower, loop_upper;
  double tension_margin{0.0};      ///< TensionFeasibility::margin: < 0 means slack for any alpha
  SegmentVector line_forces;       ///< tension of each geometric line on the carrier [N]
  Vec3 disturbance{Vec3::Zero()};  ///< [N]
  double energy_residual{0.0};     ///< stored - (input - dissipated) since t = 0 [J]
  unsigned events{0};              ///< Event bits
};

enum class SimulationStatus {
  kCompleted,  ///< ran to the requested duration
  kBlowUp,     ///< stopped by a numerical blow-up; samples hold the run up to it
  kOutOfRope,  ///< stopped: a winch drum would run empty or overfull (models with drums)
};
/// "completed", "blow_up", "out_of_rope".
[[nodiscard]] const char* to_string(SimulationStatus status);

/// The quantities checked against the drives' limits (simulate(), every integration step).
enum class LimitKind {
  kGearTorque,    ///< |gearbox output torque| = |M - J_d theta''| / belt ratio [N m]
  kMotorCurrent,  ///< |i| [A]
  kMotorSpeed,    ///< |motor shaft speed| = N |theta'| [rad/s]
};
inline constexpr int kNumLimitKinds = 3;
inline constexpr int kMaxLimitIntervals = 32;

/// A stretch of steps over a limit.
struct LimitInterval {
  double t_start{0.0};     ///< first step over the limit [s]
  double t_end{0.0};       ///< last step over the limit [s]
  double peak_ratio{0.0};  ///< max value / limit inside [-]
};

/// One limit quantity of one winch over a run (fixed size: the step loop does not allocate).
struct LimitTrace {
  /// The event threshold: gearbox repeated-peak torque (else rated), motor peak current, the
  /// lower of motor max. speed and gearbox max. input speed. Absent: none given, nothing flagged.
  std::optional<double> limit;
  double peak{0.0};        ///< max |value| over the run (unit of the quantity)
  double t_peak{0.0};      ///< [s]
  double rms{0.0};         ///< time RMS of |value| over the run (thermal load)
  double time_over{0.0};   ///< time spent over the limit [s]
  int intervals_total{0};  ///< stretches over the limit; closer than an output period are merged
  int num_intervals{0};    ///< how many of them `intervals` holds (the first kMaxLimitIntervals)
  std::array<LimitInterval, kMaxLimitIntervals> intervals{};
};
/// limits[kind][winch], kind as LimitKind.
using LimitTraces = std::array<std::array<LimitTrace, kNumWinches>, kNumLimitKinds>;

struct SimulationResult {
  SimulationStatus status{SimulationStatus::kCompleted};
  std::vector<SimulationSample> samples;
  std::array<int, kNumEventKinds> event_counts{};  ///< samples flagged with each event
  LimitTraces limits{};  ///< actuator-limit quantities, checked at every integration step
  long integrator_steps{0};
  long rhs_evaluations{0};
  double wall_time_s{0.0};
  double energy_input{0.0};       ///< integral of sum u i + F_ext . p' [J]
  double energy_dissipated{0.0};  ///< integral of R i^2 + b q'^2 + gear loss [J]
  double energy_gear_loss{0.0};   ///< integral of the gear loss alone [J]
  /// Lowest gear loss energy of any one mesh since t = 0, over every integration step: 0 (to
  /// rounding) for passive meshes, negative where a constant-eta mesh creates energy [J].
  double gear_loss_min{0.0};
  /// Energy the meshes created: the integral of their negative loss powers [J].
  double gear_energy_created{0.0};
  std::optional<DynamicsState> blow_up_state;  ///< the last finite state before a blow-up
  double blow_up_time{0.0};
  double stop_time{0.0};    ///< kOutOfRope: start of the control tick that could not be taken
  std::string stop_reason;  ///< kOutOfRope: which winch, how much rope, its range
};

/// A reference that cannot be tracked, found before simulating.
struct TrajectoryIssue {
  double t{0.0};
  Vec3 position{Vec3::Zero()};
  std::string reason;
};

/// Samples the reference every `period` seconds and returns the first sample that leaves the
/// workspace box or needs a rope-run tension below min_tension with the model's pretension
/// (inverse dynamics with the disturbance), or nothing. For a slack reference the reason says
/// which constant pretensions would keep the whole reference taut, or that none would.
[[nodiscard]] std::optional<TrajectoryIssue> check_trajectory(
    const RobotModel& model, const DriveTrains& drives, MomentMapping mapping,
    const Trajectory& trajectory, const Disturbance& disturbance, double period, double duration);

/// The constant loop tensions that keep a reference taut (RobotModel::pretension()).
struct PretensionRange {
  /// Per loop j: every alpha_j in [lower_j, upper_j] (the other loops at the model's pretension)
  /// keeps every run >= min_tension at every check instant; lower > upper when none does [N].
  LoopVector lower, upper;
  bool feasible_everywhere{true};  ///< at every instant some pretension keeps every run taut
};

/// PretensionRange over the reference at the check instants (as check_trajectory()). Stops
/// early with what it has when the reference leaves the box or meets a singularity.
[[nodiscard]] PretensionRange reference_pretension_range(
    const RobotModel& model, const DriveTrains& drives, MomentMapping mapping,
    const Trajectory& trajectory, const Disturbance& disturbance, double period, double duration);

/// Throws InvalidArgument naming the first bad setting (see simulate()).
void validate_simulation_settings(const RobotModel& model, const DriveTrains& drives,
                                  const SimulationSettings& settings);

/// Runs the closed loop. Throws InvalidArgument for bad settings (non-positive steps, a duration
/// <= 0, zero gains with a moving reference, ...). Numerical trouble is reported, not thrown.
[[nodiscard]] SimulationResult simulate(const RobotModel& model, const DriveTrains& drives,
                                        const Trajectory& trajectory,
                                        const Disturbance& disturbance,
                                        const SimulationSettings& settings);

/// Hadamard ratio |det J| / prod(row norms) in [0, 1]: a cheap scale-free singularity measure.
[[nodiscard]] double hadamard_ratio(const Mat3& J) noexcept;
inline constexpr double kSingularHadamardRatio = 1e-8;

}  // namespace cdpr
