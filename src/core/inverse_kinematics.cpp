#include "cdpr/kinematics/inverse_kinematics.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "cdpr/error.hpp"
#include "number_text.hpp"

namespace cdpr {
namespace {

// Winches with a drum (docs/dynamics.md sec. 11). The tables give theta_lin,i = u_i / R_ref,i with
// u_i the rope paid out since p_ref (C times the segment-length changes, as for a constant drum).
// The drum's exact relation (models.md sec. 6 note 2: the rope drawn past the pulley per radian
// is the moment arm R) gives the rope taken up for a winding angle q as G(q) = L_w(q), the wound
// length; the pay-out angle is theta = -q, so u = -G(-theta) and theta = -G^-1(-u). The rope paid
// out per radian is R_eff(theta) = G'(q) = R.
struct DrumPoint {
  double theta{0.0};  // pay-out angle [rad]
  double r_eff{0.0};  // [m]
  WinchState state;   // at q = -theta
};

DrumPoint drum_point(const RobotModel& model, int i, double theta_lin) {
  const CwuKinematics& winding = *model.winding(i);
  const double u = model.radii()(i) * theta_lin;
  DrumPoint out;
  const CwuSolution q = winding.theta_for_rise(-u, -theta_lin, out.state);
  if (q.status != CwuStatus::kCompleted) {
    const WinchGeometry& g = winding.geometry();
    throw InvalidArgument("winch '" + model.spec().winches[static_cast<std::size_t>(i)].name +
                          "': the position needs " + internal::number_text(u) +
                          " m of rope paid out since the reference, beyond what the " +
                          to_string(g.type()) + " holds (winding angle range [" +
                          internal::number_text(g.theta_min()) + ", " +
                          internal::number_text(g.theta_max()) + "] rad)");
  }
  out.theta = -q.theta;
  out.r_eff = winding.effective_radius(out.state);
  return out;
}

// dR_eff/dtheta (pay-out angle) by central differences of the closed-form R_eff(q); one-sided
// where q +- h lies in another phase (R jumps or kinks at sector and layer changes) or outside
// the range, so the derivative is that of the phase the drum is in.
double drum_r_eff_slope(const CwuKinematics& winding, const DrumPoint& point) {
  constexpr double kStep = 1e-6;  // [rad]: truncation ~1e-12 R''', rounding ~1e-11 m/rad
  const WinchGeometry& g = winding.geometry();
  const double q = -point.theta;
  const auto same_phase = [&](double x, WinchState& s) {
    if (!(x >= g.theta_min() && x <= g.theta_max())) return false;
    s = g.evaluate(x, &point.state);  // 1e-6 rad away: the psi solve starts next to its root
    return s.phase == point.state.phase;
  };
  WinchState hi;
  WinchState lo;
  const bool has_hi = same_phase(q + kStep, hi);
  const bool has_lo = same_phase(q - kStep, lo);
  double dq = 0.0;
  if (has_hi && has_lo) {
    dq = (winding.effective_radius(hi) - winding.effective_radius(lo)) / (2.0 * kStep);
  } else if (has_hi) {
    dq = (winding.effective_radius(hi) - point.r_eff) / kStep;
  } else if (has_lo) {
    dq = (point.r_eff - winding.effective_radius(lo)) / kStep;
  }
  return -dq;  // d/dtheta = -d/dq
}

// Lengths and unit gradients of every geometric line at p. grad l = (p - line_point) / l.
struct LineGeometry {
  Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kMaxSegments> lengths;
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxSegments> gradients;
};

void line_geometry(const RobotModel& model, const Vec3& p, LineGeometry& out) {
  const int n = model.num_lines();
  out.lengths.resize(n);
  out.gradients.resize(3, n);
  const auto& points = model.line_points();
  for (int l = 0; l < n; ++l) {
    const Vec3 delta = p - points.col(l);
    const double length = delta.norm();
    out.lengths(l) = length;
    out.gradients.col(l) = delta / length;
  }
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
  if (model.has_drums()) {
    for (int i = 0; i < kNumWinches; ++i) {
      if (model.winding(i) != nullptr) theta(i) = drum_point(model, i, theta(i)).theta;
    }
  }
  return theta;
}

std::optional<Vec3> linear_winch_angles(const RobotModel& model, const Vec3& winch_angles) {
  Vec3 lin = winch_angles;
  for (int i = 0; i < kNumWinches; ++i) {
    const CwuKinematics* winding = model.winding(i);
    if (winding == nullptr) continue;
    const double q = -winch_angles(i);
    const WinchGeometry& g = winding->geometry();
    if (!(q >= g.theta_min() && q <= g.theta_max())) return std::nullopt;
    lin(i) = -winding->load_rise(q) / model.radii()(i);  // u = -G(q)
  }
  return lin;
}

Vec3 effective_radii(const RobotModel& model, const Vec3& winch_angles) {
  Vec3 r = model.radii();
  for (int i = 0; i < kNumWinches; ++i) {
    if (const CwuKinematics* winding = model.winding(i)) {
      r(i) = winding->effective_radius(-winch_angles(i));
    }
  }
  return r;
}

InverseKinematicsResult inverse_kinematics(const RobotModel& model, const Vec3& p_WA) {
  InverseKinematicsResult result = linear_inverse_kinematics(model, p_WA);
  if (!model.has_drums()) return result;
  for (int i = 0; i < kNumWinches; ++i) {
    if (model.winding(i) == nullptr) continue;
    const DrumPoint point = drum_point(model, i, result.winch_angles(i));
    result.winch_angles(i) = point.theta;
    // theta' = u' / R_eff and u' = R_ref J_lin p'
    result.jacobian.row(i) *= model.radii()(i) / point.r_eff;
  }
  return result;
}

InverseKinematicsResult linear_inverse_kinematics(const RobotModel& model, const Vec3& p_WA) {
  // scalar loop over the lines, as inverse_kinematics_with_rates()
  const auto& points = model.line_points();
  const auto& A = model.angle_map();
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

Mat3 jacobian(const RobotModel& model, const Vec3& p_WA) {
  if (model.has_drums()) return inverse_kinematics(model, p_WA).jacobian;
  LineGeometry geometry;
  line_geometry(model, p_WA, geometry);
  return model.angle_map() * geometry.gradients.transpose();
}

Mat3 seed_adapted_jacobian(const RobotModel& model, const Vec3& p_WA) {
  LineGeometry geometry;
  line_geometry(model, p_WA, geometry);
  Mat3 J = model.seed_angle_map() * geometry.gradients.transpose();
  if (model.has_drums()) {
    // the seed's factors apply to the rows as they are; a drum scales its row as it scales J
    const Vec3 r_eff = effective_radii(model, winch_angles(model, p_WA));
    for (int i = 0; i < kNumWinches; ++i) J.row(i) *= model.radii()(i) / r_eff(i);
  }
  return J;
}

Vec3 jacobian_dot_times_velocity(const RobotModel& model, const Vec3& p_WA, const Vec3& v_WA) {
  if (model.has_drums()) return inverse_kinematics_with_rates(model, p_WA, v_WA).jdot_v;
  // d/dt grad l = (p' - grad l * l') / l, so (J' p')_i = sum_l A_il (|p'|^2 - l'^2) / l.
  const auto& points = model.line_points();
  const double speed_sq = v_WA.squaredNorm();
  Vec3 result = Vec3::Zero();
  for (int l = 0; l < model.num_lines(); ++l) {
    const Vec3 delta = p_WA - points.col(l);
    const double length = delta.norm();
    const double rate = delta.dot(v_WA) / length;
    result += model.angle_map().col(l) * ((speed_sq - rate * rate) / length);
  }
  return result;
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
  if (model.has_drums()) {
    for (int i = 0; i < kNumWinches; ++i) {
      const CwuKinematics* winding = model.winding(i);
      if (winding == nullptr) continue;
      // u = R_ref theta_lin: u' = R_eff theta', u'' = R_eff theta'' + R_eff_theta theta'^2, so
      // theta'' = (R_ref / R_eff) (J_lin p'' + J_lin' p') - (R_eff_theta / R_eff) theta'^2: the
      // d/dt (1/R_eff) = -R_eff_theta theta' / R_eff^2 term of J' p'.
      const DrumPoint point = drum_point(model, i, out.winch_angles(i));
      const double scale = model.radii()(i) / point.r_eff;
      out.winch_angles(i) = point.theta;
      out.jacobian.row(i) *= scale;
      const double rate = out.jacobian.row(i).dot(v_WA);
      out.jdot_v(i) =
          scale * out.jdot_v(i) - drum_r_eff_slope(*winding, point) * rate * rate / point.r_eff;
    }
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
