/// @file
/// Motor + gearbox + drum of one winch, referred to the drum, and the seed's G_v, L_v, S_v
/// (eq. 5; derivation in docs/dynamics.md).
#pragma once

#include <array>
#include <optional>

#include "cdpr/model/robot_model.hpp"
#include "cdpr/types.hpp"

namespace cdpr {

/// The ratings of one drive train where they apply: motor current and speed, gearbox output
/// torque and input speed (docs/model-format.md sec. 5). Absent: the motor or gearbox data give
/// none. Checked by simulate() at every integration step (Event::kTorqueLimit, ...).
struct DriveLimits {
  double motor_ratio{1.0};   ///< motor angle / drum angle, gearbox and belt [-]
  double belt_ratio{1.0};    ///< gearbox output angle / drum angle (a belt after the gearbox) [-]
  double drum_inertia{0.0};  ///< J_d, between the gearbox output and the ropes [kg m^2]
  std::optional<double> current_nominal;        ///< max. continuous motor current [A]
  std::optional<double> current_peak;           ///< peak (stall) motor current [A]
  std::optional<double> motor_speed_max;        ///< [rad/s] at the motor shaft
  std::optional<double> gear_input_speed_max;   ///< [rad/s] at the gearbox input (motor shaft)
  std::optional<double> gear_torque_rated;      ///< gearbox output, continuous [N m]
  std::optional<double> gear_torque_peak;       ///< gearbox output, repeated peak [N m]
  std::optional<double> gear_torque_momentary;  ///< gearbox output, momentary [N m]
};

/// Limits of a motor + gearbox. A torque rating of the motor becomes a current rating through
/// C_M where no current is given.
/// @param[in] drum_inertia [kg m^2]
[[nodiscard]] DriveLimits drive_limits(const Motor& motor, const Gearbox& gearbox,
                                       double drum_inertia);

/// One drive train referred to the drum angle q (winding-positive, q = -theta).
///
/// Electrical: u = R i + L di/dt + k_e q'.
/// Mechanical: I q'' = k_t i - b q' - M, with M the rope load torque (pay-out sense).
/// For a DC motor with gear ratio N and efficiency eta (models.md sec. 4):
/// k_t = N eta C_M, k_e = N C_E, I = N^2 eta (J_rotor + J_gear) + J_drum, b = N^2 eta B.
/// (The load is reflected to the motor as M / (N eta) in every direction of power flow.)
struct DriveTrain {
  double resistance{0.0};       ///< R_a [ohm]
  double inductance{0.0};       ///< L_a [H]; 0: the current follows the voltage algebraically
  double torque_constant{0.0};  ///< k_t, drum torque per ampere [N m/A]
  double back_emf{0.0};         ///< k_e, volts per drum rad/s [V s/rad]
  double inertia{0.0};          ///< I, drum-referred [kg m^2]
  double damping{0.0};          ///< b, drum-referred viscous friction [N m s/rad]
  double voltage_max{0.0};      ///< supply limit [V], > 0
  double current_max{0.0};      ///< [A]; 0 = no limit
  /// Gearbox efficiency eta, kept to account the gear loss (1/eta - 1) k_t i q' in the energy
  /// balance. The constant-eta reflection makes that loss negative when the load back-drives.
  double efficiency{1.0};
  /// Motor and gearbox ratings (absent: no limit given; coefficient-only drives have none).
  DriveLimits limits;

  /// The seed's coefficients with L_a = 0 (eq. 5): u = G_v q'' + L_v q' + S_v M.
  [[nodiscard]] double gv() const noexcept { return resistance * inertia / torque_constant; }
  [[nodiscard]] double lv() const noexcept {
    return back_emf + resistance * damping / torque_constant;
  }
  [[nodiscard]] double sv() const noexcept { return resistance / torque_constant; }
};

/// The three drive trains of a robot, in winch order.
using DriveTrains = std::array<DriveTrain, kNumWinches>;

/// Drive train from motor, gearbox and drum data. Throws InvalidArgument on bad data.
/// @param[in] drum_inertia [kg m^2]
[[nodiscard]] DriveTrain make_drive_train(const Motor& motor, const Gearbox& gearbox,
                                          double drum_inertia);

/// Drive train with the seed's lumped coefficients given directly (L_a = 0). The current is then
/// in normalised units (R = 1 ohm), so no current limit applies.
[[nodiscard]] DriveTrain drive_train_from_coefficients(double gv, double lv, double sv,
                                                       double voltage_max);

/// The drive trains a model declares (every winch must have a motor; gearbox optional, ratio 1).
/// Throws InvalidArgument naming the winch that lacks one.
[[nodiscard]] DriveTrains model_drive_trains(const RobotModel& model);

}  // namespace cdpr
