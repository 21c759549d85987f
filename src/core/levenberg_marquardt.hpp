// One Levenberg-Marquardt driver for the project's nonlinear solves: the seed's forward
// kinematics (forward_kinematics.cpp), and a general robot's pose from its cable lengths and its
// static equilibrium (pose_solver.cpp). docs/conventions.md sec. 6.
#pragma once

#include <algorithm>

#include <Eigen/Core>

namespace cdpr::internal {

// Near-Newton from the start (warm starts are close), x0.1 after an accepted step, x10 after a
// rejected one; above kLmLambdaMax no step lowers the cost and the solve has stalled.
inline constexpr double kLmLambdaInitial = 1e-8;
inline constexpr double kLmLambdaMin = 1e-15;
inline constexpr double kLmLambdaMax = 1e12;

// Marquardt's scaling: damp each unknown by its own curvature, so that the step does not depend
// on units (metres, radians, newtons); a zero curvature (a direction no equation sees) gets a
// floor of 1e-12 of the largest one, which keeps the damped matrix positive definite.
template <typename Square>
void add_marquardt_damping(Square& damped, double lambda) {
  const double floor = 1e-12 * std::max(damped.diagonal().maxCoeff(), 1e-300);
  for (Eigen::Index i = 0; i < damped.rows(); ++i) {
    damped(i, i) += lambda * std::max(damped(i, i), floor);
  }
}

struct LmOutcome {
  int iterations{0};    // iterations begun (the accepted steps, plus the one that stalled)
  bool stalled{false};  // lambda passed kLmLambdaMax without a step that lowers the cost
};

// Minimises the problem's cost from its current point. The Problem provides, at its current
// point:
//   bool done() const;                                 converged
//   void normal_equations(Square& JtJ, Vector& g) const;   J^T J and -J^T r
//   bool try_step(const Vector& delta);   evaluates the point moved by delta; true when it is
//                                         admissible and of lower cost (kept as the candidate)
//   void accept();                        the candidate becomes the current point
// Each iteration damps until a step is accepted, or stalls.
template <typename Square, typename Vector, typename Problem>
LmOutcome levenberg_marquardt(Problem& problem, int max_iterations) {
  LmOutcome out;
  double lambda = kLmLambdaInitial;
  Square JtJ, damped;
  Vector g;
  while (!problem.done() && out.iterations < max_iterations) {
    ++out.iterations;
    problem.normal_equations(JtJ, g);
    bool accepted = false;
    while (!accepted) {
      damped = JtJ;
      add_marquardt_damping(damped, lambda);
      const Vector delta = damped.ldlt().solve(g);
      if (delta.allFinite() && problem.try_step(delta)) {
        problem.accept();
        lambda = std::max(lambda * 0.1, kLmLambdaMin);
        accepted = true;
      } else {
        lambda *= 10.0;
        if (lambda > kLmLambdaMax) break;
      }
    }
    if (!accepted) {
      out.stalled = true;
      break;
    }
  }
  return out;
}

}  // namespace cdpr::internal
