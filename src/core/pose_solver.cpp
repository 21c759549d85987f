#include "cdpr/kinematics/pose_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Dense>

#include "cable_geometry_internal.hpp"
#include "cdpr/error.hpp"
#include "levenberg_marquardt.hpp"
#include "number_text.hpp"

namespace cdpr {
namespace {

using Eigen::Index;
// Equilibrium unknowns: pose (<= 6) and tensions (<= 5 for a rigid body, <= 3 for a point mass).
constexpr int kMaxUnknowns = 11;
using Unknowns = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxUnknowns, 1>;
using SquareUnknowns =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxUnknowns, kMaxUnknowns>;
using PoseVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
using PoseSquare = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;

// cond(J) above ~1e8 (J^T J's eigenvalue ratio below 1e-16): the Jacobian has lost rank.
constexpr double kSingularRatio = 1e-16;

template <typename Matrix>
bool lost_rank(const Matrix& JtJ) {
  const Eigen::SelfAdjointEigenSolver<Matrix> eig(JtJ, Eigen::EigenvaluesOnly);
  const auto& ev = eig.eigenvalues();
  return !(ev.minCoeff() > kSingularRatio * ev.maxCoeff());
}

// The carrier moved by the first n entries of delta (the rest of the twist zero).
Pose moved(const Pose& pose, const PoseVector& delta) {
  Vec6 twist = Vec6::Zero();
  twist.head(delta.size()) = delta;
  return integrate(pose, twist, 1.0);
}

void check_inputs(const CableSet& cables, const CableVector& lengths, const Pose& guess,
                  const Vec6& wrench, const PoseSolveOptions& options) {
  internal::check_cables(cables, "pose_from_lengths");
  internal::check_pose(guess, "pose_from_lengths: guess");
  if (lengths.size() != cables.size()) {
    throw InvalidArgument("pose_from_lengths: " + std::to_string(lengths.size()) + " lengths for " +
                          std::to_string(cables.size()) + " cables");
  }
  for (Index j = 0; j < lengths.size(); ++j) {
    if (!std::isfinite(lengths(j)) || !(lengths(j) > 0.0)) {
      throw InvalidArgument("pose_from_lengths: length of cable " + std::to_string(j) +
                            " must be finite and > 0, got " + internal::number_text(lengths(j)) +
                            " m");
    }
  }
  if (!wrench.allFinite() || !options.weight.force.allFinite() ||
      !options.weight.com_offset.allFinite()) {
    throw InvalidArgument("pose_from_lengths: the wrench and the weight must be finite");
  }
  if (!(options.tolerance > 0.0) || !(options.wrench_tolerance > 0.0) ||
      options.max_iterations < 0) {
    throw InvalidArgument(
        "pose_from_lengths: tolerance and wrench_tolerance must be > 0 and max_iterations >= 0, "
        "got " +
        internal::number_text(options.tolerance) + " m, " +
        internal::number_text(options.wrench_tolerance) + " N, " +
        std::to_string(options.max_iterations));
  }
}

// max_j |l_j - L_j| and the squared norm, at a state.
struct LengthError {
  CableVector r;
  double max_abs;
};
LengthError length_error(const CableState& state, const CableVector& lengths) {
  LengthError e{state.lengths - lengths, 0.0};
  e.max_abs = e.r.cwiseAbs().maxCoeff();
  return e;
}

// Geometric problem: min |l(x) - L|^2 with dl/dx = -A (n = 6 rows, or 3 for a point mass).
struct LengthFit {
  const CableSet& cables;
  const CableVector& lengths;
  int n;
  double tolerance;
  Pose x;
  CableState state;
  LengthError e;
  double cost;
  Pose x_next{};
  CableState state_next{};
  LengthError e_next{};

  [[nodiscard]] bool done() const { return !(e.max_abs > tolerance); }
  void normal_equations(PoseSquare& JtJ, PoseVector& g) const {
    // J = -A (m x n): J^T J = A^T A, -J^T r = A^T r
    const auto S = state.structure.topRows(n);
    JtJ = S * S.transpose();
    g = S * e.r;
  }
  bool try_step(const PoseVector& delta) {
    x_next = moved(x, delta);
    if (!internal::fill_cable_state(cables, x_next, state_next)) return false;
    e_next = length_error(state_next, lengths);
    return e_next.r.squaredNorm() < cost;
  }
  void accept() {
    x = x_next;
    state = state_next;
    e = e_next;
    cost = e.r.squaredNorm();
  }
};

PoseSolveResult solve_geometric(const CableSet& cables, const CableVector& lengths,
                                const Pose& guess, int n, const PoseSolveOptions& options) {
  CableState state = cable_state(cables, guess);  // throws on a zero-length cable at the guess
  const LengthError e = length_error(state, lengths);
  LengthFit fit{cables, lengths, n, options.tolerance, guess, state, e, e.r.squaredNorm()};
  const internal::LmOutcome lm =
      internal::levenberg_marquardt<PoseSquare, PoseVector>(fit, options.max_iterations);
  PoseSolveResult result;
  result.pose = fit.x;
  result.iterations = lm.iterations;
  result.residual = fit.e.max_abs;
  if (fit.e.max_abs <= options.tolerance) {
    result.status = PoseSolveStatus::kConverged;
  } else if (lm.stalled) {
    PoseSquare JtJ;
    PoseVector g;
    fit.normal_equations(JtJ, g);
    result.status = lost_rank(JtJ) ? PoseSolveStatus::kSingular : PoseSolveStatus::kStalled;
  } else {
    result.status = PoseSolveStatus::kMaxIterations;
  }
  return result;
}

// Equilibrium problem: F(x, t) = [(A^T t + w(x)) / w_scale; l(x) - L] = 0 (n + m equations),
// the wrench rows scaled to be comparable with the length rows in the LM cost.
struct Equilibrium {
  const CableSet& cables;
  const CableVector& lengths;
  const Vec6& wrench;
  const CarrierWeight& weight;
  int n;
  int m;
  double w_scale;

  // residual at (x, t); false if a cable has zero length there
  bool residual(const Pose& x, const CableVector& t, CableState& state, Unknowns& F,
                double& wrench_norm) const {
    if (!internal::fill_cable_state(cables, x, state)) return false;
    const Vec6 w = external_wrench(wrench, weight, x);
    F.resize(n + m);
    F.head(n) = state.structure.topRows(n) * t + w.head(n);
    wrench_norm = F.head(n).norm();
    F.head(n) /= w_scale;
    F.tail(m) = state.lengths - lengths;
    return F.allFinite();
  }

  // dF/d(x, t) = [[K, A^T] / w_scale; [-A, 0]]
  void jacobian(const Pose& x, const CableVector& t, const CableState& state,
                SquareUnknowns& J) const {
    const Mat6 K = cable_wrench_jacobian(state, t) + external_wrench_jacobian(weight, x);
    J.setZero(n + m, n + m);
    J.topLeftCorner(n, n) = K.topLeftCorner(n, n) / w_scale;
    J.topRightCorner(n, m) = state.structure.topRows(n) / w_scale;
    J.bottomLeftCorner(m, n) = -state.structure.topRows(n).transpose();
  }
};

// The iterate of the equilibrium solve: (x, t), with its residual.
struct EquilibriumFit {
  const Equilibrium& eq;
  double tolerance;
  double wrench_tolerance;
  Pose x;
  CableVector t;
  CableState state;
  Unknowns F{};
  double wrench_norm{0.0};
  double cost{0.0};
  Pose x_next{};
  CableVector t_next{};
  CableState state_next{};
  Unknowns F_next{};
  double wrench_next{0.0};

  [[nodiscard]] bool done() const {
    return F.tail(eq.m).cwiseAbs().maxCoeff() <= tolerance && wrench_norm <= wrench_tolerance;
  }
  void normal_equations(SquareUnknowns& JtJ, Unknowns& g) const {
    SquareUnknowns J;
    eq.jacobian(x, t, state, J);
    JtJ = J.transpose() * J;
    g = -(J.transpose() * F);
  }
  bool try_step(const Unknowns& delta) {
    x_next = moved(x, delta.head(eq.n));
    t_next = t + delta.tail(eq.m);
    return eq.residual(x_next, t_next, state_next, F_next, wrench_next) &&
           F_next.squaredNorm() < cost;
  }
  void accept() {
    x = x_next;
    t = t_next;
    state = state_next;
    F = F_next;
    wrench_norm = wrench_next;
    cost = F.squaredNorm();
  }
};

PoseSolveResult solve_equilibrium(const CableSet& cables, const CableVector& lengths,
                                  const Pose& guess, const Vec6& wrench, int n,
                                  const PoseSolveOptions& options) {
  const int m = cables.size();
  const Equilibrium eq{cables,
                       lengths,
                       wrench,
                       options.weight,
                       n,
                       m,
                       std::max(1.0, wrench.norm() + options.weight.force.norm())};
  CableState state = cable_state(cables, guess);  // throws on a zero-length cable at the guess
  // start: the least-squares tensions at the guess
  const CableVector t = state.structure.topRows(n).colPivHouseholderQr().solve(
      -external_wrench(wrench, options.weight, guess).head(n));
  EquilibriumFit fit{eq, options.tolerance, options.wrench_tolerance, guess, t, state};
  (void)eq.residual(fit.x, fit.t, fit.state, fit.F, fit.wrench_norm);
  fit.cost = fit.F.squaredNorm();
  const internal::LmOutcome lm =
      internal::levenberg_marquardt<SquareUnknowns, Unknowns>(fit, options.max_iterations);
  PoseSolveResult result;
  result.pose = fit.x;
  result.iterations = lm.iterations;
  result.residual = fit.F.tail(m).cwiseAbs().maxCoeff();
  result.wrench_residual = fit.wrench_norm;
  result.tensions = fit.t;
  if (fit.done()) {
    result.status = fit.t.minCoeff() < -options.wrench_tolerance ? PoseSolveStatus::kSlackCable
                                                                 : PoseSolveStatus::kConverged;
  } else if (lm.stalled) {
    SquareUnknowns JtJ;
    Unknowns g;
    fit.normal_equations(JtJ, g);
    result.status = lost_rank(JtJ) ? PoseSolveStatus::kSingular : PoseSolveStatus::kStalled;
  } else {
    result.status = PoseSolveStatus::kMaxIterations;
  }
  return result;
}

}  // namespace

Vec6 external_wrench(const Vec6& wrench, const CarrierWeight& weight, const Pose& pose) {
  Vec6 w = wrench;
  w.head<3>() += weight.force;
  w.tail<3>() += (pose.rotation() * weight.com_offset).cross(weight.force);
  return w;
}

Mat6 external_wrench_jacobian(const CarrierWeight& weight, const Pose& pose) {
  Mat6 K = Mat6::Zero();
  K.block<3, 3>(3, 3) = skew(weight.force) * skew(pose.rotation() * weight.com_offset);
  return K;
}

PoseSolveResult pose_from_lengths(const CableSet& cables, const CableVector& lengths,
                                  const Pose& guess, const Vec6& wrench,
                                  const PoseSolveOptions& options) {
  check_inputs(cables, lengths, guess, wrench, options);
  const bool point_mass = internal::is_point_mass(cables);
  const int n = point_mass ? 3 : 6;
  const int m = cables.size();
  Pose start = guess;
  start.orientation.normalize();
  if (m >= (point_mass ? 4 : 6)) return solve_geometric(cables, lengths, start, n, options);
  return solve_equilibrium(cables, lengths, start, wrench, n, options);
}

const char* to_string(PoseSolveStatus status) noexcept {
  switch (status) {
    case PoseSolveStatus::kConverged:
      return "converged";
    case PoseSolveStatus::kMaxIterations:
      return "max_iterations";
    case PoseSolveStatus::kSingular:
      return "singular";
    case PoseSolveStatus::kSlackCable:
      return "slack_cable";
    case PoseSolveStatus::kStalled:
      return "stalled";
  }
  return "unknown";
}

}  // namespace cdpr
