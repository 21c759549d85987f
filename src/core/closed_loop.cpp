// The closed loop held at a reference: its static equilibrium and its linearised modes.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Dense>

#include "cdpr/error.hpp"
#include "cdpr/sim/simulator.hpp"

namespace cdpr {
namespace {

// The feedforward's voltage at a held reference: inverse dynamics at rest without F_ext, as
// the controller computes it (simulate(), ClosedLoop::feedforward).
Vec3 holding_feedforward(const RobotModel& model, const DriveTrains& drives,
                         const SimulationSettings& settings, const Vec3& reference) {
  if (!settings.controller.feedforward) return Vec3::Zero();
  return inverse_dynamics(model, drives, settings.mapping, reference, Vec3::Zero(), Vec3::Zero(),
                          Vec3::Zero())
      .voltage;
}

TrajectorySample held(const Vec3& reference) {
  TrajectorySample ref;
  ref.position = reference;
  return ref;
}

// p'' of the carrier at rest at p; inductive drives carry their steady current u / R.
Vec3 rest_acceleration(const RobotModel& model, const DriveTrains& drives,
                       const SimulationSettings& settings, const TrajectorySample& ref,
                       const Vec3& feedforward, const Vec3& force, const Vec3& p,
                       DynamicsOutput& out, Vec3* voltage = nullptr) {
  const Vec3 u = amplifier_voltage(
      drives, pd_voltage(model, settings.controller, ref, p, Vec3::Zero(), feedforward),
      Vec3::Zero());
  DynamicsState s;
  s.position = p;
  for (int i = 0; i < kNumWinches; ++i) {
    s.current(i) = u(i) / drives[static_cast<std::size_t>(i)].resistance;
  }
  forward_dynamics(model, drives, settings.mapping, s, u, force, out);
  if (voltage) *voltage = u;
  return out.acceleration;
}

}  // namespace

ClosedLoopEquilibrium closed_loop_equilibrium(const RobotModel& model, const DriveTrains& drives,
                                              const SimulationSettings& settings,
                                              const Vec3& reference, const Vec3& external_force) {
  // |p''| where Newton stops, and what it accepts: p'' is a difference of O(g) terms, whose
  // rounding leaves ~1e-14 m/s^2, amplified by the mass matrix's conditioning
  constexpr double kTarget = 1e-13;
  constexpr double kTolerance = 1e-10;
  constexpr double kStep = 1e-7;  // [m] central differences: error ~h^2 of a smooth p''(p)
  constexpr int kMaxIterations = 50;
  ClosedLoopEquilibrium eq;
  const TrajectorySample ref = held(reference);
  DynamicsOutput out;
  try {
    const Vec3 ff = holding_feedforward(model, drives, settings, reference);
    const auto acc = [&](const Vec3& p) {
      return rest_acceleration(model, drives, settings, ref, ff, external_force, p, out);
    };
    Vec3 p = reference;
    Vec3 r = acc(p);
    for (; eq.iterations < kMaxIterations && r.norm() > kTarget; ++eq.iterations) {
      Mat3 J_a_p;
      for (int k = 0; k < 3; ++k) {
        Vec3 dp = Vec3::Zero();
        dp(k) = kStep;
        J_a_p.col(k) = (acc(p + dp) - acc(p - dp)) / (2 * kStep);
      }
      const Vec3 step = -J_a_p.partialPivLu().solve(r);
      // halve a step that does not reduce |p''| (saturation can bend p''(p))
      double scale = 1.0;
      Vec3 next = p + step, r_next = acc(next);
      for (int k = 0; k < 30 && !(r_next.norm() < r.norm()); ++k) {
        scale *= 0.5;
        next = p + scale * step;
        r_next = acc(next);
      }
      if (!(r_next.norm() < r.norm())) break;
      p = next;
      r = r_next;
    }
    eq.position = p;
    eq.residual = r.norm();
    eq.converged = eq.residual <= kTolerance;
    (void)rest_acceleration(model, drives, settings, ref, ff, external_force, p, out, &eq.voltage);
    eq.current = out.current;
    eq.droop = (p - reference).norm();
  } catch (const InvalidArgument&) {
    // a drum ran out of rope on the way: no equilibrium near the reference
    eq.converged = false;
    eq.position = reference;
  }
  return eq;
}

Eigen::VectorXd closed_loop_rhs(const RobotModel& model, const DriveTrains& drives,
                                const SimulationSettings& settings, const Vec3& reference,
                                const Vec3& external_force, const Eigen::VectorXd& x) {
  int inductive = 0;
  for (const auto& d : drives) inductive += d.inductance > 0.0 ? 1 : 0;
  if (x.size() != 6 + inductive) {
    throw InvalidArgument("closed_loop_rhs: the state has " + std::to_string(x.size()) +
                          " entries, expected " + std::to_string(6 + inductive));
  }
  DynamicsState s;
  s.position = x.head<3>();
  s.velocity = x.segment<3>(3);
  for (int i = 0, k = 0; i < kNumWinches; ++i) {
    if (drives[static_cast<std::size_t>(i)].inductance > 0.0) s.current(i) = x(6 + k++);
  }
  const Vec3 ff = holding_feedforward(model, drives, settings, reference);
  Vec3 theta_rate;
  const Vec3 u = amplifier_voltage(drives,
                                   pd_voltage(model, settings.controller, held(reference),
                                              s.position, s.velocity, ff, &theta_rate),
                                   theta_rate);
  DynamicsOutput out;
  forward_dynamics(model, drives, settings.mapping, s, u, external_force, out);
  Eigen::VectorXd f(x.size());
  f.head<3>() = s.velocity;
  f.segment<3>(3) = out.acceleration;
  for (int i = 0, k = 0; i < kNumWinches; ++i) {
    if (drives[static_cast<std::size_t>(i)].inductance > 0.0) f(6 + k++) = out.current_rate(i);
  }
  return f;
}

Eigen::MatrixXd closed_loop_jacobian(const RobotModel& model, const DriveTrains& drives,
                                     const SimulationSettings& settings, const Vec3& reference,
                                     const Vec3& external_force, const Eigen::VectorXd& x,
                                     double h) {
  const Eigen::Index n = x.size();
  Eigen::MatrixXd A(n, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    Eigen::VectorXd a = x, b = x;
    a(k) += h;
    b(k) -= h;
    A.col(k) = (closed_loop_rhs(model, drives, settings, reference, external_force, a) -
                closed_loop_rhs(model, drives, settings, reference, external_force, b)) /
               (2 * h);
  }
  return A;
}

std::vector<ClosedLoopMode> modes_of(const Eigen::MatrixXd& A) {
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(A, false);
  std::vector<ClosedLoopMode> modes;
  for (Eigen::Index k = 0; k < solver.eigenvalues().size(); ++k) {
    const std::complex<double> lambda = solver.eigenvalues()(k);
    const double w = std::abs(lambda);
    // one entry per conjugate pair: the Im > 0 member (EigenSolver returns both exactly)
    if (lambda.imag() < -1e-12 * w) continue;
    modes.push_back({lambda, w, w > 0.0 ? -lambda.real() / w : std::nan("")});
  }
  std::sort(modes.begin(), modes.end(), [](const ClosedLoopMode& a, const ClosedLoopMode& b) {
    return a.natural_frequency < b.natural_frequency;
  });
  return modes;
}

ClosedLoopModes closed_loop_modes(const RobotModel& model, const DriveTrains& drives,
                                  const SimulationSettings& settings, const Vec3& reference,
                                  const Vec3& external_force) {
  ClosedLoopModes m;
  m.equilibrium = closed_loop_equilibrium(model, drives, settings, reference, external_force);
  int inductive = 0;
  for (const auto& d : drives) inductive += d.inductance > 0.0 ? 1 : 0;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(6 + inductive);
  x.head<3>() = m.equilibrium.position;
  for (int i = 0, k = 0; i < kNumWinches; ++i) {
    if (drives[static_cast<std::size_t>(i)].inductance > 0.0) {
      x(6 + k++) = m.equilibrium.current(i);
    }
  }
  m.system_matrix = closed_loop_jacobian(model, drives, settings, reference, external_force, x);
  m.modes = modes_of(m.system_matrix);
  return m;
}

}  // namespace cdpr
