#include "cdpr/kinematics/workspace.hpp"

#include "cdpr/kinematics/inverse_kinematics.hpp"
#include "cdpr/statics/statics.hpp"

namespace cdpr {

bool inside_box(const RobotModel& model, const Vec3& p_WA) noexcept {
  const Box& box = model.box();
  return p_WA.allFinite() && p_WA.x() >= 0.0 && p_WA.x() <= box.d && p_WA.y() >= 0.0 &&
         p_WA.y() <= box.s && p_WA.z() >= -box.v && p_WA.z() <= 0.0;
}

WorkspaceCheck check_workspace(const RobotModel& model, const Vec3& p_WA) {
  WorkspaceCheck check;
  check.inside_box = inside_box(model, p_WA);
  check.below_anchors = p_WA.allFinite() && p_WA.z() < model.anchor_plane_z();
  if (!check.below_anchors) return check;
  check.nonsingular = conditioning(jacobian(model, p_WA)).condition_number <= kMaxJacobianCondition;
  if (!check.nonsingular) return check;
  // taut when some pretension holds every run: membership is a property of the pose, not of
  // the loop tension one rig happens to have
  check.taut = statics(model, p_WA, Vec3::Zero(), MomentMapping::kExact).feasibility.feasible;
  return check;
}

}  // namespace cdpr
