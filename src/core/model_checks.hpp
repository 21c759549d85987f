// Model validation shared by RobotModel and CableRobot: one issue list with key paths, the
// structural checks of every model and the rigid-body checks (docs/model-format.md sec. 2).
// Internal to cdpr_core.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cdpr/error.hpp"
#include "cdpr/model/robot_model.hpp"

namespace cdpr::internal {

/// Collects issues with a common style: "<what> must be <rule>, got <value>".
class IssueList {
 public:
  void add(std::string path, std::string message) {
    issues_.push_back({std::move(path), std::move(message)});
  }
  void positive(const std::string& path, double x);
  void non_negative(const std::string& path, double x);
  void finite_vec(const std::string& path, const Vec3& v);
  [[nodiscard]] bool empty() const { return issues_.empty(); }
  std::vector<ValidationIssue> take() { return std::move(issues_); }

 private:
  std::vector<ValidationIssue> issues_;
};

std::string fmt_number(double x);
inline std::size_t index(int i) { return static_cast<std::size_t>(i); }

/// Everything that can be checked without building tables, for every model: names, counts,
/// references, value ranges, drives, the reference position inside the box, and the keys that
/// only a rigid body may carry (center_of_mass, reference_orientation). Winches: 1..kMaxWinches
/// (the 3-DOF core asks for exactly 3 before, RobotModel::unsupported_reason()).
void validate_structure(IssueList& issues, const ModelSpec& spec);

/// The checks of a rigid-body carrier (spec.inertia given): the inertia tensor (finite,
/// symmetric by construction, positive definite, principal moments satisfying the triangle
/// inequality), distinct and not all collinear attachment points, and every attachment point
/// inside the box at the reference pose. Uses spec.anchors as given (resolved beforehand).
/// A hanging carrier (hanging_point()) is exempt from the distinct and collinear checks; its
/// centre of mass must lie off the hanging point.
void validate_rigid_body(IssueList& issues, const ModelSpec& spec);

/// The point (carrier frame, relative to A) where every cable of a rigid body attaches, if they
/// all meet at one point within attachment_tolerance(): a hanging carrier, a spherical pendulum
/// about that point whose tilt gravity sets and whose yaw about the vertical is neutral. Its
/// cables hold 3 DOF (the translation). nullopt for a point mass or spread attachments.
[[nodiscard]] std::optional<Vec3> hanging_point(const ModelSpec& spec);

/// R = Rz(rz) Ry(ry) Rx(rx): roll-pitch-yaw about the fixed world axes (pose.hpp) [rad].
[[nodiscard]] Mat3 rotation_from_rpy(const Vec3& rpy);

/// Two attachment points closer than this are one point [m]: 1e-6 of the box's largest side
/// (at least 1 m), far below any pulley or eyelet size and far above round-off.
[[nodiscard]] double attachment_tolerance(const Box& box);

}  // namespace cdpr::internal
