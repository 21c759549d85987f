/// @file
/// The routing's tables alone (robot_model.hpp): theta_lin = A (l(p) - l(p_ref)) and J_lin = A
/// grad l, every winch as a constant drum of its reference radius. The public kinematics pay the
/// rope u = R_ref theta_lin out through each winch's winding law; the model's own checks and
/// the forward kinematics work on the tables.
#pragma once

#include "cdpr/kinematics/inverse_kinematics.hpp"

namespace cdpr::internal {

[[nodiscard]] InverseKinematicsResult table_kinematics(const RobotModel& model, const Vec3& p_WA);

/// theta_lin = u / R_ref of given winch angles (u the rope each winding has paid out); nothing
/// when an angle is beyond a drum's range.
[[nodiscard]] std::optional<Vec3> table_angles(const RobotModel& model, const Vec3& winch_angles);

}  // namespace cdpr::internal
