/// @file
/// Closed-loop simulation: carrier + drive trains (dynamics.hpp), the seed's local PD law per
/// motor (eq. 22) with optional inverse-dynamics feedforward, zero-order hold between control
/// ticks, RK4 or adaptive Dormand-Prince integration, and per-step event flags.
#pragma once

#include <array>
#include <atomic>
#include <complex>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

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
  kTensionLimit = 1U << 9,  ///< a rope-run tension over the model's max_tension (rated load)
};
inline constexpr int kNumEventKinds = 10;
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

/// Smallest Dormand-Prince tolerances a scenario may ask for. A double resolves 2.2e-16 of a
/// value and one step's error estimate carries the rounding of its seven stages (tens of ulps),
/// so below about 1e-14 the estimate is rounding noise: the step shrinks until t + h == t and
/// the run never ends.
inline constexpr double kMinRelTol = 1e-14;
inline constexpr double kMinAbsTol = 1e-14;  ///< in the state's SI units (m, m/s, A)

struct IntegratorSettings {
  IntegratorKind kind{IntegratorKind::kRk4};
  double step{1e-4};      ///< RK4 step, or the first trial step of Dormand-Prince [s]
  double rel_tol{1e-8};   ///< Dormand-Prince relative tolerance
  double abs_tol{1e-10};  ///< Dormand-Prince absolute tolerance
};

/// How a run starts (docs/dynamics.md sec. 8).
enum class InitialState {
  /// At rest at the static equilibrium of the closed loop with the reference held at its start
  /// (closed_loop_equilibrium()): the PD droop is there from t0 and nothing falls.
  kEquilibrium,
  /// At rest at the reference start (or initial_position): the carrier sags until the PD error
  /// builds up the holding voltage (the behaviour before the equilibrium start).
  kRestAtReference,
};
/// "equilibrium", "rest_at_reference".
[[nodiscard]] const char* to_string(InitialState state) noexcept;
[[nodiscard]] std::optional<InitialState> initial_state_from_string(std::string_view text) noexcept;

struct SimulationSettings {
  MomentMapping mapping{MomentMapping::kExact};
  ControllerSettings controller;
  IntegratorSettings integrator;
  double duration{0.0};        ///< simulated time from the trajectory's start [s]
  double output_period{1e-3};  ///< time between recorded samples [s]
  InitialState initial_state{InitialState::kEquilibrium};
  /// Start at rest here; needs kRestAtReference. Default: the trajectory's start.
  std::optional<Vec3> initial_position;
  double blow_up_limit{1e6};  ///< |state| beyond this counts as a blow-up
  /// Around the motors, and their windings' temperature at the start [degC] (WindingTrace).
  double ambient_temperature{kResistanceReferenceTemperature};
};

/// Most columns a ReferenceSource adds to a recorded sample (SimulationSample::source_columns).
inline constexpr int kMaxSourceColumns = 12;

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
  /// What a ReferenceSource adds at this instant (ReferenceSource::columns()); unused otherwise.
  std::array<double, kMaxSourceColumns> source_columns{};
};

enum class SimulationStatus {
  kCompleted,    ///< ran to the requested duration
  kBlowUp,       ///< stopped by a numerical blow-up; samples hold the run up to it
  kOutOfRope,    ///< stopped: a winch drum would run empty or overfull (models with drums)
  kInterrupted,  ///< stopped on request (RunHooks::stop, e.g. SIGINT); samples up to stop_time
};
/// "completed", "blow_up", "out_of_rope", "interrupted".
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

/// The motor winding's temperature over a run, a state of the run where the drive's data give
/// the two-node network (DriveLimits::has_thermal_network(); docs/dynamics.md sec. 13): the
/// winding (C_w = tau_w / R_th1) and the housing (C_h = tau_m / R_th2) heated by the winding's
/// loss R_25 (1 + alpha_Cu (T_w - 25 degC)) i^2, from the ambient temperature at t0.
struct WindingTrace {
  bool modelled{false};         ///< the drive gives the network; otherwise nothing below is set
  double temperature_max{0.0};  ///< max T_w over every step point [degC]
  double t_max{0.0};            ///< [s]
  double temperature_end{0.0};  ///< T_w at the last step point [degC]
  double housing_end{0.0};      ///< T_h at the last step point [degC]
  double time_over{0.0};        ///< time with T_w above the motor's maximum [s]
};
using WindingTraces = std::array<WindingTrace, kNumWinches>;

/// One event kind over a run, seen at every step point: the start of every integration step (RK4)
/// or every accepted step (Dormand-Prince), every control tick and every recorded sample.
struct EventTrace {
  long steps{0};  ///< step points where it held
  long samples{
      0};  ///< recorded samples flagged (some step point since the previous sample held it)
  /// The first instant it held [s], located between the step points where it began by linear
  /// interpolation of its margin (slack: least tension - min_tension; singular: Hadamard ratio -
  /// threshold; limits: limit - value), at the step point for the others. NaN: never.
  double t_first{std::numeric_limits<double>::quiet_NaN()};
  double time{0.0};  ///< time spent in it, each step point weighted by the time to the next [s]
  int intervals{0};  ///< separate stretches of consecutive step points
};

/// Extrema and time averages of a run over every step point (as EventTrace), whatever is recorded.
struct RunStatistics {
  long step_points{0};              ///< instants checked
  double carrier_error_max{0.0};    ///< max |p - p_ref| [m]
  double t_carrier_error_max{0.0};  ///< [s]
  double carrier_error_rms{0.0};    ///< time RMS of |p - p_ref| [m]
  double motor_error_max{0.0};      ///< max |theta - theta_ref| over the motors [rad]
  double voltage_max{0.0};          ///< max |u| applied [V]
  double current_max{0.0};          ///< max |i| [A]
  double tension_min{std::numeric_limits<double>::infinity()};   ///< least run tension [N]
  double t_tension_min{0.0};                                     ///< [s]
  double tension_max{-std::numeric_limits<double>::infinity()};  ///< [N]
  double t_tension_max{0.0};                                     ///< [s]
  double energy_residual_max{0.0};  ///< max |stored - (input - dissipated)| [J]
  /// Least TensionFeasibility::margin: < 0 means some instant had no taut pretension [N].
  double tension_margin_min{std::numeric_limits<double>::infinity()};
  /// Per loop: the constant loop tensions that keep every run taut at every step point (the
  /// other loops at the model's pretension); lower > upper when none does [N].
  LoopVector loop_lower, loop_upper;
};

/// Receives every recorded sample as the run produces it, in time order. With a sink, simulate()
/// keeps no samples itself (SimulationResult::samples stays empty): memory does not grow with the
/// run's duration.
class SampleSink {
 public:
  virtual ~SampleSink() = default;
  virtual void write(const SimulationSample& sample) = 0;
};

/// A reference computed while the run goes, e.g. an online trajectory generator that replans
/// every control period (cdprsim track, docs/tracking.md). It replaces the Trajectory as the
/// reference of the controller, the checks and the samples; the Trajectory passed to simulate()
/// still gives the start (time and position). Needs sampled control (period > 0).
class ReferenceSource {
 public:
  virtual ~ReferenceSource() = default;
  /// Called at every control tick t_k, in time order and first at the start, before any
  /// sample() at or after t_k: an online generator replans here.
  virtual void control_tick(double t) = 0;
  /// The reference at t, for t within the tick that began at the last control_tick().
  [[nodiscard]] virtual TrajectorySample sample(double t) const = 0;
  /// Every step point (as RunStatistics), in time order, with the carrier's state there: for
  /// the source's own checks (a camera's view error, ...).
  virtual void observe(double t, const Vec3& position, const Vec3& velocity) = 0;
  /// Fills the source's columns of a recorded sample at t with the carrier at `position`;
  /// returns how many (at most kMaxSourceColumns).
  virtual int columns(double t, const Vec3& position, std::span<double> out) const = 0;
};

/// Optional connections of a run to its caller.
struct RunHooks {
  SampleSink* sink{nullptr};  ///< null: the samples are kept in SimulationResult::samples
  /// Polled once per control tick (async-signal-safe to set from a signal handler): when true the
  /// run stops with status kInterrupted, its last sample at the tick's start.
  const std::atomic<bool>* stop{nullptr};
  /// Non-null: the reference (instead of the trajectory's samples); see ReferenceSource.
  ReferenceSource* reference{nullptr};
};

struct SimulationResult {
  SimulationStatus status{SimulationStatus::kCompleted};
  std::vector<SimulationSample> samples;            ///< empty when a SampleSink received them
  long samples_recorded{0};                         ///< samples produced (kept or sent to the sink)
  std::array<int, kNumEventKinds> event_counts{};   ///< samples flagged with each event
  std::array<EventTrace, kNumEventKinds> events{};  ///< each event over every step point
  RunStatistics statistics;                         ///< extrema over every step point
  LimitTraces limits{};      ///< actuator-limit quantities, checked at every integration step
  WindingTraces windings{};  ///< winding temperatures, integrated over every integration step
  long integrator_steps{0};
  double simulated_time{0.0};  ///< from the start to the last step point [s]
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
  /// Where the carrier started (at rest) and its distance from the reference start, the droop
  /// |p(t0) - p_ref(t0)| [m] (0 for kRestAtReference without initial_position).
  Vec3 initial_position{Vec3::Zero()};
  double initial_droop{0.0};
  /// kEquilibrium: the Newton solve converged. Otherwise the run started at the reference start.
  bool equilibrium_converged{false};
  std::optional<DynamicsState> blow_up_state;  ///< the last finite state before a blow-up
  Vec3 blow_up_current{Vec3::Zero()};          ///< the current recorded with that state [A]
  double blow_up_time{0.0};
  /// kOutOfRope: start of the control tick that could not be taken; kInterrupted: the time the
  /// run stopped at (its last sample) [s]
  double stop_time{0.0};
  std::string stop_reason;  ///< kOutOfRope: which winch, how much rope, its range
};

/// A reference that cannot be tracked, found before simulating.
struct TrajectoryIssue {
  double t{0.0};
  Vec3 position{Vec3::Zero()};
  std::string reason;
  /// The scan was stopped (check_trajectory()'s `stop`) at t: no verdict on the reference.
  bool interrupted{false};
};

/// The largest rope-run tension a reference needs (inverse dynamics with the disturbance and the
/// model's pretension, at the check instants of check_trajectory()) and where.
struct RequiredTension {
  double value{0.0};  ///< [N]; 0 when no instant was checked
  double t{0.0};      ///< [s]
  Vec3 position{Vec3::Zero()};
  int run{-1};  ///< index into RobotModel::spec().runs; -1 when no instant was checked
};

/// Samples the reference every `period` seconds and returns the first sample that leaves the
/// workspace box, or the first that needs a rope-run tension below min_tension (slack) or above
/// max_tension (over the rope's rated load) with the model's pretension (inverse dynamics with
/// the disturbance), or nothing. For a slack reference the reason says which constant
/// pretensions would keep the whole reference taut, or that none would. *peak (if given)
/// receives the largest required tension over the instants checked (up to a box or singularity
/// issue, where the scan stops). A raised `stop` (polled every 4096 instants: a long reference
/// takes a while) ends the scan with an issue marked `interrupted`.
[[nodiscard]] std::optional<TrajectoryIssue> check_trajectory(
    const RobotModel& model, const DriveTrains& drives, MomentMapping mapping,
    const Trajectory& trajectory, const Disturbance& disturbance, double period, double duration,
    RequiredTension* peak = nullptr, const std::atomic<bool>* stop = nullptr);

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
                                        const SimulationSettings& settings,
                                        const RunHooks& hooks = {});

/// The PD law (eq. 22) + the feedforward voltage u_ff, before the amplifier: the carrier at
/// (p, p') against the reference sample `ref` [V]. *theta_rate receives theta' = J p' [rad/s].
[[nodiscard]] Vec3 pd_voltage(const RobotModel& model, const ControllerSettings& controller,
                              const TrajectorySample& ref, const Vec3& position,
                              const Vec3& velocity, const Vec3& feedforward = Vec3::Zero(),
                              Vec3* theta_rate = nullptr);

/// The amplifier: the supply limit and, for L = 0 drives with a current limit, the band
/// k_e q' -+ R i_max around the back-EMF. Sets Event bits in *flags.
/// @param[in] theta_rate winch rates theta' [rad/s]
[[nodiscard]] Vec3 amplifier_voltage(const DriveTrains& drives, Vec3 voltage,
                                     const Vec3& theta_rate, unsigned* flags = nullptr);

/// The carrier at rest in the closed loop with the reference held at `reference`.
struct ClosedLoopEquilibrium {
  Vec3 position{Vec3::Zero()};  ///< [m]
  Vec3 current{Vec3::Zero()};   ///< steady armature currents u / R [A]
  Vec3 voltage{Vec3::Zero()};   ///< applied (after the amplifier) [V]
  double droop{0.0};            ///< |position - reference| [m]
  double residual{0.0};         ///< |p''| at the solution [m/s^2]
  int iterations{0};
  bool converged{false};
};

/// Static equilibrium of the closed loop: p with p'' = 0 at p' = 0, where the PD voltage of the
/// error to the held reference (+ the feedforward's holding voltage when it is on) drives the
/// steady currents u / R whose drum torques hold gravity + F_ext (forward_dynamics() with the
/// mesh at rest, DriveTrain::at_rest()). Newton on the three coordinates of p with a
/// central-difference Jacobian of p''; starts at the reference. Allocation-free.
/// @param[in] reference held reference position [m]
/// @param[in] external_force F_ext [N]
[[nodiscard]] ClosedLoopEquilibrium closed_loop_equilibrium(const RobotModel& model,
                                                            const DriveTrains& drives,
                                                            const SimulationSettings& settings,
                                                            const Vec3& reference,
                                                            const Vec3& external_force);

/// The continuous-time closed loop with the reference held at `reference` (no zero-order hold):
/// x = (p, p', i of the drives with L > 0), dim 6 + their number; returns x'.
[[nodiscard]] Eigen::VectorXd closed_loop_rhs(const RobotModel& model, const DriveTrains& drives,
                                              const SimulationSettings& settings,
                                              const Vec3& reference, const Vec3& external_force,
                                              const Eigen::VectorXd& x);

/// A = dx'/dx of closed_loop_rhs() by central differences with step h on every entry (m, m/s,
/// A): truncation ~h^2, round-off ~1e-16 |x'| / h, both far below A's entries at h = 1e-6.
[[nodiscard]] Eigen::MatrixXd closed_loop_jacobian(
    const RobotModel& model, const DriveTrains& drives, const SimulationSettings& settings,
    const Vec3& reference, const Vec3& external_force, const Eigen::VectorXd& x, double h = 1e-6);

/// One mode of a linear system x' = A x.
struct ClosedLoopMode {
  std::complex<double> eigenvalue;  ///< lambda [1/s]
  double natural_frequency{0.0};    ///< |lambda| [rad/s]
  double damping_ratio{0.0};        ///< -Re(lambda) / |lambda| [-] (1 for a real stable root)
};

/// Eigenvalues of A (Eigen::EigenSolver): one entry per real eigenvalue and one per complex
/// conjugate pair (the one with Im > 0), by rising natural frequency.
[[nodiscard]] std::vector<ClosedLoopMode> modes_of(const Eigen::MatrixXd& A);

/// The closed loop linearised about its static equilibrium at a held reference (continuous
/// time: the zero-order hold of a control period T_c > 0 is ignored).
struct ClosedLoopModes {
  ClosedLoopEquilibrium equilibrium;
  Eigen::MatrixXd system_matrix;      ///< A at the equilibrium
  std::vector<ClosedLoopMode> modes;  ///< modes_of(A)
};
[[nodiscard]] ClosedLoopModes closed_loop_modes(const RobotModel& model, const DriveTrains& drives,
                                                const SimulationSettings& settings,
                                                const Vec3& reference, const Vec3& external_force);

/// Hadamard ratio |det J| / prod(row norms) in [0, 1]: a cheap scale-free singularity measure.
[[nodiscard]] double hadamard_ratio(const Mat3& J) noexcept;
inline constexpr double kSingularHadamardRatio = 1e-8;

}  // namespace cdpr
