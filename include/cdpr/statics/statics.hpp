/// @file
/// Statics: winch load torques and rope tensions for a carrier at rest (seed eqs. 6-20).
#pragma once

#include "cdpr/model/robot_model.hpp"
#include "cdpr/types.hpp"

namespace cdpr {

/// Can the rig's internal loops keep every run taut? For minimum-norm tensions T_mn the run
/// tensions are T_mn + N alpha (RobotModel::loop_basis()) for any loop tensions alpha.
struct TensionFeasibility {
  /// Some alpha gives every run >= min_tension (margin >= 0).
  bool feasible{false};
  /// max over alpha of min_r (T_r - min_tension) [N]; +inf when a loop tightens every run.
  double margin{0.0};
  /// The alpha of that margin (the model's pretension when the margin is +inf) [N].
  LoopVector best;
  /// Per loop j: alpha_j in [lower_j, upper_j] keeps every run >= min_tension with the other loops
  /// at the model's pretension; lower > upper when none does; -+inf when unbounded [N].
  LoopVector lower, upper;
};

/// Feasibility of minimum-norm run tensions T_mn (exact LP over the loop tensions: vertex
/// enumeration, runs <= kMaxRuns). With no loop, margin = min T_mn - min_tension.
/// Allocation-free.
[[nodiscard]] TensionFeasibility tension_feasibility(const RobotModel& model,
                                                     const RunVector& minimum_norm);

/// Torques and tensions holding the carrier.
struct StaticsResult {
  /// M_i = R_i x (net rope force on drum i), the load torque of eq. (6), positive in the pay-out
  /// sense; the motor must deliver -M_i to hold the drum [N m].
  Vec3 winch_torques{Vec3::Zero()};
  /// Tension of each rope run with the model's pretension, T_mn + N alpha (dim
  /// model.num_runs()) [N]. Negative values are kept: a slack rope is reported, never clamped.
  RunVector tensions;
  /// The minimum-norm run tensions T_mn producing the winch torques [N].
  RunVector minimum_norm_tensions;
  /// Whether some pretension keeps every run taut here, and which.
  TensionFeasibility feasibility;
  /// W: the load the ropes must carry, gravity plus external force [N].
  Vec3 load{Vec3::Zero()};
  /// J^T M - W: zero in exact mode; the seed-adapted map leaves a residual [N].
  Vec3 force_residual{Vec3::Zero()};
  double tension_min{0.0};  ///< [N]
  int slack_runs{0};        ///< runs below min_tension with the model's pretension
};

/// Solves J^T M = W (exact) or M = O W (seed_adapted, eq. 20) with W = m a_c + F_ext, then the
/// run tensions as the minimum-norm set producing M (see docs/conventions.md).
/// @param[in] external_force force on the carrier besides gravity [N]
[[nodiscard]] StaticsResult statics(const RobotModel& model, const Vec3& p_WA,
                                    const Vec3& external_force, MomentMapping mapping);

/// As above, with the model's own mapping mode.
[[nodiscard]] StaticsResult statics(const RobotModel& model, const Vec3& p_WA,
                                    const Vec3& external_force = Vec3::Zero());

/// Minimum-norm run tensions T_mn = S (S^T S)^-1 R_eff^-1 M for torques M at winch angles theta
/// (docs/conventions.md sec. 4.2): a drum's torque is R_eff(theta) times its net rope force (seed
/// eq. 34 in the finite form of models.md sec. 6). Without drums, tension_map() * M.
[[nodiscard]] RunVector minimum_norm_tensions(const RobotModel& model, const Vec3& torques,
                                              const Vec3& winch_angles);

/// The rig's run tensions T_mn + N alpha, alpha the model's pretension [N].
[[nodiscard]] RunVector run_tensions(const RobotModel& model, const Vec3& torques,
                                     const Vec3& winch_angles);

/// Force of each geometric line on the carrier, B^T T, for run tensions T [N].
[[nodiscard]] SegmentVector line_forces(const RobotModel& model, const RunVector& tensions);

/// The seed's moment mapping matrix O = (J_xDelta^T)^-1 (eq. 19), or (J^T)^-1 in exact mode.
[[nodiscard]] Mat3 moment_map(const RobotModel& model, const Vec3& p_WA, MomentMapping mapping);

}  // namespace cdpr
