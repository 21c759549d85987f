/// @file
/// The general cable robot (issue 11): a validated model of ANY model file, a rigid body with
/// 6 DOF or a point mass with 3 DOF, any number of cables and winches (docs/model-format.md,
/// docs/conventions.md sec. 7). Geometry types in cable_geometry.hpp and pose.hpp.
///
/// Cables: segments with the same anchor and attachment point are one geometric line, one cable
/// of the CableSet (as RobotModel groups its lines). Rope runs pass cables: the incidence B
/// (runs x cables, with multiplicity for doubled ropes) maps run tensions to cable forces,
/// f = B^T T; winches drive runs with the signs S (runs x winches), a winch angle theta_i
/// changing run r by S_ri R_i theta_i.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cdpr/error.hpp"
#include "cdpr/kinematics/cable_geometry.hpp"
#include "cdpr/kinematics/pose.hpp"
#include "cdpr/model/robot_model.hpp"
#include "cdpr/types.hpp"

namespace cdpr {

/// Runs x cables: B_rl = passes of run r over cable l.
using RunCableMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRuns, kMaxCables>;
/// Runs x winches: S_ri = sign with which winch i drives run r (0: not at all).
using RunWinchMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRuns, kMaxWinches>;

/// A validated, immutable cable robot.
///
/// - dof() == 6 (rigid body: `carrier.inertia` given) or 3 (point mass at A).
/// - For a rigid body the attachments b_j are points in the carrier frame relative to A and the
///   reference pose is (reference_position, R(reference_orientation)); for a point mass b_j are
///   the constant offsets p_AC and the orientation is the identity.
/// - Anchors may lie anywhere for a rigid body (a fully constrained robot has anchors below the
///   carrier); a point-mass carrier must start strictly below the lowest anchor (the suspended
///   3-DOF rule of RobotModel).
class CableRobot {
 public:
  /// Validates the spec (every model: structure, routing rank; rigid body: inertia, attachment
  /// points, reference pose inside the box) and builds the tables. Throws ModelError with every
  /// issue found.
  explicit CableRobot(ModelSpec spec);

  [[nodiscard]] const ModelSpec& spec() const noexcept { return spec_; }
  [[nodiscard]] const std::string& name() const noexcept { return spec_.name; }
  [[nodiscard]] const Box& box() const noexcept { return spec_.box; }
  [[nodiscard]] const std::vector<Anchor>& anchors() const noexcept { return spec_.anchors; }

  /// 6 for a rigid body, 3 for a point mass.
  [[nodiscard]] int dof() const noexcept { return spec_.is_rigid_body() ? 6 : 3; }
  [[nodiscard]] bool is_rigid_body() const noexcept { return spec_.is_rigid_body(); }
  [[nodiscard]] double mass() const noexcept { return spec_.carrier_mass; }  ///< [kg]
  /// c: centre of mass in the carrier frame, relative to A [m] (zero for a point mass).
  [[nodiscard]] const Vec3& center_of_mass() const noexcept { return spec_.center_of_mass; }
  /// Inertia tensor about the centre of mass, carrier frame [kg m^2] (zero for a point mass).
  [[nodiscard]] const Mat3& inertia() const noexcept { return inertia_; }
  [[nodiscard]] double gravity() const noexcept { return spec_.gravity; }  ///< g [m/s^2]

  /// One cable per geometric line: anchors a_j in W, attachments b_j in the carrier frame [m].
  [[nodiscard]] const CableSet& cables() const noexcept { return cables_; }
  [[nodiscard]] int num_cables() const noexcept { return cables_.size(); }
  /// Name of a cable: the name of its first segment.
  [[nodiscard]] const std::string& cable_name(int cable) const;
  /// Anchor index (into anchors()) of a cable.
  [[nodiscard]] int cable_anchor(int cable) const;
  /// Cable of each segment.
  [[nodiscard]] int cable_of_segment(int segment) const;

  [[nodiscard]] int num_runs() const noexcept { return static_cast<int>(spec_.runs.size()); }
  [[nodiscard]] int num_winches() const noexcept { return static_cast<int>(spec_.winches.size()); }
  /// B: run-cable incidence with multiplicity (runs x cables); cable forces f = B^T T [N].
  [[nodiscard]] const RunCableMatrix& run_cables() const noexcept { return run_cables_; }
  /// S: run-winch signs (runs x winches).
  [[nodiscard]] const RunWinchMatrix& winch_runs() const noexcept { return winch_runs_; }
  [[nodiscard]] const std::vector<std::string>& winch_names() const noexcept {
    return winch_names_;
  }
  /// R_i: constant drum radius, or the reference radius R_eff(0) of a drum geometry [m].
  [[nodiscard]] const WinchVector& winch_radii() const noexcept { return winch_radii_; }
  /// The winding law of winch i (winding.hpp).
  [[nodiscard]] const Winding& winding(int i) const {
    return windings_.at(static_cast<std::size_t>(i));
  }

  /// Tension bounds of every rope run [t_min, t_max] [N] (`min_tension`, `max_tension`).
  [[nodiscard]] double min_tension() const noexcept { return spec_.min_tension; }
  [[nodiscard]] double max_tension() const noexcept { return spec_.max_tension; }

  /// The pose where all winch angles are zero.
  [[nodiscard]] const Pose& reference_pose() const noexcept { return reference_pose_; }

  /// A rigid body whose cables all end at one point (a hanging carrier, a pendulum about it):
  /// that point in the carrier frame [m]; empty otherwise.
  [[nodiscard]] const std::optional<Vec3>& hanging_point() const noexcept { return hanging_; }
  /// The same robot with its carrier reduced to a point mass at the hanging point (same mass,
  /// cables, routing and winches): the seed's carrier this one generalises. Throws
  /// InvalidArgument when the carrier does not hang from one point.
  [[nodiscard]] CableRobot point_mass_twin() const;

  /// The wrench of gravity on the carrier at a pose, about A in W:
  /// w = [m g_vec; (R c) x m g_vec], g_vec = (0, 0, -g) [N, N m]. For a point mass c = 0.
  [[nodiscard]] Vec6 gravity_wrench(const Pose& pose) const;

 private:
  ModelSpec spec_;
  Mat3 inertia_{Mat3::Zero()};
  CableSet cables_;
  std::vector<int> segment_cable_;
  std::vector<int> cable_first_segment_;
  RunCableMatrix run_cables_;
  RunWinchMatrix winch_runs_;
  std::vector<std::string> winch_names_;
  WinchVector winch_radii_;
  std::vector<Winding> windings_;
  Pose reference_pose_;
  std::optional<Vec3> hanging_;
};

}  // namespace cdpr
