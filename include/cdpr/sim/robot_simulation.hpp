/// @file
/// Closed-loop simulation of the general cable robot (issue 11): the plant of cable_plant.hpp
/// (a rigid or point carrier on n drive trains), the seed's local PD law on every winch angle
/// with optional inverse-dynamics feedforward, the amplifier of drive_train.hpp, on the one
/// closed-loop kernel that also runs the 3-DOF CPR and the CWU loops. Every check is made at
/// every integration step (docs/dynamics.md sec. 12).
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "cdpr/dynamics/cable_plant.hpp"
#include "cdpr/model/cable_robot.hpp"
#include "cdpr/sim/disturbance.hpp"
#include "cdpr/sim/simulator.hpp"
#include "cdpr/trajectory/trajectory.hpp"

namespace cdpr {

/// Which control law drives the winches.
enum class RobotControlLaw {
  /// The seed's local PD law (eq. 22) on each of the n winches, on winding-positive angles:
  /// u_i = K_p,i (q_i_ref - q_i) + K_v,i (q_i_ref' - q_i') [+ u_ff,i], q = -theta.
  kWinchPd,
  /// Computed torque in pose space (the CASPR-style reference): the commanded acceleration
  /// nu'_cmd = nu'_ref + K_v (nu_ref - nu) + K_p e, e = difference(pose, pose_ref) (position
  /// error and rotation vector), turned into voltages by plant_inverse_dynamics() at the measured
  /// state, with the tension distribution of a redundant robot. An under-constrained carrier is
  /// controlled on its force rows only.
  kComputedTorque,
};
/// "winch_pd", "computed_torque".
[[nodiscard]] const char* to_string(RobotControlLaw law) noexcept;

struct RobotControllerSettings {
  RobotControlLaw law{RobotControlLaw::kWinchPd};
  WinchVector kp;       ///< [V/rad], one per winch, > 0 (winch PD)
  WinchVector kv;       ///< [V s/rad], >= 0 (winch PD)
  double pose_kp{0.0};  ///< K_p [1/s^2], > 0 (computed torque)
  double pose_kv{0.0};  ///< K_v [1/s], >= 0 (computed torque)
  /// Winch PD: add the voltages of plant_inverse_dynamics() at the reference (the feedforward).
  bool feedforward{false};
  double period{1e-3};  ///< [s]; 0: continuous
};

struct RobotSimulationSettings {
  RobotControllerSettings controller;
  IntegratorSettings integrator;
  double duration{0.0};        ///< [s] from the trajectory's start
  double output_period{1e-3};  ///< [s], a whole multiple of a positive control period
  double blow_up_limit{1e6};
  /// Around the motors, and their windings' temperature at the start [degC] (WindingTrace).
  double ambient_temperature{kResistanceReferenceTemperature};
};

/// One recorded instant.
struct RobotSample {
  double t{0.0};
  Pose pose;                        ///< carrier
  Vec3 position_ref{Vec3::Zero()};  ///< reference of A [m]
  Vec3 camera{Vec3::Zero()};        ///< the carrier's centre of mass (the camera point) [m]
  Vec3 camera_ref{Vec3::Zero()};    ///< where it would be at the reference pose [m]
  double tilt{0.0};                 ///< angle between the carrier's z axis and the world's [rad]
  double orientation_error{0.0};    ///< rotation angle from the reference orientation [rad]
  WinchVector angles, angles_ref, voltage, current, torques;
  CableVector tensions;         ///< cable forces [N]
  double energy_residual{0.0};  ///< stored - (input - dissipated) since t0 [J]
  unsigned events{0};           ///< Event bits seen since the previous sample
};

class RobotSampleSink {
 public:
  virtual ~RobotSampleSink() = default;
  virtual void write(const RobotSample& sample) = 0;
};

/// A peak over the run, with the step point where it occurred.
struct RunPeak {
  double value{0.0};
  double t{0.0};
};

struct RobotSimulationResult {
  SimulationStatus status{SimulationStatus::kCompleted};
  double stop_time{0.0};
  std::string stop_reason;  ///< why a kOutOfRope run stopped (a drum beyond its range)
  long samples_recorded{0};
  long step_points{0};  ///< instants checked (every integration step)
  long integrator_steps{0};
  std::array<EventTrace, kNumEventKinds> events{};
  RunPeak position_error_max;     ///< |p - p_ref| [m]
  RunPeak orientation_error_max;  ///< rotation angle of R_ref^T R [rad]
  RunPeak tilt_max;               ///< [rad]
  RunPeak camera_error_max;       ///< |c - c_ref| of the camera point [m]
  double tension_min{std::numeric_limits<double>::infinity()};
  double tension_max{-std::numeric_limits<double>::infinity()};
  double voltage_max{0.0}, current_max{0.0};
  double energy_residual_max{0.0};
  double quaternion_norm_error_max{0.0};  ///< max ||q| - 1| of the integrated quaternion
  /// Actuator limits of each winch (gearbox torque, motor current, motor speed), checked at every
  /// step point: limits[kind][winch], kind as LimitKind.
  std::array<std::array<LimitTrace, kMaxWinches>, kNumLimitKinds> limits{};
  std::array<WindingTrace, kMaxWinches> windings{};  ///< winding temperatures (WindingTrace)
  double energy_input{0.0}, energy_dissipated{0.0}, energy_gear_loss{0.0};
  double wall_time_s{0.0};
};

/// Runs the closed loop from rest at the reference's start (inductive drives carrying the
/// holding current). The reference pose is the trajectory's position with the robot's
/// reference orientation. Throws InvalidArgument on bad settings (naming them).
[[nodiscard]] RobotSimulationResult simulate_robot(const CableRobot& robot, const CablePlant& plant,
                                                   const Trajectory& trajectory,
                                                   const Disturbance& disturbance,
                                                   const RobotSimulationSettings& settings,
                                                   RobotSampleSink& sink,
                                                   const std::atomic<bool>* stop = nullptr);

}  // namespace cdpr
