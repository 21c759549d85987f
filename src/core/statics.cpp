#include "cdpr/statics/statics.hpp"

#include <array>
#include <limits>

#include <Eigen/Dense>

#include "cdpr/kinematics/inverse_kinematics.hpp"

namespace cdpr {

Mat3 moment_map(const RobotModel& model, const Vec3& p_WA, MomentMapping mapping) {
  const Mat3 J =
      mapping == MomentMapping::kExact ? jacobian(model, p_WA) : seed_adapted_jacobian(model, p_WA);
  return J.transpose().inverse();
}

RunVector minimum_norm_tensions(const RobotModel& model, const Vec3& torques,
                                const Vec3& winch_angles) {
  // tension_map() holds 1/R_ref: each winding's torque rescaled by R_ref / R_eff (1 for a
  // constant drum)
  const Vec3 scale = model.radii().cwiseQuotient(effective_radii(model, winch_angles));
  // lazy: a coefficient loop, where Eigen's GEMV kernel costs more than the 3 columns' arithmetic
  return model.tension_map().lazyProduct(torques.cwiseProduct(scale));
}

RunVector run_tensions(const RobotModel& model, const Vec3& torques, const Vec3& winch_angles) {
  RunVector t = minimum_norm_tensions(model, torques, winch_angles);
  if (model.num_loops() > 0) t += model.loop_tensions();
  return t;
}

SegmentVector line_forces(const RobotModel& model, const RunVector& tensions) {
  return model.run_lines().transpose().lazyProduct(tensions);
}

namespace {

constexpr int kMaxVars = kMaxRuns + 1;
using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxVars, kMaxVars>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxVars, 1>;

// Calls visit(rows, size) for every size-subset of {0..n-1} in lexicographic order.
template <typename Visit>
void for_each_subset(int n, int size, Visit&& visit) {
  std::array<int, kMaxVars> rows{};
  if (size > n || size <= 0) return;
  for (int k = 0; k < size; ++k) rows[static_cast<std::size_t>(k)] = k;
  while (true) {
    visit(rows, size);
    int k = size - 1;
    while (k >= 0 && rows[static_cast<std::size_t>(k)] == n - size + k) --k;
    if (k < 0) return;
    ++rows[static_cast<std::size_t>(k)];
    for (int j = k + 1; j < size; ++j) {
      rows[static_cast<std::size_t>(j)] = rows[static_cast<std::size_t>(j - 1)] + 1;
    }
  }
}

}  // namespace

// The LP  max t  s.t.  T_mn + N alpha >= T_min + t  in (alpha, t). Its feasible set has no line
// (N has full column rank), so it is unbounded exactly when some d has N d >= 1, and such a d
// exists at a vertex of {d : N d >= 1}, where k rows hold with equality; otherwise the optimum
// is a vertex where k + 1 rows hold. Both are enumerated (C(m, k + 1) small solves).
TensionFeasibility tension_feasibility(const RobotModel& model, const RunVector& minimum_norm) {
  const LoopMatrix& N = model.loop_basis();
  const int m = static_cast<int>(minimum_norm.size());
  const int k = static_cast<int>(N.cols());
  const double t_min = model.spec().min_tension;
  TensionFeasibility f;
  f.best = model.pretension();
  f.lower.resize(k);
  f.upper.resize(k);
  if (k == 0) {
    f.margin = minimum_norm.minCoeff() - t_min;
    f.feasible = f.margin >= 0.0;
    return f;
  }
  const RunVector c = RunVector::Constant(m, t_min) - minimum_norm;  // N alpha - t >= c
  const double tol = 1e-9 * (1.0 + c.cwiseAbs().maxCoeff());
  constexpr double kInf = std::numeric_limits<double>::infinity();

  if (k == 1) {
    // one loop (every seed routing): the same LP in one variable, max_a min_r (N_r a - c_r), a
    // concave broken line whose top is where two of its lines cross; no LU needed
    const auto n = N.col(0);
    if ((n.array() > 0.0).all() || (n.array() < 0.0).all()) {
      f.margin = kInf;
    } else {
      f.margin = -kInf;
      for (int r = 0; r < m; ++r) {
        for (int q = r + 1; q < m; ++q) {
          if (n(r) == n(q)) continue;
          const double a = (c(r) - c(q)) / (n(r) - n(q));
          const double t = (n * a - c).minCoeff();
          if (t > f.margin) {
            f.margin = t;
            f.best(0) = a;
          }
        }
      }
    }
  } else {
    bool unbounded = false;
    for_each_subset(m, k, [&](const std::array<int, kMaxVars>& rows, int size) {
      if (unbounded) return;
      SmallMatrix A(size, k);
      for (int r = 0; r < size; ++r) A.row(r) = N.row(rows[static_cast<std::size_t>(r)]);
      const Eigen::FullPivLU<SmallMatrix> lu(A);
      if (!lu.isInvertible()) return;
      const SmallVector d = lu.solve(SmallVector::Ones(size));
      if ((N * d).minCoeff() >= 1.0 - 1e-9) unbounded = true;
    });
    if (unbounded) {
      f.margin = kInf;
    } else {
      f.margin = -kInf;
      for_each_subset(m, k + 1, [&](const std::array<int, kMaxVars>& rows, int size) {
        SmallMatrix A(size, k + 1);
        SmallVector b(size);
        for (int r = 0; r < size; ++r) {
          const int run = rows[static_cast<std::size_t>(r)];
          A.row(r).head(k) = N.row(run);
          A(r, k) = -1.0;
          b(r) = c(run);
        }
        const Eigen::FullPivLU<SmallMatrix> lu(A);
        if (!lu.isInvertible()) return;
        const SmallVector x = lu.solve(b);
        const double t = x(k);
        if (!(t > f.margin)) return;
        if (((N * x.head(k)).array() - t - c.array()).minCoeff() < -tol) return;
        f.margin = t;
        f.best = x.head(k);
      });
    }
  }
  f.feasible = f.margin >= -tol;

  // intervals of each loop with the others at the model's pretension
  const RunVector rig = minimum_norm + N * model.pretension();
  for (int j = 0; j < k; ++j) {
    double lo = -kInf, hi = kInf;
    for (int r = 0; r < m; ++r) {
      const double n = N(r, j);
      const double base = rig(r) - n * model.pretension()(j);
      if (n > 0.0) {
        lo = std::max(lo, (t_min - base) / n);
      } else if (n < 0.0) {
        hi = std::min(hi, (t_min - base) / n);
      } else if (base < t_min) {
        lo = kInf;
        hi = -kInf;
      }
    }
    f.lower(j) = lo;
    f.upper(j) = hi;
  }
  return f;
}

StaticsResult statics(const RobotModel& model, const Vec3& p_WA, const Vec3& external_force,
                      MomentMapping mapping) {
  StaticsResult result;
  result.load = Vec3(0.0, 0.0, -model.mass() * model.gravity()) + external_force;
  const InverseKinematicsResult ik = inverse_kinematics(model, p_WA);
  const Vec3& angles = ik.winch_angles;
  const Mat3& J = ik.jacobian;
  // Virtual work (eq. 7): M^T theta' = W^T p' for every p', so J^T M = W (eq. 12).
  const Mat3 J_map = mapping == MomentMapping::kExact ? J : seed_adapted_jacobian(model, p_WA);
  result.winch_torques = J_map.transpose().partialPivLu().solve(result.load);
  result.force_residual = J.transpose() * result.winch_torques - result.load;
  result.minimum_norm_tensions = minimum_norm_tensions(model, result.winch_torques, angles);
  result.tensions = result.minimum_norm_tensions;
  if (model.num_loops() > 0) result.tensions += model.loop_tensions();
  result.feasibility = tension_feasibility(model, result.minimum_norm_tensions);
  result.tension_min = result.tensions.minCoeff();
  const double limit = model.spec().min_tension;
  result.slack_runs = static_cast<int>((result.tensions.array() < limit).count());
  return result;
}

StaticsResult statics(const RobotModel& model, const Vec3& p_WA, const Vec3& external_force) {
  return statics(model, p_WA, external_force, model.spec().mapping);
}

}  // namespace cdpr
