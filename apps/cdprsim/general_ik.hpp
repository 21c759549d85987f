/// @file
/// `cdprsim ik` and `cdprsim fk` for a general cable robot (issue 11): cable lengths, winch
/// angles, the structure matrix and a bounded tension distribution at a pose, and the pose for
/// given cable lengths (docs/conventions.md sec. 7).
///
/// A hanging carrier (a rigid body whose cables all meet at one point H = b0 of the carrier
/// frame) is under-constrained: the cables hold the position, gravity the tilt, and the yaw about
/// the vertical is neutral. Its ik and fk give the static hanging pose: the centre of mass
/// straight below H, the yaw rz kept (from --pose, --guess or the reference pose).
#pragma once

#include <optional>
#include <vector>

#include "cdpr/kinematics/pose.hpp"
#include "cdpr/model/cable_robot.hpp"
#include "cdpr/statics/tension_distribution.hpp"

namespace cdpr::cli {

struct GeneralIkOptions {
  std::optional<Vec6> pose;  ///< x y z rx ry rz [m, rad]; absent: the model's reference pose
  /// x y z of A [m], hanging carriers only (the orientation is solved, the reference yaw kept)
  std::optional<Vec3> position;
  Vec6 external_wrench{Vec6::Zero()};  ///< besides gravity, about A [N, N m]
  TensionMethod method{TensionMethod::kExact};
  bool json{false};
};

/// Prints the result; returns the exit code (kExitInfeasible for a pose outside the frame box).
int run_general_ik(const CableRobot& robot, const GeneralIkOptions& options);

struct GeneralFkOptions {
  std::vector<double> lengths;       ///< one per cable [m] (finite, checked by the caller)
  std::vector<double> winch_angles;  ///< one per winch [rad], instead of lengths
  std::vector<double> guess;         ///< x y z [m] or x y z rx ry rz; empty: the reference pose
  /// lengths that no pose meets exactly (more cables than DOF, typed with few digits) are
  /// accepted when the least-squares pose meets them all to this [m]
  double fit_tolerance{1e-6};
  bool json{false};
};

/// Prints the pose for the given lengths (or winch angles); returns the exit code: kExitUsage
/// for a wrong count or a length <= 0, kExitInfeasible for a pose outside the box or a slack
/// cable, kExitNumerical when no pose has these lengths.
int run_general_fk(const CableRobot& robot, const GeneralFkOptions& options);

/// b0, the point where every cable of a rigid body attaches (within 1e-6 of the box's largest
/// side, as the model checks), or nullopt (spread attachments, or a point mass).
[[nodiscard]] std::optional<Vec3> hanging_point(const CableRobot& robot);

/// The hanging orientation R = Rz(yaw) Ry(ry) Rx(rx) with R lever pointing straight down
/// (lever = c - b0, non-zero: the centre of mass relative to the hanging point).
[[nodiscard]] Quat hanging_orientation(const Vec3& lever, double yaw);

}  // namespace cdpr::cli
