// Tension distribution of the general cable robot (issue 11): wrench balance and bounds, the
// exact method against a brute-force vertex search (redundancy 2) and the KKT conditions
// (redundancy 6), the closed form of Pott et al. (2009) where it is feasible, infeasibility
// reported without clamping, continuity along a trajectory, and bad input.
#include "cdpr/statics/tension_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include <Eigen/Dense>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cdpr/error.hpp"
#include "test_support/general_robots.hpp"
#include "test_support/poses.hpp"

namespace cdpr {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kBalanceTol = 1e-9;  // |A^T t + w| [N, N m], the figure

struct Case {
  StructureMatrix structure;
  Vec6 wrench;
};

// The carrier at a random pose near the centre, a payload of 5..40 kg and a disturbance of up
// to 50 N and 10 N m.
Case random_case(std::mt19937& rng, const CableSet& cables) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), mass(5.0, 40.0);
  const Pose pose = test::random_pose(rng, Vec3::Zero(), 0.4, 0.3);
  Case c{cable_state(cables, pose).structure, Vec6::Zero()};
  c.wrench << 50 * u(rng), 50 * u(rng), -9.81 * mass(rng) + 50 * u(rng), 10 * u(rng), 10 * u(rng),
      10 * u(rng);
  return c;
}

// Pott et al. (2009), eq. for the closed form written independently: t = t_m - A^T+ (w + A^T t_m)
// with the pseudo-inverse A^T+ = A (A^T A)^-1 of the full-row-rank A^T.
VectorXd pott_closed_form(const MatrixXd& At, const VectorXd& w, double t_min, double t_max) {
  const VectorXd t_m = VectorXd::Constant(At.cols(), 0.5 * (t_min + t_max));
  const MatrixXd pinv = At.transpose() * (At * At.transpose()).inverse();
  return t_m - pinv * (w + At * t_m);
}

// The exact optimum by brute force when ker A^T is 2-dimensional: t = t0 + N lambda, each bound
// a line in the lambda plane; the minimiser of |lambda| over the polygon is 0, the foot of a
// perpendicular from 0 to a line, or a vertex (two lines). Checks all candidates.
std::optional<VectorXd> brute_force_redundancy_two(const MatrixXd& At, const VectorXd& w,
                                                   double t_min, double t_max) {
  const VectorXd t0 = pott_closed_form(At, w, t_min, t_max);
  const Eigen::FullPivLU<MatrixXd> lu(At);
  const MatrixXd kernel = lu.kernel();
  if (kernel.cols() != 2) return std::nullopt;
  const MatrixXd N = kernel.householderQr().householderQ() * MatrixXd::Identity(At.cols(), 2);
  struct Line {
    Eigen::Vector2d n;
    double c;
  };  // n . lambda = c
  std::vector<Line> lines;
  for (Eigen::Index j = 0; j < At.cols(); ++j) {
    lines.push_back({N.row(j).transpose(), t_min - t0(j)});
    lines.push_back({N.row(j).transpose(), t_max - t0(j)});
  }
  std::vector<Eigen::Vector2d> candidates{Eigen::Vector2d::Zero()};
  for (const Line& a : lines) {
    candidates.push_back(a.c * a.n / a.n.squaredNorm());
    for (const Line& b : lines) {
      Eigen::Matrix2d M;
      M << a.n.transpose(), b.n.transpose();
      if (std::abs(M.determinant()) > 1e-12)
        candidates.push_back(M.inverse() * Eigen::Vector2d(a.c, b.c));
    }
  }
  const double tol = 1e-9 * t_max;
  std::optional<VectorXd> best;
  double best_norm = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& lambda : candidates) {
    const VectorXd t = t0 + N * lambda;
    if (t.minCoeff() >= t_min - tol && t.maxCoeff() <= t_max + tol && lambda.norm() < best_norm) {
      best_norm = lambda.norm();
      best = t;
    }
  }
  return best;
}

// KKT conditions of min |t - t_m|^2 / 2 s.t. A^T t = -w, t_min <= t <= t_max at a feasible t:
// t - t_m = A mu + sum_{lower active} nu_j e_j - sum_{upper active} nu_j e_j with nu >= 0.
// Returns the stationarity residual, or infinity when a multiplier has the wrong sign.
double kkt_error(const MatrixXd& At, const VectorXd& t, double t_min, double t_max) {
  const Eigen::Index m = t.size();
  const double active_tol = 1e-8 * t_max;
  std::vector<std::pair<Eigen::Index, double>> active;  // cable, sign
  for (Eigen::Index j = 0; j < m; ++j) {
    if (t(j) <= t_min + active_tol) active.emplace_back(j, 1.0);
    if (t(j) >= t_max - active_tol) active.emplace_back(j, -1.0);
  }
  MatrixXd G(m, At.rows() + static_cast<Eigen::Index>(active.size()));
  G.leftCols(At.rows()) = At.transpose();
  for (std::size_t k = 0; k < active.size(); ++k) {
    G.col(At.rows() + static_cast<Eigen::Index>(k)) =
        active[k].second * VectorXd::Unit(m, active[k].first);
  }
  const VectorXd g = t - VectorXd::Constant(m, 0.5 * (t_min + t_max));
  const VectorXd mult = G.completeOrthogonalDecomposition().solve(g);
  for (std::size_t k = 0; k < active.size(); ++k) {
    if (mult(At.rows() + static_cast<Eigen::Index>(k)) < -1e-9 * t_max) {
      return std::numeric_limits<double>::infinity();
    }
  }
  return (G * mult - g).norm();
}

void expect_balanced_within_bounds(const TensionDistribution& r, const StructureMatrix& At,
                                   const Vec6& w, double t_min, double t_max) {
  ASSERT_TRUE(r.feasible);
  ASSERT_LT((At * r.tensions + w).norm(), kBalanceTol);
  ASSERT_NEAR(r.wrench_residual, (At * r.tensions + w).norm(), 1e-15);
  ASSERT_GE(r.tensions.minCoeff(), t_min - 1e-10 * t_max);
  ASSERT_LE(r.tensions.maxCoeff(), t_max + 1e-10 * t_max);
  ASSERT_EQ(r.bound_violation,
            std::max({0.0, t_min - r.tensions.minCoeff(), r.tensions.maxCoeff() - t_max}));
}

TEST(TensionDistribution, ExactMatchesBruteForceOnRedundancyTwo) {
  std::mt19937 rng(test::test_seed() + 10);
  const CableSet cables = test::ipanema_like();
  constexpr double t_min = 10.0, t_max = 300.0;
  int interior = 0, active = 0, infeasible = 0, closed_form_failed = 0;
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const Case c = random_case(rng, cables);
    const TensionDistribution exact =
        distribute_tensions(c.structure, c.wrench, t_min, t_max, TensionMethod::kExact);
    const std::optional<VectorXd> brute =
        brute_force_redundancy_two(c.structure, c.wrench, t_min, t_max);
    ASSERT_EQ(exact.feasible, brute.has_value()) << "case " << i;
    if (!brute) {
      ++infeasible;
      continue;
    }
    expect_balanced_within_bounds(exact, c.structure, c.wrench, t_min, t_max);
    const double err = (exact.tensions - *brute).cwiseAbs().maxCoeff();
    worst = std::max(worst, err);
    ASSERT_LE(err, 1e-8 * t_max) << "case " << i << "\nexact " << exact.tensions.transpose()
                                 << "\nbrute " << brute->transpose();
    (exact.iterations == 0 ? interior : active)++;
    if (!distribute_tensions(c.structure, c.wrench, t_min, t_max, TensionMethod::kClosedForm)
             .feasible) {
      ++closed_form_failed;
    }
  }
  std::printf(
      "redundancy 2: %d interior, %d with active bounds (%d where the closed form "
      "fails), %d infeasible; max |t - t_brute| %.2e N\n",
      interior, active, closed_form_failed, infeasible, worst);
  // the sample must exercise every branch
  EXPECT_GT(interior, 100);
  EXPECT_GT(active, 100);
  EXPECT_GT(closed_form_failed, 50);
  EXPECT_GT(infeasible, 20);
}

TEST(TensionDistribution, ExactSatisfiesKktOnRedundancySix) {
  std::mt19937 rng(test::test_seed() + 11);
  const CableSet cables = test::twelve_cables();
  constexpr double t_min = 10.0, t_max = 200.0;
  int active = 0;
  for (int i = 0; i < 1000; ++i) {
    const Case c = random_case(rng, cables);
    const TensionDistribution exact =
        distribute_tensions(c.structure, c.wrench, t_min, t_max, TensionMethod::kExact);
    if (!exact.feasible) continue;
    expect_balanced_within_bounds(exact, c.structure, c.wrench, t_min, t_max);
    ASSERT_LE(kkt_error(c.structure, exact.tensions, t_min, t_max), 1e-8 * t_max) << "case " << i;
    if (exact.iterations > 0) {
      ++active;
      // the check discriminates: a feasible neighbour along ker A^T is not optimal
      const MatrixXd kernel = Eigen::FullPivLU<MatrixXd>(MatrixXd(c.structure)).kernel();
      VectorXd shifted = exact.tensions;
      for (double s : {1e-3, -1e-3}) {
        const VectorXd candidate = exact.tensions + s * kernel.col(0).normalized();
        if (candidate.minCoeff() >= t_min && candidate.maxCoeff() <= t_max) shifted = candidate;
      }
      if (shifted != exact.tensions) {
        ASSERT_GT(kkt_error(c.structure, shifted, t_min, t_max), 1e-6);
      }
    }
  }
  EXPECT_GT(active, 100);
}

TEST(TensionDistribution, ClosedFormEqualsExactWhenFeasibleAndInterior) {
  std::mt19937 rng(test::test_seed() + 12);
  const CableSet cables = test::ipanema_like();
  int compared = 0;
  for (int i = 0; i < 1000; ++i) {
    const Case c = random_case(rng, cables);
    const TensionDistribution closed =
        distribute_tensions(c.structure, c.wrench, 10.0, 400.0, TensionMethod::kClosedForm);
    const VectorXd pott = pott_closed_form(c.structure, c.wrench, 10.0, 400.0);
    ASSERT_LE((closed.tensions - pott).cwiseAbs().maxCoeff(), 1e-10);
    ASSERT_LT(closed.wrench_residual, kBalanceTol);
    ASSERT_EQ(closed.feasible, pott.minCoeff() >= 10.0 && pott.maxCoeff() <= 400.0);
    if (!closed.feasible) {
      ASSERT_GT(closed.bound_violation, 0.0);
      continue;
    }
    const TensionDistribution exact =
        distribute_tensions(c.structure, c.wrench, 10.0, 400.0, TensionMethod::kExact);
    ASSERT_TRUE(exact.feasible);
    ASSERT_EQ(exact.iterations, 0);
    ASSERT_LE((exact.tensions - closed.tensions).cwiseAbs().maxCoeff(), 1e-12);
    ++compared;
  }
  EXPECT_GT(compared, 300);
}

TEST(TensionDistribution, InfeasibleWrenchIsReportedNotClamped) {
  const CableSet cables = test::ipanema_like();
  const StructureMatrix At = cable_state(cables, Pose{}).structure;
  // 1000 kg on cables rated 1000 N
  const Vec6 w = (Vec6() << 0, 0, -9810, 0, 0, 0).finished();
  for (const TensionMethod method : {TensionMethod::kExact, TensionMethod::kClosedForm}) {
    const TensionDistribution r = distribute_tensions(At, w, 10.0, 1000.0, method);
    EXPECT_FALSE(r.feasible);
    EXPECT_GT(r.bound_violation, 100.0);
    // what is reported is what was computed: the bound is exceeded, and the wrench still held
    EXPECT_EQ(r.bound_violation,
              std::max({0.0, 10.0 - r.tensions.minCoeff(), r.tensions.maxCoeff() - 1000.0}));
    EXPECT_LT(r.wrench_residual, kBalanceTol * 10);
  }
  // a wrench four cables cannot hold at all (4 columns span 4 of the 6 wrench dimensions)
  const CableSet hanging = test::suspended_four();
  const Pose up{Vec3(0, 0, 0.5), Quat::Identity()};
  const StructureMatrix At4 = cable_state(hanging, up).structure;
  const Vec6 twist_moment = (Vec6() << 10, 20, -196.2, 3, -4, 5).finished();
  const TensionDistribution r =
      distribute_tensions(At4, twist_moment, 0.0, 1000.0, TensionMethod::kExact);
  EXPECT_FALSE(r.feasible);
  EXPECT_GT(r.wrench_residual, 1.0);
  // ... and the weight alone, which it can
  const TensionDistribution ok = distribute_tensions(
      At4, (Vec6() << 0, 0, -196.2, 0, 0, 0).finished(), 0.0, 1000.0, TensionMethod::kExact);
  EXPECT_TRUE(ok.feasible);
  EXPECT_LT(ok.wrench_residual, kBalanceTol);
}

// Point mass: attachments at A, only the force rows (dof = 3).
TEST(TensionDistribution, PointMassUsesTheForceRows) {
  CableSet cables = test::ipanema_like();
  cables.attachments.setZero();
  std::mt19937 rng(test::test_seed() + 13);
  int active = 0;
  for (int i = 0; i < 500; ++i) {
    const Case c = random_case(rng, cables);
    Vec6 w = c.wrench;
    w.tail<3>() = Vec3(1e3, -1e3, 1e3);  // ignored with dof = 3
    const TensionDistribution r =
        distribute_tensions(c.structure, w, 10.0, 150.0, TensionMethod::kExact, 3);
    const auto brute = [&]() -> bool {  // redundancy 5: KKT instead
      return kkt_error(c.structure.topRows(3), r.tensions, 10.0, 150.0) < 1e-8 * 150.0;
    };
    if (!r.feasible) continue;
    ASSERT_LT((c.structure.topRows(3) * r.tensions + w.head<3>()).norm(), kBalanceTol);
    ASSERT_TRUE(brute());
    active += r.iterations > 0;
  }
  EXPECT_GT(active, 50);
}

// The point mass on three or four cables takes the closed-form split (the seed's models). The
// same problem written as dof 6 with zero moment rows goes through the QR and the dual active-set
// method: both must give the same verdict and, where feasible, the same tensions; where
// infeasible, the closed form steps aside, so the tensions (the binding cable) are the QR path's.
TEST(TensionDistribution, PointMassClosedFormEqualsTheGeneralPath) {
  std::mt19937 rng(test::test_seed() + 29);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int compared = 0, active = 0, infeasible = 0;
  for (const int m : {3, 4}) {
    for (int i = 0; i < 2000; ++i) {
      StructureMatrix S = StructureMatrix::Zero(6, m);
      for (int j = 0; j < m; ++j) {
        const Vec3 u(unit(rng), unit(rng), 0.2 + std::abs(unit(rng)));  // ropes pull upwards-ish
        S.col(j).head<3>() = u.normalized();
      }
      Vec6 w = Vec6::Zero();
      w.head<3>() = Vec3(30.0 * unit(rng), 30.0 * unit(rng), -100.0 - 100.0 * std::abs(unit(rng)));
      for (const TensionMethod method : {TensionMethod::kExact, TensionMethod::kClosedForm}) {
        const TensionDistribution fast = distribute_tensions(S, w, 10.0, 150.0, method, 3);
        const TensionDistribution general = distribute_tensions(S, w, 10.0, 150.0, method, 6);
        ASSERT_EQ(fast.feasible, general.feasible) << "m " << m << " case " << i;
        ASSERT_EQ(fast.tensions.size(), m);
        const double tolerance = 1e-9 * std::max(1.0, general.tensions.cwiseAbs().maxCoeff());
        EXPECT_LT((fast.tensions - general.tensions).cwiseAbs().maxCoeff(), tolerance)
            << "m " << m << " case " << i;
        if (method == TensionMethod::kExact) {
          EXPECT_EQ(fast.iterations > 0, general.iterations > 0);
        }
        ++compared;
        active += fast.feasible && fast.iterations > 0;
        infeasible += !fast.feasible;
      }
    }
  }
  EXPECT_EQ(compared, 8000);
  EXPECT_GT(active, 100);      // the bound-active branch (lambda != 0) is exercised
  EXPECT_GT(infeasible, 100);  // and the fall-through
}

// Along a smooth path the exact tensions are a Lipschitz function of the path parameter: the
// largest jump between samples halves when the samples double. A discontinuity (a switch of
// branch, or a clamp) would not shrink.
TEST(TensionDistribution, ExactTensionsAreContinuousAlongATrajectory) {
  const CableSet cables = test::ipanema_like();
  constexpr double t_min = 10.0, t_max = 250.0;
  const auto path = [](double s) {
    const double a = 2.0 * std::numbers::pi * s;
    return pose_from_xyz_rpy((Vec6() << 0.5 * std::sin(a), 0.3 * std::sin(2 * a), 0.3 * std::cos(a),
                              0.25 * std::sin(a), 0.2 * std::cos(2 * a), 0.3 * std::sin(a))
                                 .finished());
  };
  const Vec6 w = (Vec6() << 0, 0, -9.81 * 10, 0, 0, 0).finished();  // 10 kg
  const auto max_jump = [&](int samples, int& active, int& closed_failed) {
    double jump = 0.0;
    CableVector previous;
    active = closed_failed = 0;
    for (int k = 0; k <= samples; ++k) {
      const StructureMatrix At = cable_state(cables, path(double(k) / samples)).structure;
      const TensionDistribution r = distribute_tensions(At, w, t_min, t_max, TensionMethod::kExact);
      EXPECT_TRUE(r.feasible) << "sample " << k;
      active += r.iterations > 0;
      closed_failed +=
          !distribute_tensions(At, w, t_min, t_max, TensionMethod::kClosedForm).feasible;
      if (k > 0) jump = std::max(jump, (r.tensions - previous).cwiseAbs().maxCoeff());
      previous = r.tensions;
    }
    return jump;
  };
  int active = 0, closed_failed = 0, active2 = 0, closed_failed2 = 0;
  const double jump = max_jump(1000, active, closed_failed);
  const double jump2 = max_jump(2000, active2, closed_failed2);
  std::printf(
      "trajectory: max tension jump %.3f N at 1000 samples, %.3f N at 2000 (%d of 1000 "
      "samples with active bounds, closed form infeasible at %d)\n",
      jump, jump2, active, closed_failed);
  EXPECT_GT(active, 100);        // the bounds shape the solution on part of the path
  EXPECT_GT(closed_failed, 50);  // where the closed form would have failed
  EXPECT_LT(jump2, 0.6 * jump);  // Lipschitz: halves with the step
  EXPECT_LT(jump, 3.0);          // [N] with tensions up to 250 N, path steps of ~5 mm
}

TEST(TensionDistribution, BadInputIsInvalidArgument) {
  const StructureMatrix At = cable_state(test::ipanema_like(), Pose{}).structure;
  const Vec6 w = (Vec6() << 0, 0, -100, 0, 0, 0).finished();
  using ::testing::HasSubstr;
  try {
    (void)distribute_tensions(At, w, 100.0, 10.0, TensionMethod::kExact);
    FAIL() << "t_min > t_max accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr("t_min = 100 N exceeds t_max = 10 N"));
  }
  EXPECT_THROW((void)distribute_tensions(At, w, 0.0, std::numeric_limits<double>::infinity(),
                                         TensionMethod::kExact),
               InvalidArgument);
  EXPECT_THROW(
      (void)distribute_tensions(At, Vec6::Constant(std::nan("")), 0.0, 10.0, TensionMethod::kExact),
      InvalidArgument);
  try {
    (void)distribute_tensions(At, w, 0.0, 10.0, TensionMethod::kExact, 4);
    FAIL() << "dof 4 accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr("dof must be 3"));
  }
  StructureMatrix bad = At;
  bad(2, 5) = std::nan("");
  EXPECT_THROW((void)distribute_tensions(bad, w, 0.0, 10.0, TensionMethod::kExact),
               InvalidArgument);
}

}  // namespace
}  // namespace cdpr
