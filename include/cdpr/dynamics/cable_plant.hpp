/// @file
/// The general plant of issue 11 (docs/dynamics.md sec. 12): a carrier (rigid body, or a point
/// mass) on rigid taut cables paid out by winches, each a drive train of sec. 3 and a winding
/// law (a constant drum or a CWU drum, winding.hpp); shown here for constant drums. The forward
/// dynamics at given mesh factors e:
///
///   theta = Theta (l(x) - l_ref),  theta' = J nu,  J = -Theta A,  theta'' = J nu' + Theta h,
///   (M_A + J^T I J) nu' = w_ext - b - J^T (k_t i + b_m theta' + I Theta h),
///   M = k_t i + b_m theta' + I theta''  (rope torque on each drum, pay-out sense),
///
/// with Theta the winch-cable angle map [1/m] (diag(1/R) S^+ B for the seed's routings, 1/R_j
/// on the diagonal for one cable per winch), A^T the structure matrix and h the cables'
/// acceleration bias (cable_geometry.hpp), M_A and b the carrier's Newton-Euler terms
/// (rigid_body.hpp), I, k_t, b_m the drives' lumped coefficients at e. A 3-DOF carrier (point
/// mass) uses the force rows and the translation only. Allocation-free.
///
/// plant_forward_dynamics() solves the mesh factors from the mesh powers they produce, and
/// plant_inverse_dynamics() gives the winch torques, currents and voltages of a motion
/// (docs/dynamics.md sec. 12.1).
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include "cdpr/dynamics/drive_train.hpp"
#include "cdpr/dynamics/rigid_body.hpp"
#include "cdpr/kinematics/cable_geometry.hpp"
#include "cdpr/model/cable_robot.hpp"
#include "cdpr/model/winding.hpp"
#include "cdpr/statics/tension_distribution.hpp"
#include "cdpr/types.hpp"

namespace cdpr {

/// Winches x cables.
using WinchCableMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxWinches, kMaxCables>;
/// Winches x 6: theta' = J nu.
using WinchJacobian = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxWinches, 6>;

/// The fixed data of a plant.
struct CablePlant {
  RigidBodyInertia body;
  int dof{6};                     ///< 6: rigid body; 3: point mass at A (no rotation)
  double gravity{9.81};           ///< [m/s^2], along -z
  CableSet cables;                ///< one per geometric line
  WinchCableMatrix angle_map;     ///< Theta: theta = Theta (l - l_ref) [1/m]
  CableVector reference_lengths;  ///< l_ref [m]
  std::array<DriveTrain, kMaxWinches> drives{};  ///< the first num_winches() are used
  /// The winding law of each winch (winding.hpp), whose reference radius R_ref,i is the one
  /// angle_map is linearised with: winch i pays the rope u_i = R_ref,i (Theta (l - l_ref))_i out
  /// through it. Empty: every winch a constant drum (theta = Theta (l - l_ref)).
  std::vector<Winding> windings;
  std::vector<std::string> winch_names;  ///< for messages (a drum beyond its range)

  [[nodiscard]] int num_winches() const noexcept { return static_cast<int>(angle_map.rows()); }
};

/// The winch side of a pose and twist: angles, J (theta' = J nu), rates, the acceleration bias
/// theta'' - J nu', and R_eff of each winding. Through winding law i with scale s_i = R_ref,i /
/// R_eff,i: theta_i from u_i, J_i = s_i J_lin,i, bias_i = s_i (Theta h)_i - R_eff,i' theta_i'^2 /
/// R_eff,i (docs/dynamics.md sec. 11 for the derivation). Throws InvalidArgument when a drum
/// would wind beyond its range.
struct WinchKinematics {
  WinchVector angles;      ///< theta [rad]
  WinchJacobian jacobian;  ///< J [rad/m, rad/rad]
  WinchVector rates;       ///< theta' [rad/s]
  WinchVector bias;        ///< theta'' - J nu' [rad/s^2]
  WinchVector radius;      ///< R_eff [m]
};
void winch_kinematics(const CablePlant& plant, const CableState& cables, const Vec6& twist,
                      WinchKinematics& out);

/// The cable forces of the drum torques M: t = Theta^T diag(R_ref / R_eff) M (one cable per
/// winch: t_i = M_i / R_eff,i) [N].
[[nodiscard]] CableVector cable_forces(const CablePlant& plant, const WinchVector& torques,
                                       const WinchVector& radius);

/// The plant's state: pose, twist and the currents of drives with inductance.
struct PlantState {
  Pose pose;
  Vec6 twist{Vec6::Zero()};  ///< [v_A; w] [m/s, rad/s]; w = 0 for a point mass
  WinchVector current;       ///< [A]; read only where a drive has L > 0
};

struct PlantOutput {
  Vec6 acceleration{Vec6::Zero()};  ///< nu' [m/s^2, rad/s^2]
  WinchVector current;              ///< [A]
  WinchVector current_rate;         ///< di/dt [A/s] (0 without inductance)
  WinchVector winch_angles;         ///< theta, pay-out positive [rad]
  WinchVector winch_rates;          ///< theta' [rad/s]
  WinchVector winch_accel;          ///< theta'' [rad/s^2]
  WinchVector winding_radius;       ///< R_eff of each winding at the state [m]
  WinchVector torques;              ///< rope torque M on each drum [N m]
  WinchJacobian jacobian;           ///< J [rad/m, rad/rad]
  CableState cables;                ///< lengths, directions, structure matrix at the pose
  Vec6 cable_wrench{Vec6::Zero()};  ///< -J^T M, the cables' wrench on the carrier about A
  WinchVector mesh_factor;          ///< e of each mesh
  WinchVector mesh_power;           ///< P = tau_out q' = -(M - I_d theta'') theta' [W]
  WinchVector gear_loss_power;      ///< P (1/e - 1): >= 0 for a passive mesh at its own e [W]
  double electrical_power{0.0};     ///< sum u i [W]
  /// sum R i^2 + b_m q'^2 + gear losses + (k_e - k_t) i q' (as the seed's forward_dynamics) [W]
  double dissipated_power{0.0};
  double external_power{0.0};  ///< external_wrench . twist (gravity is in the stored energy) [W]
  int mesh_evaluations{1};     ///< plant solves the mesh factors took (1: given or not passive)
};

/// Forward dynamics at mesh factors e (one per winch), given.
/// @param[in] voltage motor voltages u [V], already limited by the amplifier
/// @param[in] external_wrench disturbance wrench about A (gravity is added here)
void plant_dynamics(const CablePlant& plant, const PlantState& state, const WinchVector& voltage,
                    const Vec6& external_wrench, const WinchVector& mesh_factors, PlantOutput& out);

/// Forward dynamics with each mesh factor consistent with its mesh power, e_k = mesh_factor(P_k),
/// P_k = tau_out q' of the solution (passive, constant and ideal meshes). A coupled Newton on e
/// (exact_mesh_solve of dynamics.cpp for n winches), e kept in [eta, 1/eta], the plain pass
/// e <- mesh_factor(P(e)) (a contraction) where a step does not shrink the residual; stops at
/// max |mesh_factor(P(e)) - e| < 1e-14. Allocation-free.
/// @param[in] mesh_start passive meshes start from these factors (e.g. the previous call's
///   out.mesh_factor); null: from the mesh at rest
void plant_forward_dynamics(const CablePlant& plant, const PlantState& state,
                            const WinchVector& voltage, const Vec6& external_wrench,
                            PlantOutput& out, const WinchVector* mesh_start = nullptr);

/// The plant of a cable robot: its carrier, cables and routing, Theta = diag(1/R_ref) S^+ B (the
/// angle map of RobotModel for the seed models), reference lengths at reference_pose(), one
/// drive train per winch in winch order, and each winch's winding law. Throws
/// InvalidArgument when drives.size() != robot.num_winches(), there are more than kMaxWinches
/// winches, or the angle map is undefined (rank S < winches, or B not in the span of S).
[[nodiscard]] CablePlant make_cable_plant(const CableRobot& robot,
                                          std::span<const DriveTrain> drives);

/// What plant_inverse_dynamics() computes: the drive inputs of a motion.
struct PlantInverse {
  /// The cables' wrench the motion needs, w_c = M_A nu' + b - w_ext - w_gravity [N, N m].
  Vec6 required_wrench{Vec6::Zero()};
  /// -J^T M: equal to required_wrench on the rows the winches control.
  Vec6 cable_wrench{Vec6::Zero()};
  WinchVector torques;      ///< M, rope torque on each drum [N m]
  CableVector tensions;     ///< cable forces Theta^T M (one cable per winch: the tensions) [N]
  WinchVector current;      ///< [A]
  WinchVector voltage;      ///< R i + L di/dt + k_e q' [V]
  WinchVector mesh_factor;  ///< e = mesh_factor(P), the motion's own
  WinchVector mesh_power;   ///< P [W]
  WinchVector winch_angles, winch_rates, winch_accel;  ///< theta, theta', theta''
  /// 6: every row of the wrench solved; 3: rank J < dof, the force rows only (a pendulum-like
  /// carrier is fed forward as a point mass at A)
  int controlled_rows{6};
  /// true when every cable has a winch of its own (Theta a scaled permutation): only then are
  /// the bounds checked; the run and loop tensions of other routings need the rig's data
  bool bounds_checked{false};
  /// finite, the controlled rows held, and (bounds_checked) the tensions in [t_min, t_max]
  /// (1e-10 relative)
  bool feasible{false};
  /// |cable_wrench - required_wrench| on the controlled rows [N, N m mixed]
  double residual{0.0};
  /// |cable_wrench - required_wrench| on the moment rows when controlled_rows == 3: the moment
  /// the cables cannot supply [N m]
  double moment_residual{0.0};
};

/// Inverse dynamics: the torques, currents and voltages with which the plant follows (pose,
/// twist, acceleration). The mesh power is fixed by the motion, so e is explicit. How the torques
/// are found (docs/dynamics.md sec. 12.1):
/// - one cable per winch (bounds_checked), dof 6 and rank J = 6: tensions by
///   distribute_tensions(method, t_min, t_max), then M = Theta^-T t;
/// - dof 3, n == 3 (the seed models): M = -J^-T w_c on the force rows (the seed's
///   inverse_dynamics in exact mode);
/// - rank J < dof (under-constrained rigid body): the force rows only, by the tension
///   distribution (dof 3) with one cable per winch, else the least-squares M; the moment the
///   cables cannot supply is reported in moment_residual;
/// - otherwise (shared or doubled ropes, dof 6): the minimum-norm M of -J^T M = w_c.
/// @param[in] current_rate di/dt for L di/dt; null: excluded
[[nodiscard]] PlantInverse plant_inverse_dynamics(const CablePlant& plant, const Pose& pose,
                                                  const Vec6& twist, const Vec6& acceleration,
                                                  const Vec6& external_wrench, double t_min,
                                                  double t_max, TensionMethod method,
                                                  const WinchVector* current_rate = nullptr);

/// Energy stored in the plant: the carrier's kinetic and potential energy, the drives' kinetic
/// energy 1/2 (I_m + I_d) theta'^2 and the inductances' 1/2 L i^2 [J].
[[nodiscard]] double plant_energy(const CablePlant& plant, const PlantState& state,
                                  const WinchVector& winch_rates);

}  // namespace cdpr
