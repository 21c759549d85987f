#include "cdpr/kinematics/forward_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "cdpr/kinematics/inverse_kinematics.hpp"
#include "cdpr/kinematics/workspace.hpp"
#include "kinematics_tables.hpp"
#include "levenberg_marquardt.hpp"

namespace cdpr {
namespace {

// The rope model holds below the anchors; beyond that the solve searches a generous region
// around the box, so that a wrong warm start can still recover.
struct SearchRegion {
  Vec3 lower;
  Vec3 upper;
  double start_z_max;
  double scale;
  [[nodiscard]] bool contains(const Vec3& p) const {
    return (p.array() >= lower.array()).all() && (p.array() <= upper.array()).all();
  }
  [[nodiscard]] bool near_boundary(const Vec3& p, double margin) const {
    return ((p - lower).array() < margin).any() || ((upper - p).array() < margin).any();
  }
};

SearchRegion search_region(const RobotModel& model) {
  const Box& box = model.box();
  const double scale = std::max({box.d, box.s, box.v});
  return {Vec3(-box.d, -box.s, -box.v - scale),
          Vec3(2.0 * box.d, 2.0 * box.s, model.anchor_plane_z() - 1e-6 * scale),
          model.anchor_plane_z() - 1e-3 * scale, scale};
}

// Least squares on the tables' angles theta_lin(p) = u(p) / R_ref (kinematics_tables.hpp), the
// search kept inside the region.
struct AngleFit {
  const RobotModel& model;
  const SearchRegion& region;
  const Vec3& angles;
  double tolerance;
  Vec3 p;
  InverseKinematicsResult ik;
  Vec3 r;
  double cost;
  Vec3 p_next{};
  InverseKinematicsResult ik_next{};
  Vec3 r_next{};

  [[nodiscard]] bool done() const { return !(cost > tolerance); }
  void normal_equations(Mat3& JtJ, Vec3& g) const {
    JtJ = ik.jacobian.transpose() * ik.jacobian;
    g = ik.jacobian.transpose() * r;
  }
  bool try_step(const Vec3& delta) {
    p_next = p + delta;
    if (!region.contains(p_next)) return false;
    ik_next = internal::table_kinematics(model, p_next);
    r_next = angles - ik_next.winch_angles;
    return r_next.norm() < cost;
  }
  void accept() {
    p = p_next;
    ik = ik_next;
    r = r_next;
    cost = r.norm();
  }
};

FkResult solve_linear(const RobotModel& model, const Vec3& angles, const Vec3& initial_guess,
                      const FkOptions& options) {
  FkResult result;
  result.residual = std::numeric_limits<double>::infinity();
  const SearchRegion region = search_region(model);
  if (!angles.allFinite() || !initial_guess.allFinite()) return result;

  // theta(p) is even in the height below the anchor plane, so the solve cannot leave the plane
  // itself: start a guess on or above it a little below.
  Vec3 p = initial_guess.cwiseMax(region.lower).cwiseMin(region.upper);
  p.z() = std::min(p.z(), region.start_z_max);
  const InverseKinematicsResult ik = internal::table_kinematics(model, p);
  const Vec3 r = angles - ik.winch_angles;
  AngleFit fit{model, region, angles, options.tolerance, p, ik, r, r.norm()};
  const internal::LmOutcome lm =
      internal::levenberg_marquardt<Mat3, Vec3>(fit, options.max_iterations);

  result.position = fit.p;
  result.iterations = lm.iterations;
  result.residual = fit.cost;
  if (fit.cost <= options.tolerance) {
    result.status = inside_box(model, fit.p) ? FkStatus::kConverged : FkStatus::kOutsideBox;
  } else if (lm.stalled || region.near_boundary(fit.p, 1e-3 * region.scale)) {
    // stalled, or pushed against the edge of the region where the rope model holds
    result.status = FkStatus::kUnreachable;
  } else {
    result.status = FkStatus::kMaxIterations;
  }
  return result;
}

}  // namespace

// Every winding law pays out rope monotonically in its angle, so the solve runs on the tables'
// angles theta_lin = u / R_ref, with the tolerance scaled so that |theta(p) - theta*| meets it
// (dtheta = (R_ref / R_eff) dtheta_lin; 1 for constant drums).
FkResult forward_kinematics(const RobotModel& model, const Vec3& angles, const Vec3& initial_guess,
                            const FkOptions& options) {
  FkResult result;
  result.residual = std::numeric_limits<double>::infinity();
  if (!angles.allFinite() || !initial_guess.allFinite()) return result;
  const std::optional<Vec3> target = internal::table_angles(model, angles);
  if (!target) return result;  // an angle beyond a drum's range: kUnreachable
  const double ratio = effective_radii(model, angles).cwiseQuotient(model.radii()).minCoeff();
  FkOptions linear_options = options;
  linear_options.tolerance = options.tolerance * std::min(1.0, ratio);
  result = solve_linear(model, *target, initial_guess, linear_options);
  if (result.status == FkStatus::kConverged || result.status == FkStatus::kOutsideBox) {
    result.residual = (angles - winch_angles(model, result.position)).norm();
  }
  return result;
}

FkResult forward_kinematics(const RobotModel& model, const Vec3& angles, const FkOptions& options) {
  return forward_kinematics(model, angles, model.reference_position(), options);
}

const char* to_string(FkStatus status) noexcept {
  switch (status) {
    case FkStatus::kConverged:
      return "converged";
    case FkStatus::kUnreachable:
      return "unreachable";
    case FkStatus::kMaxIterations:
      return "max_iterations";
    case FkStatus::kOutsideBox:
      return "outside_box";
  }
  return "unknown";
}

}  // namespace cdpr
