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

/// Winch angles [rad]: the rope u = R_ref A (l(p) - l(p_ref)) each winch pays out (models.md
/// sec. 1) through its winding law (winding.hpp; a constant drum: theta = u / R).
[[nodiscard]] Vec3 winch_angles(const RobotModel& model, const Vec3& p_WA);

/// Winch angles and the analytic Jacobian J (eq. 2) in one pass; allocation-free. Through each
/// winding law: theta_i from the rope u_i paid out, J_i = (R_ref,i / R_eff,i(theta_i)) J_lin,i
/// with J_lin = A grad l. Throws InvalidArgument if a drum would have to wind beyond its range
/// (empty or full).
[[nodiscard]] InverseKinematicsResult inverse_kinematics(const RobotModel& model, const Vec3& p_WA);

/// The rope paid out per radian at the given winch angles, R_eff,i(theta_i) of each winding law
/// (R_i for a constant drum) [m].
[[nodiscard]] Vec3 effective_radii(const RobotModel& model, const Vec3& winch_angles);

/// The Jacobian J of eq. (2) [rad/m].
[[nodiscard]] Mat3 jacobian(const RobotModel& model, const Vec3& p_WA);

/// J' p', the velocity-product term of theta'' = J p'' + J' p' [rad/s^2]:
/// (J' p')_i = sum_l A_il (|p'|^2 - l'_l^2) / l_l with l'_l = grad l_l . p' (models.md sec. 4); a
/// winding law scales the sum by R_ref / R_eff and adds -(dR_eff/dtheta) theta_i'^2 / R_eff.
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
