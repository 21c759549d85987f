/// @file
/// Workspace membership: inside the box, below the anchors, nonsingular, ropes taut at rest.
#pragma once

#include "cdpr/model/robot_model.hpp"
#include "cdpr/types.hpp"

namespace cdpr {

/// Largest condition number of J accepted: in the workspace, and at a model's reference pose.
inline constexpr double kMaxJacobianCondition = 1e8;

struct WorkspaceCheck {
  bool inside_box{false};
  bool below_anchors{false};
  bool nonsingular{false};  ///< cond(J) <= kMaxJacobianCondition
  bool taut{false};  ///< some pretension holds every run >= min_tension under gravity (exact)
  [[nodiscard]] bool in_workspace() const noexcept {
    return inside_box && below_anchors && nonsingular && taut;
  }
};

/// Checks the four conditions. Tautness uses the exact (physical) statics whatever the model's
/// mapping mode, because slack is a physical fact.
[[nodiscard]] WorkspaceCheck check_workspace(const RobotModel& model, const Vec3& p_WA);

/// Inside the closed box [0,d] x [0,s] x [-v,0].
[[nodiscard]] bool inside_box(const RobotModel& model, const Vec3& p_WA) noexcept;

}  // namespace cdpr
