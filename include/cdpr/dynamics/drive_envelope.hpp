/// @file
/// The actuator criterion of the feasible workspace (issue 12; docs/workspace.md sec. 1.2): the
/// drum torque and speed a drive train must deliver to hold the carrier at a point, or to move
/// it through the point with a task's speed and acceleration, judged against the motor's
/// torque-speed envelope at the supply voltage, its peak and continuous (thermal) current, its
/// maximum speed, and the gearbox's torque ratings and maximum input speed.
///
/// One formula with simulate(): the demand is the plant's own inverse dynamics (the model
/// simulate() integrates: inverse_dynamics() for the seed's 3-winch point masses,
/// plant_inverse_dynamics() of the general plant for every other robot), the supply and current
/// limits are DriveTrain::supply_limited() / current_limited() (the amplifier of every loop), and
/// the gearbox torque, motor current and motor speed are internal::limit_quantity() against the
/// thresholds LimitMonitor checks at every integration step.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "cdpr/dynamics/cable_plant.hpp"
#include "cdpr/dynamics/drive_train.hpp"
#include "cdpr/dynamics/dynamics.hpp"
#include "cdpr/model/cable_robot.hpp"
#include "cdpr/model/robot_model.hpp"
#include "cdpr/types.hpp"

namespace cdpr {

/// The limit that binds a drive's demand: the largest value / limit ratio (ties: the first here).
enum class ActuatorLimit : std::uint8_t {
  kNone,               ///< no limit applies (no rating given)
  kSupplyVoltage,      ///< |u| > U_supply: outside the torque-speed envelope (voltage_saturation)
  kAmplifierCurrent,   ///< |i| > the amplifier's current limit (current_saturation)
  kPeakCurrent,        ///< |i| > the motor's peak (stall) current (current_limit)
  kMotorSpeed,         ///< N |theta'| > the motor's max. speed (speed_limit)
  kGearInputSpeed,     ///< N |theta'| > the gearbox's max. input speed (speed_limit)
  kGearTorque,         ///< gearbox output torque > its repeated peak, else rated (torque_limit)
  kGearRatedTorque,    ///< holding: gearbox output torque > its rated (continuous) torque
  kContinuousCurrent,  ///< holding: |i| > the motor's nominal (max. continuous, thermal) current
  /// The motion needs a cable tension outside [t_min, t_max]: the distribution is infeasible
  /// for the dynamic wrench (general plant, one cable per winch). Ratio 1 + v / (t_max - t_min),
  /// v the largest bound violation of the closed-form tensions (nearest the middle of the
  /// bounds); the drives are not judged at that instant.
  kCableTension,
};
inline constexpr int kNumActuatorLimits = 10;
/// "none", "supply_voltage", "amplifier_current", "peak_current", "motor_speed",
/// "gear_input_speed", "gear_torque", "gear_rated_torque", "continuous_current",
/// "cable_tension".
[[nodiscard]] const char* to_string(ActuatorLimit limit) noexcept;
/// The Event bit simulate() raises when the limit is exceeded (0 for the continuous ratings,
/// which simulate() reports as peaks and RMS against the rating instead of an event).
[[nodiscard]] unsigned actuator_limit_event(ActuatorLimit limit) noexcept;

/// What one drive must deliver at one instant (the plant's inverse dynamics), drum-referred.
struct DriveDemand {
  double torque{0.0};       ///< rope load torque M, pay-out sense [N m]
  double winch_rate{0.0};   ///< theta' [rad/s]
  double winch_accel{0.0};  ///< theta'' [rad/s^2]
  double current{0.0};      ///< armature current i [A]
  double voltage{0.0};      ///< motor voltage u [V]
};

/// The ratio reported for a demand no drive can deliver (a non-finite demand: a singular pose),
/// and the largest ratio reported: finite, so that points.csv and the report carry it.
inline constexpr double kUnboundedActuatorRatio = 1e30;

/// The binding limit of a demand and its ratio value / limit (> 1: exceeded).
struct DriveLoad {
  ActuatorLimit limit{ActuatorLimit::kNone};
  double ratio{0.0};
};

/// The demand against every rating the drive has: supply voltage, amplifier current, peak
/// current, motor and gearbox input speed, gearbox peak torque; with `holding` also the
/// continuous ones (gearbox rated torque, motor nominal current).
[[nodiscard]] DriveLoad drive_load(const DriveTrain& drive, const DriveDemand& demand,
                                   bool holding) noexcept;

/// How the carrier passes the point (the instants checked).
enum class ActuatorMode : std::uint8_t {
  kHold,        ///< p' = 0, p'' = 0
  kStart,       ///< p' = 0, p'' = a d (starting from rest along d)
  kAccelerate,  ///< p' = v d, p'' = +a d (speeding up along d)
  kBrake,       ///< p' = v d, p'' = -a d (braking along d)
};
/// "hold", "start", "accelerate", "brake".
[[nodiscard]] const char* to_string(ActuatorMode mode) noexcept;

/// The task a point must serve.
struct ActuatorTask {
  double speed{0.0};         ///< v_max of the carrier [m/s], >= 0
  double acceleration{0.0};  ///< a_max of the carrier [m/s^2], >= 0
  /// Directions of motion (normalised here; each is also taken reversed). Empty: the 26 grid
  /// directions (every (i, j, k) in {-1, 0, 1}^3 but 0).
  std::vector<Vec3> directions;
  /// The moment map of the 3-winch point-mass path (the general plant is the exact form).
  MomentMapping mapping{MomentMapping::kExact};
};

/// The 26 grid directions, unit length, in a fixed order (k slowest, i fastest).
[[nodiscard]] std::vector<Vec3> grid_directions();

/// The verdict at one point: the worst instant over every mode, direction and external wrench.
struct ActuatorCheck {
  bool feasible{true};
  ActuatorLimit limit{ActuatorLimit::kNone};  ///< of the worst ratio
  int winch{-1};
  ActuatorMode mode{ActuatorMode::kHold};
  int direction{-1};  ///< index into the (doubled) direction list; -1 for hold
  int force{-1};      ///< index into `wrenches`
  /// worst value / limit over all drives and instants, <= kUnboundedActuatorRatio
  double ratio{0.0};
};

/// What every drive must deliver at one instant, and the tensions' verdict.
struct ActuatorDemand {
  int winches{0};
  std::array<DriveDemand, kMaxWinches> drives{};  ///< the first `winches` are set
  /// kCableTension with its ratio (> 1) where the general plant's tension distribution is
  /// infeasible; kNone otherwise (and always on the 3-winch point-mass path).
  DriveLoad tension;
  int tension_winch{-1};  ///< the winch of the cable furthest outside [t_min, t_max]
};

/// The actuator criterion prepared for one robot and its drives, from one of two demand
/// sources: the seed's 3-winch point mass (RobotModel, inverse_dynamics() in the task's moment
/// map) or the general plant of any robot (make_cable_plant(), plant_inverse_dynamics() with the
/// exact tension distribution in [t_min, t_max]). The modes, directions, wrenches and the worst
/// instant are judged by one loop, check(). check() is const and thread-safe; it allocates
/// nothing. Keeps a reference to the RobotModel; the general plant is its own copy.
class ActuatorEvaluator {
 public:
  /// The 3-winch point mass. Throws InvalidArgument for a negative or non-finite speed or
  /// acceleration, or a zero direction.
  ActuatorEvaluator(const RobotModel& model, const DriveTrains& drives, const ActuatorTask& task);
  /// Any robot on the general plant: the carrier at (p, orientation), moving by translation of
  /// A (angular rate and acceleration 0). Throws InvalidArgument as above, for drives.size() !=
  /// robot.num_winches(), or bounds that are not 0 <= t_min <= t_max < inf.
  /// @param[in] orientation R_WB of every pose [-]
  /// @param[in] t_min, t_max the tension distribution's bounds [N]
  ActuatorEvaluator(const CableRobot& robot, std::span<const DriveTrain> drives,
                    const ActuatorTask& task, const Quat& orientation, double t_min, double t_max);

  /// Hold and move through `position` [m] under every external wrench of `wrenches` about A in
  /// W [N, N m] (at least one; the zero wrench for none; a point mass takes the forces only).
  [[nodiscard]] ActuatorCheck check(const Vec3& position, std::span<const Vec6> wrenches) const;

  /// The demand of every drive at (p, p', p'') [m, m/s, m/s^2] under `wrench`: the plant's
  /// inverse dynamics.
  void demand(const Vec3& position, const Vec3& velocity, const Vec3& acceleration,
              const Vec6& wrench, ActuatorDemand& out) const;

  [[nodiscard]] const std::vector<Vec3>& directions() const noexcept { return directions_; }
  [[nodiscard]] int num_winches() const noexcept;
  [[nodiscard]] const DriveTrain& drive(int i) const;
  [[nodiscard]] const ActuatorTask& task() const noexcept { return task_; }
  /// The general plant's source (null on the 3-winch point-mass path).
  [[nodiscard]] const CablePlant* plant() const noexcept { return plant_ ? &*plant_ : nullptr; }

 private:
  void set_task(const ActuatorTask& task);

  const RobotModel* model_{nullptr};  // the 3-winch point-mass path
  DriveTrains drives_{};              // its drives
  std::optional<CablePlant> plant_;   // the general path
  Quat orientation_{Quat::Identity()};
  double t_min_{0.0}, t_max_{0.0};
  std::array<int, kMaxCables> cable_winch_{};  // the winch of each cable (one cable per winch)
  ActuatorTask task_;
  std::vector<Vec3> directions_;  ///< the task's, normalised, each followed by its reverse
};

}  // namespace cdpr
