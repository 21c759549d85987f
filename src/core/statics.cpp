#include "cdpr/statics/statics.hpp"

#include <Eigen/Dense>

#include "cdpr/kinematics/inverse_kinematics.hpp"

namespace cdpr {

Mat3 moment_map(const RobotModel& model, const Vec3& p_WA, MomentMapping mapping) {
  const Mat3 J =
      mapping == MomentMapping::kExact ? jacobian(model, p_WA) : seed_adapted_jacobian(model, p_WA);
  return J.transpose().inverse();
}

RunVector run_tensions(const RobotModel& model, const Vec3& torques, const Vec3& winch_angles) {
  if (!model.has_drums()) return model.tension_map() * torques;
  // tension_map() holds 1/R_ref: rescale each drum's torque to R_ref / R_eff of it
  const Vec3 scale = model.radii().cwiseQuotient(effective_radii(model, winch_angles));
  return model.tension_map() * torques.cwiseProduct(scale);
}

StaticsResult statics(const RobotModel& model, const Vec3& p_WA, const Vec3& external_force,
                      MomentMapping mapping) {
  StaticsResult result;
  result.load = Vec3(0.0, 0.0, -model.mass() * model.gravity()) + external_force;
  Vec3 angles = Vec3::Zero();
  Mat3 J;
  if (model.has_drums()) {
    const InverseKinematicsResult ik = inverse_kinematics(model, p_WA);
    angles = ik.winch_angles;
    J = ik.jacobian;
  } else {
    J = jacobian(model, p_WA);
  }
  // Virtual work (eq. 7): M^T theta' = W^T p' for every p', so J^T M = W (eq. 12).
  const Mat3 J_map = mapping == MomentMapping::kExact ? J : seed_adapted_jacobian(model, p_WA);
  result.winch_torques = J_map.transpose().partialPivLu().solve(result.load);
  result.force_residual = J.transpose() * result.winch_torques - result.load;
  result.tensions = run_tensions(model, result.winch_torques, angles);
  result.tension_min = result.tensions.minCoeff();
  const double limit = model.spec().min_tension;
  result.slack_runs = static_cast<int>((result.tensions.array() < limit).count());
  return result;
}

StaticsResult statics(const RobotModel& model, const Vec3& p_WA, const Vec3& external_force) {
  return statics(model, p_WA, external_force, model.spec().mapping);
}

}  // namespace cdpr
