#include "cdpr/statics/tension_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Dense>

#include "cdpr/error.hpp"
#include "number_text.hpp"

namespace cdpr {
namespace {

using Eigen::Index;
using DofVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
using DofMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
using CablesByDof = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxCables, 6>;
using CableSquare =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxCables, kMaxCables>;
using RedundancyVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxCables, 1>;
using ActiveList = Eigen::Matrix<int, Eigen::Dynamic, 1, 0, kMaxCables, 1>;

// A column of A^T below this fraction of the largest pivot counts as dependent (rank loss).
constexpr double kRankThreshold = 1e-10;
// Tension bounds hold to this fraction of max(1 N, |t_min|, |t_max|) [N].
constexpr double kBoundTolerance = 1e-10;
// The wrench is held when |A^T t + w| <= this fraction of max(1, |w|) [N, N m].
constexpr double kWrenchTolerance = 1e-9;

// The tensions holding the wrench, split as t = t_p + N lambda: t_p the solution nearest t_mean
// (the closed form, Pott et al. 2009), N an orthonormal basis of ker A^T (redundancy r = m - rank).
// Because t_p - t_mean lies in range(A) = (ker A^T)^perp, |t - t_mean|^2 = |t_p - t_mean|^2 +
// |lambda|^2: the exact method is a least-distance problem in lambda alone.
struct Split {
  CableVector t_p;
  CableSquare N;  // m x r
};

// From a rank-revealing QR A P = Q R of A = (A^T)^T (m x dof): range(A) is spanned by the first
// `rank` columns Q1 of Q and ker A^T by the rest. t_p = t_mean + Q1 y with A^T Q1 = P R_top^T, so
// R_top^T y = -P^T (w + A^T t_mean), a triangular solve at full rank and a small least-squares
// problem (minimum wrench residual) when A^T has lost rank.
void split(const StructureMatrix& structure, const DofVector& w, int dof, double t_mean,
           Split& out) {
  const Index m = structure.cols();
  const CablesByDof A = structure.topRows(dof).transpose();
  Eigen::ColPivHouseholderQR<CablesByDof> qr(m, dof);
  qr.setThreshold(kRankThreshold);
  qr.compute(A);
  const Index rank = qr.rank();
  const CableSquare Q = qr.householderQ();
  const CableVector t_mean_vector = CableVector::Constant(m, t_mean);
  const DofVector g = w + structure.topRows(dof) * t_mean_vector;
  const DofVector h = qr.colsPermutation().transpose() * g;
  DofVector y(rank);
  if (rank == dof) {
    y = -qr.matrixQR().topLeftCorner(dof, dof).triangularView<Eigen::Upper>().transpose().solve(h);
  } else if (rank > 0) {
    const DofMatrix M = qr.matrixQR().topRows(rank).triangularView<Eigen::Upper>().transpose();
    y = -M.householderQr().solve(h);
  }
  out.t_p = t_mean_vector + Q.leftCols(rank) * y;
  out.N = Q.rightCols(m - rank);
}

// Givens rotation (c, s) with c a + s b = hypot(a, b), -s a + c b = 0.
struct Givens {
  double c;
  double s;
};
Givens givens(double a, double b) {
  const double h = std::hypot(a, b);
  if (h == 0.0) return {1.0, 0.0};
  return {a / h, b / h};
}

// The least-distance problem min |x|^2 / 2 s.t. n_i . x >= d_i, i = 0..2m-1 (n_i = N_i, d_i =
// t_min - t_p_i for the lower bound of cable i; n_{m+i} = -N_i, d_{m+i} = t_p_i - t_max for its
// upper bound), by the dual active-set method of Goldfarb and Idnani (Math. Programming 27,
// 1983, "A numerically stable dual method for solving strictly convex quadratic programs").
// Why this method: it starts at the unconstrained minimum x = 0, which is the closed form, so an
// interior closed form costs no iteration; it needs no feasible start (no phase 1); it ends in a
// finite number of steps, either at the exact optimum or with a proof of infeasibility (a
// violated constraint that no step along the active set can satisfy); and with the Hessian I the
// factors are just J (orthogonal, r x r) and R (upper triangular), updated by Givens rotations in
// fixed-capacity storage. Returns false when the constraints are infeasible.
class LeastDistance {
 public:
  LeastDistance(const Split& s, double t_min, double t_max, double tolerance)
      : s_(s), t_min_(t_min), t_max_(t_max), tolerance_(tolerance) {
    r_ = static_cast<int>(s.N.cols());
    m_ = static_cast<int>(s.N.rows());
    x_.setZero(r_);
    J_.setIdentity(r_, r_);
    R_.setZero(r_, r_);
    u_.setZero(r_);  // at most r independent normals are ever active
    active_.setZero(r_);
  }

  bool solve(int& iterations) {
    const int max_steps = 8 * m_ + 16;  // never reached in exact arithmetic (finite method)
    for (;;) {
      // the most violated bound
      const CableVector t = s_.t_p + s_.N * x_;
      int p = -1;
      double s_p = -tolerance_;
      for (int j = 0; j < m_; ++j) {
        if (t(j) - t_min_ < s_p) {
          s_p = t(j) - t_min_;
          p = j;
        }
        if (t_max_ - t(j) < s_p) {
          s_p = t_max_ - t(j);
          p = m_ + j;
        }
      }
      if (p < 0) return true;
      double u_p = 0.0;  // multiplier of the entering constraint
      for (;;) {
        if (++iterations > max_steps) return false;
        const RedundancyVector n = normal(p);
        const RedundancyVector d = J_.transpose() * n;
        // primal direction z in the orthogonal complement of the active normals, dual r
        const RedundancyVector z = J_.rightCols(r_ - q_) * d.tail(r_ - q_);
        RedundancyVector rr =
            R_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>().solve(d.head(q_));
        double t1 = std::numeric_limits<double>::infinity();
        int drop = -1;
        for (int l = 0; l < q_; ++l) {
          if (rr(l) > 1e-14 && u_(l) / rr(l) < t1) {
            t1 = u_(l) / rr(l);
            drop = l;
          }
        }
        const double zn = z.dot(n);
        const double slack = n.dot(x_) - offset(p);
        const double t2 = z.norm() > 1e-12 ? -slack / zn : std::numeric_limits<double>::infinity();
        if (drop < 0 && !std::isfinite(t2)) return false;  // no multiplier can grow: infeasible
        const double step = std::min(t1, t2);
        if (std::isfinite(t2)) x_ += step * z;
        u_.head(q_) -= step * rr.head(q_);
        u_p += step;
        if (std::isfinite(t2) && t2 <= t1) {
          add(p, u_p, d);
          break;
        }
        remove(drop);
      }
    }
  }

  [[nodiscard]] CableVector tensions() const { return s_.t_p + s_.N * x_; }

 private:
  [[nodiscard]] RedundancyVector normal(int i) const {
    return i < m_ ? RedundancyVector(s_.N.row(i).transpose())
                  : RedundancyVector(-s_.N.row(i - m_).transpose());
  }
  [[nodiscard]] double offset(int i) const {
    return i < m_ ? t_min_ - s_.t_p(i) : s_.t_p(i - m_) - t_max_;
  }

  // rotate d = J^T n so that only its first q + 1 entries remain; they become R's new column
  void add(int p, double u_p, RedundancyVector d) {
    for (int j = r_ - 1; j > q_; --j) {
      const Givens g = givens(d(j - 1), d(j));
      d(j - 1) = g.c * d(j - 1) + g.s * d(j);
      d(j) = 0.0;
      rotate_columns(j - 1, g);
    }
    R_.col(q_).head(q_ + 1) = d.head(q_ + 1);
    active_(q_) = p;
    u_(q_) = u_p;
    ++q_;
  }

  // delete column l of R and restore its triangle with rotations of rows l, l+1, ... (and the
  // same rotations of J's columns, as R = J^T [active normals])
  void remove(int l) {
    for (int k = l; k + 1 < q_; ++k) {
      R_.col(k) = R_.col(k + 1);
      active_(k) = active_(k + 1);
      u_(k) = u_(k + 1);
    }
    --q_;
    R_.col(q_).setZero();
    for (int k = l; k < q_; ++k) {
      const Givens g = givens(R_(k, k), R_(k + 1, k));
      for (int c = k; c < q_; ++c) {
        const double a = R_(k, c);
        const double b = R_(k + 1, c);
        R_(k, c) = g.c * a + g.s * b;
        R_(k + 1, c) = -g.s * a + g.c * b;
      }
      rotate_columns(k, g);
    }
  }

  void rotate_columns(int k, const Givens& g) {
    for (int i = 0; i < r_; ++i) {
      const double a = J_(i, k);
      const double b = J_(i, k + 1);
      J_(i, k) = g.c * a + g.s * b;
      J_(i, k + 1) = -g.s * a + g.c * b;
    }
  }

  const Split& s_;
  double t_min_;
  double t_max_;
  double tolerance_;
  int r_{0};
  int m_{0};
  int q_{0};  // active constraints
  RedundancyVector x_;
  CableSquare J_;
  CableSquare R_;
  RedundancyVector u_;
  ActiveList active_;
};

// The 3-DOF point mass on three or four runs (the seed's models, every workspace grid of them):
// the split in closed form instead of a QR. S = A^T's force rows (3 x m).
// - three runs: t = -S^-1 w, unique (adjugate inverse);
// - four runs: ker S is spanned by n_j = (-1)^j det(S without column j) (the generalized cross
//   product); t_p = t_mean + d with S d = -(w + S t_mean 1), d orthogonal to n; the exact method's
//   min |lambda| over the bounds on t_p + n lambda is the point of an interval nearest 0.
// Returns the active-set steps the exact method takes (0, or 1 when a bound is active), or -1 (the
// general path decides) below full rank and whenever the result is not feasible: an infeasible
// point then reports the same tensions, hence the same binding cable, as for any other robot.
int point_mass_closed_form(const StructureMatrix& structure, const DofVector& w, double t_min,
                           double t_max, TensionMethod method, double bound_tolerance,
                           CableVector& t) {
  const Index m = structure.cols();
  const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxCables> S = structure.topRows<3>();
  const Eigen::Vector3d wf = w.head<3>();
  const double scale = S.colwise().norm().maxCoeff();
  const double singular = kRankThreshold * scale * scale * scale;
  const auto solve3 = [](const Eigen::Matrix3d& B, const Eigen::Vector3d& b, double det) {
    Eigen::Matrix3d adj;
    adj.col(0) = B.col(1).cross(B.col(2));
    adj.col(1) = B.col(2).cross(B.col(0));
    adj.col(2) = B.col(0).cross(B.col(1));
    return Eigen::Vector3d(adj.transpose() * b / det);  // B^-1 = adj(B) / det, rows = cofactors
  };
  const auto within = [&](double x) {
    return x >= t_min - bound_tolerance && x <= t_max + bound_tolerance;
  };
  if (m == 3) {
    const Eigen::Matrix3d B = S.leftCols<3>();
    const double det = B.determinant();
    if (!(std::abs(det) > singular)) return -1;
    const Eigen::Vector3d x = solve3(B, -wf, det);
    if (!(within(x(0)) && within(x(1)) && within(x(2)))) return -1;
    t = x;
    return 0;
  }
  if (m != 4) return -1;
  Eigen::Vector4d n;
  Eigen::Matrix3d minor[4];
  for (int j = 0; j < 4; ++j) {
    for (int c = 0, k = 0; c < 4; ++c) {
      if (c != j) minor[j].col(k++) = S.col(c);
    }
    n(j) = ((j % 2 == 0) ? 1.0 : -1.0) * minor[j].determinant();
  }
  Index pivot = 0;
  if (!(n.cwiseAbs().maxCoeff(&pivot) > singular)) return -1;
  const double t_mean = 0.5 * (t_min + t_max);
  const Eigen::Vector3d g = wf + t_mean * S.rowwise().sum();
  const Eigen::Vector3d d3 = solve3(minor[pivot], -g, n(pivot) * (pivot % 2 == 0 ? 1.0 : -1.0));
  Eigen::Vector4d d = Eigen::Vector4d::Zero();
  for (int c = 0, k = 0; c < 4; ++c) {
    if (c != pivot) d(c) = d3(k++);
  }
  const Eigen::Vector4d u = n.normalized();
  const Eigen::Vector4d t_p = Eigen::Vector4d::Constant(t_mean) + d - u * u.dot(d);
  double lambda = 0.0;
  if (method == TensionMethod::kExact) {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 4; ++i) {
      if (u(i) == 0.0) {
        if (!within(t_p(i))) return -1;
        continue;
      }
      const double a = (t_min - t_p(i)) / u(i), b = (t_max - t_p(i)) / u(i);
      lo = std::max(lo, std::min(a, b));
      hi = std::min(hi, std::max(a, b));
    }
    if (!(lo <= hi)) return -1;
    lambda = std::clamp(0.0, lo, hi);
  }
  const Eigen::Vector4d x = t_p + u * lambda;
  for (int i = 0; i < 4; ++i) {
    if (!within(x(i))) return -1;
  }
  t = x;
  return lambda == 0.0 ? 0 : 1;
}

void check_inputs(const StructureMatrix& structure, const Vec6& wrench, double t_min, double t_max,
                  int dof) {
  if (dof != 3 && dof != 6) {
    throw InvalidArgument(
        "distribute_tensions: dof must be 3 (point mass) or 6 (rigid body), got " +
        std::to_string(dof));
  }
  if (structure.cols() < 1) throw InvalidArgument("distribute_tensions: no cables");
  if (!structure.allFinite()) {
    throw InvalidArgument("distribute_tensions: the structure matrix is not finite");
  }
  if (!wrench.allFinite()) throw InvalidArgument("distribute_tensions: the wrench is not finite");
  if (!std::isfinite(t_min) || !std::isfinite(t_max)) {
    throw InvalidArgument("distribute_tensions: tension bounds must be finite, got t_min = " +
                          internal::number_text(t_min) +
                          " N, t_max = " + internal::number_text(t_max) + " N");
  }
  if (t_min > t_max) {
    throw InvalidArgument("distribute_tensions: t_min = " + internal::number_text(t_min) +
                          " N exceeds t_max = " + internal::number_text(t_max) + " N");
  }
}

}  // namespace

TensionDistribution distribute_tensions(const StructureMatrix& structure, const Vec6& wrench,
                                        double t_min, double t_max, TensionMethod method, int dof) {
  check_inputs(structure, wrench, t_min, t_max, dof);
  const DofVector w = wrench.head(dof);
  const double bound_tolerance =
      kBoundTolerance * std::max({1.0, std::abs(t_min), std::abs(t_max)});

  TensionDistribution out;
  const int steps = dof == 3 ? point_mass_closed_form(structure, w, t_min, t_max, method,
                                                      bound_tolerance, out.tensions)
                             : -1;
  if (steps >= 0) {
    out.feasible = true;
    out.iterations = steps;
    out.wrench_residual = (structure.topRows(dof) * out.tensions + w).norm();
    out.bound_violation =
        std::max({0.0, t_min - out.tensions.minCoeff(), out.tensions.maxCoeff() - t_max});
    // the same acceptance as the general path's; a rounding miss falls through to it
    if (out.wrench_residual <= kWrenchTolerance * std::max(1.0, w.norm())) return out;
  }
  Split s;
  split(structure, w, dof, 0.5 * (t_min + t_max), s);
  if (method == TensionMethod::kExact && s.N.cols() > 0) {
    LeastDistance qp(s, t_min, t_max, bound_tolerance);
    out.feasible = qp.solve(out.iterations);
    out.tensions = qp.tensions();
  } else {
    out.feasible = true;
    out.tensions = s.t_p;
  }

  out.wrench_residual = (structure.topRows(dof) * out.tensions + w).norm();
  out.bound_violation =
      std::max({0.0, t_min - out.tensions.minCoeff(), out.tensions.maxCoeff() - t_max});
  out.feasible = out.feasible && out.bound_violation <= bound_tolerance &&
                 out.wrench_residual <= kWrenchTolerance * std::max(1.0, w.norm());
  return out;
}

}  // namespace cdpr
