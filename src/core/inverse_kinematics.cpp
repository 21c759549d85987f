#include "cdpr/kinematics/inverse_kinematics.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "cdpr/error.hpp"
#include "kinematics_tables.hpp"

namespace cdpr {
namespace {

// Winch i's winding law at the tables' angle theta_lin: the rope u = R_ref theta_lin paid out
// through it (docs/dynamics.md sec. 11; a constant drum gives theta = theta_lin, R_eff = R).
WindingPoint wind(const RobotModel& model, int i, double theta_lin) {
  const double r_ref = model.radii()(i);
  return model.winding(i).at_payout(r_ref * theta_lin, theta_lin,
                                    model.spec().winches[static_cast<std::size_t>(i)].name);
}

// theta_lin = A (l(p) - l(p_ref)) and J_lin = A grad l for a table A (the angle map, or the
// seed's adapted one), in a scalar loop over the lines as inverse_kinematics_with_rates().
template <typename Table>
InverseKinematicsResult tables(const RobotModel& model, const Table& A, const Vec3& p_WA) {
  const auto& points = model.line_points();
  double theta[3] = {-model.angle_offset()(0), -model.angle_offset()(1), -model.angle_offset()(2)};
  double J[3][3] = {};
  for (int l = 0; l < model.num_lines(); ++l) {
    const double dx = p_WA.x() - points(0, l);
    const double dy = p_WA.y() - points(1, l);
    const double dz = p_WA.z() - points(2, l);
    const double length = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double inv = 1.0 / length;
    for (int i = 0; i < 3; ++i) {
      const double a = A(i, l);
      theta[i] += a * length;
      const double ai = a * inv;
      J[i][0] += ai * dx;
      J[i][1] += ai * dy;
      J[i][2] += ai * dz;
    }
  }
  InverseKinematicsResult result;
  for (int i = 0; i < 3; ++i) {
    result.winch_angles(i) = theta[i];
    for (int c = 0; c < 3; ++c) result.jacobian(i, c) = J[i][c];
  }
  return result;
}

}  // namespace

SegmentVector segment_lengths(const RobotModel& model, const Vec3& p_WA) {
  SegmentVector lengths(model.num_segments());
  const auto& points = model.line_points();
  for (int j = 0; j < model.num_segments(); ++j) {
    lengths(j) = (p_WA - points.col(model.line_of_segment(j))).norm();
  }
  return lengths;
}

Vec3 winch_angles(const RobotModel& model, const Vec3& p_WA) {
  const auto& points = model.line_points();
  Vec3 theta = -model.angle_offset();
  for (int l = 0; l < model.num_lines(); ++l) {
    theta += model.angle_map().col(l) * (p_WA - points.col(l)).norm();
  }
  for (int i = 0; i < kNumWinches; ++i) theta(i) = wind(model, i, theta(i)).theta;
  return theta;
}

std::optional<Vec3> internal::table_angles(const RobotModel& model, const Vec3& winch_angles) {
  Vec3 lin;
  for (int i = 0; i < kNumWinches; ++i) {
    const std::optional<double> u = model.winding(i).payout(winch_angles(i));
    if (!u) return std::nullopt;
    lin(i) = *u / model.radii()(i);
  }
  return lin;
}

Vec3 effective_radii(const RobotModel& model, const Vec3& winch_angles) {
  Vec3 r;
  for (int i = 0; i < kNumWinches; ++i) r(i) = model.winding(i).radius(winch_angles(i));
  return r;
}

InverseKinematicsResult inverse_kinematics(const RobotModel& model, const Vec3& p_WA) {
  InverseKinematicsResult result = internal::table_kinematics(model, p_WA);
  for (int i = 0; i < kNumWinches; ++i) {
    const WindingPoint point = wind(model, i, result.winch_angles(i));
    result.winch_angles(i) = point.theta;
    // theta' = u' / R_eff and u' = R_ref J_lin p'
    result.jacobian.row(i) *= model.radii()(i) / point.radius;
  }
  return result;
}

InverseKinematicsResult internal::table_kinematics(const RobotModel& model, const Vec3& p_WA) {
  return tables(model, model.angle_map(), p_WA);
}

Mat3 jacobian(const RobotModel& model, const Vec3& p_WA) {
  return inverse_kinematics(model, p_WA).jacobian;
}

Mat3 seed_adapted_jacobian(const RobotModel& model, const Vec3& p_WA) {
  Mat3 J = tables(model, model.seed_angle_map(), p_WA).jacobian;
  // the seed's factors apply to the rows as they are; a winding scales its row as it scales J
  const Vec3 r_eff = effective_radii(model, winch_angles(model, p_WA));
  for (int i = 0; i < kNumWinches; ++i) J.row(i) *= model.radii()(i) / r_eff(i);
  return J;
}

Vec3 jacobian_dot_times_velocity(const RobotModel& model, const Vec3& p_WA, const Vec3& v_WA) {
  return inverse_kinematics_with_rates(model, p_WA, v_WA).jdot_v;
}

InverseKinematicsWithRates inverse_kinematics_with_rates(const RobotModel& model, const Vec3& p_WA,
                                                         const Vec3& v_WA) {
  // Scalar loops: this is the dynamics' inner kernel, and Eigen's generic small products on the
  // dynamic-width tables cost more than the arithmetic here.
  const auto& points = model.line_points();
  const auto& A = model.angle_map();
  const double speed_sq = v_WA.squaredNorm();
  InverseKinematicsWithRates out;
  double theta[3] = {-model.angle_offset()(0), -model.angle_offset()(1), -model.angle_offset()(2)};
  double J[3][3] = {};
  double jdot[3] = {};
  for (int l = 0; l < model.num_lines(); ++l) {
    const double dx = p_WA.x() - points(0, l);
    const double dy = p_WA.y() - points(1, l);
    const double dz = p_WA.z() - points(2, l);
    const double length = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double inv = 1.0 / length;
    const double g[3] = {dx * inv, dy * inv, dz * inv};
    const double rate = g[0] * v_WA.x() + g[1] * v_WA.y() + g[2] * v_WA.z();
    const double curvature = (speed_sq - rate * rate) * inv;
    for (int i = 0; i < 3; ++i) {
      const double a = A(i, l);
      theta[i] += a * length;
      J[i][0] += a * g[0];
      J[i][1] += a * g[1];
      J[i][2] += a * g[2];
      jdot[i] += a * curvature;
    }
  }
  for (int i = 0; i < 3; ++i) {
    out.winch_angles(i) = theta[i];
    out.jdot_v(i) = jdot[i];
    for (int c = 0; c < 3; ++c) out.jacobian(i, c) = J[i][c];
  }
  for (int i = 0; i < kNumWinches; ++i) {
    // u = R_ref theta_lin: u' = R_eff theta', u'' = R_eff theta'' + R_eff_theta theta'^2, so
    // theta'' = (R_ref / R_eff) (J_lin p'' + J_lin' p') - (R_eff_theta / R_eff) theta'^2: the
    // d/dt (1/R_eff) = -R_eff_theta theta' / R_eff^2 term of J' p' (a constant drum: 1 and 0).
    const WindingPoint point = wind(model, i, out.winch_angles(i));
    const Winding& winding = model.winding(i);
    out.winch_angles(i) = point.theta;
    const double scale = model.radii()(i) / point.radius;
    out.jacobian.row(i) *= scale;
    const double rate = out.jacobian.row(i).dot(v_WA);
    out.jdot_v(i) =
        scale * out.jdot_v(i) - winding.radius_slope(point) * rate * rate / point.radius;
  }
  return out;
}

JacobianConditioning conditioning(const Mat3& jacobian) {
  JacobianConditioning out;
  out.determinant = jacobian.determinant();
  if (!jacobian.allFinite()) {
    out.condition_number = std::numeric_limits<double>::infinity();
    return out;
  }
  const Eigen::JacobiSVD<Mat3> svd(jacobian);
  const Vec3 sigma = svd.singularValues();
  out.condition_number =
      sigma(2) > 0.0 ? sigma(0) / sigma(2) : std::numeric_limits<double>::infinity();
  return out;
}

}  // namespace cdpr
