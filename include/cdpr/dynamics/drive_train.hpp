/// @file
/// Motor + gearbox + drum of one winch, referred to the drum, the gear mesh's efficiency model,
/// and the seed's G_v, L_v, S_v (eq. 5; derivation in docs/dynamics.md).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string_view>
#include <vector>

#include "cdpr/model/robot_model.hpp"
#include "cdpr/types.hpp"

namespace cdpr {

/// How the gearbox efficiency eta enters the drive train (docs/dynamics.md sec. 6).
enum class GearEfficiencyModel {
  /// Passive mesh (default): power flowing from the motor to the drum loses (1 - eta), power
  /// flowing back from a load that drives the motor loses the same fraction, so the mesh never
  /// produces energy. The switch is a smooth blend over the mesh-power band (mesh_factor()).
  kPassive,
  /// The seed-literal reading: the load is reflected as M / (N eta) in both directions of power
  /// flow. It creates energy whenever the load back-drives the motor.
  kConstant,
  /// eta taken as 1: a lossless mesh.
  kIdeal,
};
/// "passive", "constant", "ideal".
[[nodiscard]] const char* to_string(GearEfficiencyModel model) noexcept;
[[nodiscard]] std::optional<GearEfficiencyModel> gear_efficiency_model_from_string(
    std::string_view text) noexcept;

/// Default half-width of the passive mesh's blend [W]: well below the tens of watts the seed's
/// drives transmit, wide enough that a 0.5 ms RK4 step resolves a reversal of power flow.
inline constexpr double kDefaultMeshPowerBand = 1.0;

/// Drum-referred coefficients of a drive train for one mesh factor e (see DriveTrain).
struct LumpedDrive {
  double torque_constant{0.0};  ///< e k_t [N m/A]
  double inertia{0.0};          ///< e I_m + I_d [kg m^2]
  double damping{0.0};          ///< e b_m [N m s/rad]
};

/// The ratings of one drive train where they apply: motor current and speed, gearbox output
/// torque and input speed (docs/model-format.md sec. 5). Absent: the motor or gearbox data give
/// none. Checked by simulate() at every integration step (Event::kTorqueLimit, ...).
struct DriveLimits {
  double motor_ratio{1.0};  ///< motor angle / drum angle, gearbox and belt [-]
  double belt_ratio{1.0};   ///< gearbox output angle / drum angle (a belt after the gearbox) [-]
  std::optional<double> current_nominal;        ///< max. continuous motor current [A]
  std::optional<double> current_peak;           ///< peak (stall) motor current [A]
  std::optional<double> motor_speed_max;        ///< [rad/s] at the motor shaft
  std::optional<double> gear_input_speed_max;   ///< [rad/s] at the gearbox input (motor shaft)
  std::optional<double> gear_torque_rated;      ///< gearbox output, continuous [N m]
  std::optional<double> gear_torque_peak;       ///< gearbox output, repeated peak [N m]
  std::optional<double> gear_torque_momentary;  ///< gearbox output, momentary [N m]
  // The motor's two-node thermal network (winding - housing - ambient), where the data give it
  // (WindingTrace, limit_monitor.hpp): R_th1, R_th2 [K/W], tau_w, tau_m [s], T_max [degC].
  std::optional<double> thermal_resistance_winding;
  std::optional<double> thermal_resistance_housing;
  std::optional<double> thermal_time_constant_winding;
  std::optional<double> thermal_time_constant_motor;
  std::optional<double> winding_temperature_max;
  /// All four network figures are given: the winding temperature is a state of the run.
  [[nodiscard]] bool has_thermal_network() const noexcept {
    return thermal_resistance_winding && thermal_resistance_housing &&
           thermal_time_constant_winding && thermal_time_constant_motor;
  }
};

/// Copper's resistance temperature coefficient [1/K], and the temperature at which the catalogue
/// states the terminal resistance [degC]: maxon's data give R at 25 degC and the formula
/// R(T) = R_25 (1 + alpha_Cu (T - 25 degC)) with alpha_Cu = 0.0039 1/K (maxon's motor data
/// explanations); IEC 60028's annealed copper has 0.00393 1/K at 20 degC.
inline constexpr double kAlphaCopper = 0.0039;
inline constexpr double kResistanceReferenceTemperature = 25.0;

/// Limits of a motor + gearbox. A torque rating of the motor becomes a current rating through
/// C_M where no current is given.
[[nodiscard]] DriveLimits drive_limits(const Motor& motor, const Gearbox& gearbox);

/// One drive train referred to the drum angle q (winding-positive, q = -theta).
///
/// Motor side (rotor and gear input, referred to the drum): I_m q'' = k_t i - b_m q' - N tau_in;
/// drum side: I_d q'' = tau_out - M, with M the rope load torque (pay-out sense); the mesh passes
/// tau_out = e N tau_in with the mesh factor e (eta or 1/eta by the direction of power flow, or a
/// blend). Eliminating tau_in gives, for a given e, the lumped form
///   (e I_m + I_d) q'' = e k_t i - e b_m q' - M,
/// and the electrical side u = R i + L di/dt + k_e q'. For a DC motor with gear ratio N
/// (models.md sec. 4): k_t = N C_M, k_e = N C_E, I_m = N^2 (J_rotor + J_gear), b_m = N^2 B.
struct DriveTrain {
  double resistance{0.0};       ///< R_a [ohm]
  double inductance{0.0};       ///< L_a [H]; 0: the current follows the voltage algebraically
  double torque_constant{0.0};  ///< k_t = N C_M, drum torque per ampere of a lossless mesh [N m/A]
  double back_emf{0.0};         ///< k_e, volts per drum rad/s [V s/rad]
  double motor_inertia{0.0};    ///< I_m, rotor + gear input referred to the drum [kg m^2]
  double drum_inertia{0.0};     ///< I_d, drum and what turns with it after the mesh [kg m^2]
  double motor_damping{0.0};    ///< b_m, motor viscous friction referred to the drum [N m s/rad]
  double voltage_max{0.0};      ///< supply limit [V], > 0
  double current_max{0.0};      ///< [A]; 0 = no limit
  double efficiency{1.0};       ///< gearbox efficiency eta, (0, 1]
  GearEfficiencyModel gear_model{GearEfficiencyModel::kPassive};
  double mesh_power_band{kDefaultMeshPowerBand};  ///< P_0 of the passive blend [W], > 0
  /// Motor and gearbox ratings (absent: no limit given; coefficient-only drives have none).
  DriveLimits limits;

  /// The mesh factor e at mesh power P = tau_out q' (power the gear delivers to the drum) [W]:
  /// passive eta^tanh(P / P_0) (eta while the motor drives, 1/eta while the load drives, 1 at
  /// P = 0), constant eta, ideal 1. The gear loss P (1/e - 1) is >= 0 for the passive mesh.
  [[nodiscard]] double mesh_factor(double mesh_power) const noexcept {
    return mesh_factor(mesh_power, std::log(efficiency));
  }
  /// The same with ln(eta) given (solve_mesh_factors takes the logarithm once per solve).
  [[nodiscard]] double mesh_factor(double mesh_power, double log_efficiency) const noexcept {
    return mesh_factor_and_slope(mesh_power, log_efficiency).value;
  }
  /// The mesh factor e and its slope de/dP [1/W] (0 where e is constant).
  struct FactorAndSlope {
    double value{1.0};
    double slope{0.0};
  };
  [[nodiscard]] FactorAndSlope mesh_factor_and_slope(double mesh_power,
                                                     double log_efficiency) const noexcept {
    switch (gear_model) {
      case GearEfficiencyModel::kPassive: {
        // tanh is exactly +-1 in double beyond |x| = 19.25: no exp there (most of a run's
        // meshes carry tens of watts against a band of about 1 W)
        const double x = mesh_power / mesh_power_band;
        if (x >= 20.0) return {efficiency, 0.0};
        if (x <= -20.0) return {1.0 / efficiency, 0.0};
        // tanh |x| = (1 - y) / (1 + y) with y = exp(-2 |x|): one exp where libm's tanh costs an
        // expm1 and more; its absolute error, a few 1e-16, is what e sees
        const double y = std::exp(-2.0 * std::abs(x));
        const double tanh_x = std::copysign((1.0 - y) / (1.0 + y), x);
        const double e = std::exp(log_efficiency * tanh_x);
        const double sech_sq = 4.0 * y / ((1.0 + y) * (1.0 + y));  // 1 - tanh^2
        return {e, e * log_efficiency * sech_sq / mesh_power_band};
      }
      case GearEfficiencyModel::kConstant:
        return {efficiency, 0.0};
      case GearEfficiencyModel::kIdeal:
        return {1.0, 0.0};
    }
    return {efficiency, 0.0};
  }
  /// Coefficients of the lumped equation at mesh factor e.
  [[nodiscard]] LumpedDrive lumped(double e) const noexcept {
    return {e * torque_constant, e * motor_inertia + drum_inertia, e * motor_damping};
  }
  /// The lumped coefficients while the carrier is held still (P = 0).
  [[nodiscard]] LumpedDrive at_rest() const noexcept { return lumped(mesh_factor(0.0)); }
  /// True kinetic inertia about the drum, I_m + I_d [kg m^2].
  [[nodiscard]] double total_inertia() const noexcept { return motor_inertia + drum_inertia; }
  /// Gear loss power at mesh power P and factor e: P (1/e - 1) [W].
  [[nodiscard]] static double gear_loss(double mesh_power, double e) noexcept {
    return mesh_power * (1.0 / e - 1.0);
  }

  /// The amplifier (one for every loop): the controller's voltage cut to the supply
  /// [-U_max, U_max]; sets *saturated when it cuts.
  [[nodiscard]] double supply_limited(double u, bool* saturated = nullptr) const noexcept {
    if (std::abs(u) <= voltage_max) return u;
    if (saturated != nullptr) *saturated = true;
    return std::copysign(voltage_max, u);
  }
  /// What an L = 0 amplifier with a current limit lets through: its current loop, far faster
  /// than the control period, keeps |i| = |u - emf| / R <= i_max at every instant; the supply
  /// still wins where the back-EMF alone exceeds it. emf = k_e q' [V]. Other drives pass u.
  [[nodiscard]] double current_limited(double u, double emf) const noexcept {
    if (!(current_max > 0.0 && inductance == 0.0)) return u;
    const double band = resistance * current_max;
    if (u >= emf - band && u <= emf + band) return u;
    return std::clamp(std::clamp(u, emf - band, emf + band), -voltage_max, voltage_max);
  }

  /// The seed's coefficients with L_a = 0 (eq. 5) while the motor drives (e = eta, or 1 for an
  /// ideal mesh): u = G_v q'' + L_v q' + S_v M.
  [[nodiscard]] double gv() const noexcept {
    const LumpedDrive l = lumped(motoring_factor());
    return resistance * l.inertia / l.torque_constant;
  }
  [[nodiscard]] double lv() const noexcept {
    const LumpedDrive l = lumped(motoring_factor());
    return back_emf + resistance * l.damping / l.torque_constant;
  }
  [[nodiscard]] double sv() const noexcept {
    return resistance / lumped(motoring_factor()).torque_constant;
  }

 private:
  [[nodiscard]] double motoring_factor() const noexcept {
    return gear_model == GearEfficiencyModel::kIdeal ? 1.0 : efficiency;
  }
};

/// The three drive trains of a robot, in winch order.
using DriveTrains = std::array<DriveTrain, kNumWinches>;

/// How a drive train's gear mesh is modelled (the scenario's `gear_efficiency` options).
struct GearOptions {
  GearEfficiencyModel model{GearEfficiencyModel::kPassive};
  double power_band{kDefaultMeshPowerBand};  ///< [W]
};

/// Drive train from motor, gearbox and drum data. Throws InvalidArgument on bad data.
/// @param[in] drum_inertia [kg m^2]
[[nodiscard]] DriveTrain make_drive_train(const Motor& motor, const Gearbox& gearbox,
                                          double drum_inertia, const GearOptions& gear = {});

/// Drive train with the seed's lumped coefficients given directly (L_a = 0, a lossless mesh).
/// The current is then in normalised units (R = 1 ohm), so no current limit applies.
[[nodiscard]] DriveTrain drive_train_from_coefficients(double gv, double lv, double sv,
                                                       double voltage_max);

/// The drive trains a model declares (every winch must have a motor; gearbox optional, ratio 1).
/// Throws InvalidArgument naming the winch that lacks one.
[[nodiscard]] DriveTrains model_drive_trains(const RobotModel& model, const GearOptions& gear = {});
/// The same for any model (one per winch, in winch order: the general plant's drives).
[[nodiscard]] std::vector<DriveTrain> model_drive_trains(const ModelSpec& spec,
                                                         const GearOptions& gear = {});

/// Mesh factors e_k of n drives that agree with the mesh powers they produce: the root of
/// r(e) = mesh_factor(P(e)) - e, with `power(e, P)` writing the mesh powers P_k of the plant solved
/// at factors e. Starts from the mesh at rest, or with `warm` from e as given (the solution at a
/// nearby state, e.g. the integrator's previous call). The plain pass e <- mesh_factor(P(e))
/// contracts by up to 0.45 |ln eta| (the power scales at most like e, tanh' x <= 0.45 / x), i.e.
/// only about 6x a pass for eta = 0.7; from the second pass on each factor takes a secant step on
/// its own residual (the drives couple only through the carrier), kept inside [eta, 1/eta], which
/// converges in a few passes. The root is unique, so the start and the steps change the result only
/// below the 1e-14 stopping test on |mesh_factor(P(e)) - e|, which needs no evaluation beyond the
/// one it tests. Without a passive drive it evaluates `power` once. Allocation-free. Returns the
/// evaluations of `power`.
template <std::size_t N, typename Power>
int solve_mesh_factors(const std::array<const DriveTrain*, N>& drives, std::array<double, N>& e,
                       std::array<double, N>& power_out, Power&& power, bool warm = false) {
  bool passive = false;
  for (std::size_t k = 0; k < N; ++k) {
    passive = passive || drives[k]->gear_model == GearEfficiencyModel::kPassive;
    if (!warm || drives[k]->gear_model != GearEfficiencyModel::kPassive)
      e[k] = drives[k]->mesh_factor(0.0);
  }
  power(e, power_out);
  if (!passive) return 1;
  constexpr int kMaxPasses = 60;
  std::array<double, N> log_eta{}, last_e{}, last_r{};
  for (std::size_t k = 0; k < N; ++k) log_eta[k] = std::log(drives[k]->efficiency);
  int pass = 1;  // evaluations of `power`
  for (; pass < kMaxPasses; ++pass) {
    // the residual of the factors `power_out` belongs to: small enough, and they are the answer
    std::array<double, N> next{};
    double residual = 0.0;
    for (std::size_t k = 0; k < N; ++k) {
      const double image = drives[k]->mesh_factor(power_out[k], log_eta[k]);
      const double r = image - e[k];
      residual = std::max(residual, std::abs(r));
      next[k] = image;
      if (pass > 1 && r != last_r[k] && e[k] != last_e[k]) {
        const double secant = e[k] - r * (e[k] - last_e[k]) / (r - last_r[k]);
        const double eta = drives[k]->efficiency;
        if (secant >= eta && secant <= 1.0 / eta) next[k] = secant;
      }
      last_e[k] = e[k];
      last_r[k] = r;
    }
    if (residual < 1e-14) break;
    e = next;
    power(e, power_out);
  }
  return pass;
}

}  // namespace cdpr
