/// @file
/// Inverse kinematics and the Jacobian of the KinCPR-Solver (seed eqs. 1-2, models.md sec. 1).
#pragma once

#include <optional>

#include "cdpr/model/robot_model.hpp"
#include "cdpr/types.hpp"

namespace cdpr {

/// Winch angles and Jacobian at one carrier position.
struct InverseKinematicsResult {
  Vec3 winch_angles{Vec3::Zero()};  ///< theta [rad], positive when rope pays out
  Mat3 jacobian{Mat3::Zero()};      ///< J: theta' = J p' [rad/m], row i = winch i
};

/// Length of every rope segment (dim model.num_segments()) [m].
/// @param[in] p_WA carrier point A in the world frame [m]
[[nodiscard]] SegmentVector segment_lengths(const RobotModel& model, const Vec3& p_WA);

/// Winch angles theta(p) = A (l(p) - l(p_ref)) [rad] (models.md sec. 1); a winch with a drum maps
/// its pay-out through the drum's wound length (docs/dynamics.md sec. 11).
[[nodiscard]] Vec3 winch_angles(const RobotModel& model, const Vec3& p_WA);

/// Winch angles and the analytic Jacobian J (eq. 2) in one pass; allocation-free. A winch with a
/// drum: theta_i = -G_i^-1(-u_i) with u_i the rope paid out, J_i = (R_ref,i / R_eff,i(theta_i))
/// J_lin,i. Throws InvalidArgument if a drum would have to wind beyond its range (empty or full).
[[nodiscard]] InverseKinematicsResult inverse_kinematics(const RobotModel& model, const Vec3& p_WA);

/// The tables alone: theta_lin = A (l(p) - l(p_ref)) and J_lin = A grad l, i.e. every winch as a
/// constant drum of its reference radius. The same as inverse_kinematics() without drums.
[[nodiscard]] InverseKinematicsResult linear_inverse_kinematics(const RobotModel& model,
                                                                const Vec3& p_WA);

/// theta_lin = u / R_ref of given winch angles (u = -G(-theta) the rope paid out by a drum;
/// unchanged for a constant drum); nothing if a drum angle is outside its range.
[[nodiscard]] std::optional<Vec3> linear_winch_angles(const RobotModel& model,
                                                      const Vec3& winch_angles);

/// The rope paid out per radian at the given winch angles: R_i, or R_eff,i(theta_i) for a drum
/// [m].
[[nodiscard]] Vec3 effective_radii(const RobotModel& model, const Vec3& winch_angles);

/// The Jacobian J of eq. (2) [rad/m].
[[nodiscard]] Mat3 jacobian(const RobotModel& model, const Vec3& p_WA);

/// J' p', the velocity-product term of theta'' = J p'' + J' p' [rad/s^2]:
/// (J' p')_i = sum_l A_il (|p'|^2 - l'_l^2) / l_l with l'_l = grad l_l . p' (models.md sec. 4); a
/// drum scales the sum by R_ref / R_eff and adds -(dR_eff/dtheta) theta_i'^2 / R_eff.
/// @param[in] v_WA carrier velocity [m/s]
[[nodiscard]] Vec3 jacobian_dot_times_velocity(const RobotModel& model, const Vec3& p_WA,
                                               const Vec3& v_WA);

/// Angles, J and J' p' in one pass over the lines (what the dynamics need). Allocation-free.
struct InverseKinematicsWithRates {
  Vec3 winch_angles{Vec3::Zero()};  ///< [rad]
  Mat3 jacobian{Mat3::Zero()};      ///< [rad/m]
  Vec3 jdot_v{Vec3::Zero()};        ///< J' p' [rad/s^2]
};
[[nodiscard]] InverseKinematicsWithRates inverse_kinematics_with_rates(const RobotModel& model,
                                                                       const Vec3& p_WA,
                                                                       const Vec3& v_WA);

/// The seed's adapted Jacobian J_xDelta (eqs. 15-18): J with each term of a doubled direction
/// multiplied by Delta and each row of a double-rope winch by the double-drive factor.
[[nodiscard]] Mat3 seed_adapted_jacobian(const RobotModel& model, const Vec3& p_WA);

/// Determinant and 2-norm condition number of J.
struct JacobianConditioning {
  double determinant{0.0};
  double condition_number{0.0};  ///< sigma_max / sigma_min; +inf when singular
};
[[nodiscard]] JacobianConditioning conditioning(const Mat3& jacobian);

}  // namespace cdpr
