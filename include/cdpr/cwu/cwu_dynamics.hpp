/// @file
/// Dynamics and PD control of one cable winding/unwinding (CWU) system (seed sec. 3.5-3.7, eqs.
/// 32-40; CWUSOFT's parts 2 and 3): a winch of any geometry (winch_geometry.hpp), a load of mass
/// m hanging on the vertical line below the pulley, and a DC drive train (drive_train.hpp).
///
/// Signs as in cwu_kinematics.hpp: y is the load height (up-positive), theta the winding angle
/// (positive while winding = lifting, also the motor's positive direction), M the rope torque on
/// the shaft in the winding sense (M = -F R_eff, negative while the rope pulls).
///
/// Model. The kinematic form (exact, physical, seed_literal) gives the holonomic relation
/// y = y0 + G(theta) with R_eff = dG/dtheta (CwuKinematics). Hence
///   y'  = R_eff theta',   y'' = R_eff theta'' + R_eff,theta theta'^2,
///   F   = m (g + y'')                      (rope force, positive when taut),
///   I theta'' = k_t i - b theta' + M,   M = -F R_eff,
/// i.e. (I + m R_eff^2) theta'' = k_t i - b theta' - m R_eff (g + R_eff,theta theta'^2),
///   u = R i + L di/dt + k_e theta'      (L = 0: i = (u - k_e theta') / R, algebraic).
/// R_eff,theta = dR_eff/dtheta is a central difference of R_eff with h = 1e-6 rad (one-sided next
/// to a jump of R, or at the ends of the range). The equations are Lagrange's for
/// T = 1/2 I theta'^2 + 1/2 m y'^2, V = m g y, so they conserve energy where G is C1.
///
/// Control (seed eq. 35 + PD on theta): at every control instant t_k (zero-order hold of period
/// `period`; 0 = continuous, evaluated in every RK4 stage)
///   u = K_p (theta_ref - theta) + K_v (theta_ref' - theta') [+ u_ff],
/// theta_ref(t) = G^-1(y_ref(t) - y0) of the same kinematic form (the reference kinematics,
/// CWUSOFT part 1), theta_ref' = y_ref' / R_eff. The optional feedforward is the inverse model
/// of the reference: theta_ref'' = (y_ref'' - R_eff,theta theta_ref'^2) / R_eff,
/// i_ff = [(I + m R_eff^2) theta_ref'' + b theta_ref' + m R_eff (g + R_eff,theta theta_ref'^2)] /
/// k_t, u_ff = R i_ff + L di_ff/dt + k_e theta_ref' (di_ff/dt by a 1e-4 s central difference). |u|
/// is clipped to voltage_max (event kVoltageSaturation). With current_max > 0 and L = 0 the
/// amplifier limits the current continuously (its current loop is far faster than the control
/// period): the motor sees u cut to k_e theta' -+ R i_max, still within the supply, and a step
/// where that cut acts is flagged kCurrentSaturation; with L > 0 the current is a state and a
/// step with |i| > i_max is flagged kCurrentSaturation.
///
/// Integration: fixed-step RK4 on (theta, theta', i) plus two energy integrals; the step divides
/// the control period. Initial state: theta = 0 at rest (the reference's start), i the current
/// that holds the load (m g R_eff / k_t) when L > 0.
///
/// Energy balance (docs/dynamics.md sec. 6 for one winch):
///   E_in = integral u i,  E_diss = integral R i^2 + b theta'^2 + (1/eta - 1) k_t i theta',
///   E = 1/2 I theta'^2 + 1/2 m y'^2 + m g (y - y0) + 1/2 L i^2,
///   residual = E(t) - E(0) - (E_in - E_diss).
/// Its rate is (k_e - k_t/eta) i theta' = N (C_E - C_M) i theta', zero for C_M = C_E in SI: then
/// the residual is integration error only. On a jumpy winch (standard drum, multi-row with
/// riser_angle 0) y' jumps with R at a jump while theta' is continuous; the step change
/// 1/2 m (R_eff+^2 - R_eff-^2) theta'^2 of the load's kinetic energy is not resolved by the model
/// and is booked in `jump_energy` (and taken out of the residual).
///
/// Events: voltage saturation (counted per control period), slack rope F < 0 (counted per
/// integrator step; the model then no longer holds, the run continues), out of the winch's
/// range (theta outside [theta_min, theta_max]: the run stops, status kOutOfRange).
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "cdpr/cwu/cwu_kinematics.hpp"
#include "cdpr/cwu/winch_geometry.hpp"
#include "cdpr/dynamics/drive_train.hpp"
#include "cdpr/trajectory/trajectory.hpp"

namespace cdpr {

/// PD (+ feedforward) on the winding angle.
struct CwuControllerSettings {
  double kp{0.0};           ///< K_p [V/rad], > 0
  double kv{0.0};           ///< K_v [V s/rad], >= 0
  bool feedforward{false};  ///< add the inverse-model voltage u_ff
  double period{1e-3};      ///< zero-order-hold period [s], >= 0 (0 = continuous)
};

struct CwuDynamicsSettings {
  CwuForm form{CwuForm::kExact};
  double load_mass{0.0};  ///< m [kg], > 0
  double gravity{9.81};   ///< g [m/s^2]
  CwuControllerSettings controller;
  double step{1e-4};           ///< RK4 step [s], > 0, <= period (rounded down to divide it)
  double output_period{1e-3};  ///< time between samples [s], a whole multiple of the step (rounded)
  double duration{0.0};        ///< simulated time from the trajectory's start [s]; 0 = its length
  /// The simulated time of a run of `trajectory` [s]: duration, or the trajectory's length.
  [[nodiscard]] double run_duration(const Trajectory& trajectory) const noexcept {
    return duration > 0.0 ? duration : trajectory.duration();
  }
};

/// Event bits of a sample (or of a step).
enum class CwuDynamicsEvent : unsigned {
  kVoltageSaturation = 1U << 0,
  kSlackRope = 1U << 1,
  kOutOfRange = 1U << 2,
  kCurrentSaturation = 1U << 3,
  kTorqueLimit = 1U << 4,   ///< gearbox output torque over its repeated-peak (or rated) torque
  kCurrentLimit = 1U << 5,  ///< motor current over its peak current
  kSpeedLimit = 1U << 6,    ///< motor speed over the motor's or the gearbox input's maximum
};

/// The peak of one rated quantity of the CWU drive over every integrator step.
struct CwuLimitPeak {
  std::optional<double> limit;  ///< the rating checked (absent: the data give none)
  double peak{0.0};             ///< max over the steps, in the rating's unit
  double t_peak{0.0};           ///< [s]
  int steps_over{0};            ///< integrator steps above the rating
};

enum class CwuDynamicsStatus { kCompleted, kOutOfRange, kInterrupted };
/// "completed", "out_of_range", "interrupted".
[[nodiscard]] std::string to_string(CwuDynamicsStatus status);

/// One time-series row (the columns of the CLI's timeseries.csv).
struct CwuDynamicsSample {
  double t{0.0};                 ///< [s]
  double y{0.0};                 ///< load height [m]
  double y_ref{0.0};             ///< reference height [m]
  double y_dot{0.0};             ///< [m/s]
  double theta{0.0};             ///< [rad]
  double theta_ref{0.0};         ///< [rad]
  double theta_dot{0.0};         ///< [rad/s]
  double theta_dot_ref{0.0};     ///< [rad/s]
  double radius{0.0};            ///< R [m]
  double radius_dot{0.0};        ///< R' = dR/dtheta theta' [m/s]
  double effective_radius{0.0};  ///< R_eff [m]
  double l_w{0.0};               ///< [m]
  double l_w_dot{0.0};           ///< [m/s]
  double gamma{0.0};             ///< [rad]
  double gamma_dot{0.0};         ///< [rad/s]
  double c_theta{0.0};           ///< axial position (multi-row) [m]
  double torque{0.0};            ///< M = -F R_eff [N m]
  double voltage{0.0};           ///< u applied [V]
  double current{0.0};           ///< i [A]
  double force{0.0};             ///< F [N]
  double energy_residual{0.0};   ///< [J]
  double gear_torque{0.0};       ///< |gearbox output torque| = |I_d theta'' + F R_eff| / belt [N m]
  bool current_limited{false};   ///< the amplifier's current limit cut u at this instant
  WindingPhase phase;
  unsigned events{0};  ///< CwuDynamicsEvent bits seen since the previous sample
};

struct CwuDynamicsSummary {
  double theta_total{0.0};          ///< theta(end) - theta(0) [rad]
  double theta_dot_max{0.0};        ///< max |theta'| over the integrator steps [rad/s]
  double radius_initial{0.0};       ///< [m]
  double radius_final{0.0};         ///< [m]
  double torque_max{0.0};           ///< max |M| over the steps [N m]
  double voltage_max{0.0};          ///< max |u| [V]
  double current_max{0.0};          ///< max |i| [A]
  double load_error_max{0.0};       ///< max |y - y_ref| [m]
  double theta_error_max{0.0};      ///< max |theta - theta_ref| [rad]
  std::vector<CwuPhase> phases;     ///< in time order (boundary crossings, linear in the step)
  int saturated_periods{0};         ///< control periods (or stages, continuous) with |u| clipped
  int current_limited{0};           ///< integrator steps with u cut by the current limit (L = 0)
                                    ///< or with |i| > current_max (L > 0)
  int slack_steps{0};               ///< integrator steps with F < 0
  int out_of_range{0};              ///< 1 if the run left the winch's range
  int jumps{0};                     ///< jumps of R crossed
  double energy_input{0.0};         ///< E_in [J]
  double energy_dissipated{0.0};    ///< E_diss [J]
  double energy_gear_loss{0.0};     ///< the gear loss part of E_diss [J]
  double gear_loss_min{0.0};        ///< lowest gear loss energy since t0 over every step [J]
  double jump_energy{0.0};          ///< sum of the kinetic-energy steps at jumps [J]
  double energy_residual_max{0.0};  ///< max |residual| [J]
  long steps{0};                    ///< RK4 steps
  double wall_time_s{0.0};          ///< time spent in simulate_cwu [s]
  CwuLimitPeak gear_torque;         ///< [N m] (DriveTrain::limits)
  CwuLimitPeak motor_current;       ///< [A]
  CwuLimitPeak motor_speed;         ///< [rad/s]
};

struct CwuDynamicsResult {
  CwuForm form{CwuForm::kExact};
  CwuDynamicsStatus status{CwuDynamicsStatus::kCompleted};
  std::string message;    ///< why the run stopped early
  double stop_time{0.0};  ///< where it stopped early (status not kCompleted) [s]
  /// Every sample in time order, unless a CwuSampleSink took them (then empty).
  std::vector<CwuDynamicsSample> samples;
  CwuDynamicsSummary summary;  ///< of the simulated response
  CwuResult reference;         ///< the reference kinematics (CWUSOFT part 1)
};

/// Receives every sample as the run produces it, in time order, each instant once (a result
/// folder streams them to disk): with a sink the result keeps no samples, so memory does not grow
/// with the run's duration.
class CwuSampleSink {
 public:
  virtual ~CwuSampleSink() = default;
  virtual void write(const CwuDynamicsSample& sample) = 0;
};

/// Optional hooks of a run.
struct CwuRunHooks {
  CwuSampleSink* sink{nullptr};            ///< null: the samples are kept in the result
  const std::atomic<bool>* stop{nullptr};  ///< set: stop at the next control instant (interrupted)
};

/// Simulates the closed loop from the trajectory's start for settings.duration. Throws
/// InvalidArgument for bad settings or drive data (naming the field); a run that leaves the winch
/// range, blows up or is stopped through hooks.stop is reported in the result, with the samples
/// up to where it stopped.
[[nodiscard]] CwuDynamicsResult simulate_cwu(const WinchGeometry& geometry, const DriveTrain& drive,
                                             const Trajectory& trajectory,
                                             const CwuDynamicsSettings& settings,
                                             const CwuRunHooks& hooks = {});

}  // namespace cdpr
