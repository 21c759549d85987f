// Wrench-feasible and wrench-closure workspace (issues 11, 12): the point-mass criterion against
// check_workspace, exact feasibility and closure against brute-force vertex enumeration,
// symmetry, determinism for any thread count, the inscribed box against a brute-force search,
// the built-in models' fractions, and bad options.
#include "cdpr/statics/wrench_workspace.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "cdpr/error.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/kinematics/workspace.hpp"
#include "cdpr/statics/statics.hpp"
#include "test_support/builtin_models.hpp"

namespace cdpr {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kInf = std::numeric_limits<double>::infinity();

// A point mass on four cables from the top corners of a 2 x 2 x 1.5 m frame, one winch each:
// symmetric under x -> d - x and y -> s - y.
const char* kSymmetricFour = R"(schema_version: 1
name: four
frame: {d: 2.0, s: 2.0, v: 1.5}
carrier: {mass: 10.0}
segments:
  k: {anchor: k}
  h: {anchor: h}
  m: {anchor: m}
  n: {anchor: n}
runs: {rk: [k], rh: [h], rm: [m], rn: [n]}
winches:
  - {name: W1, drive: single, radius: 0.1, runs: {rk: +1}}
  - {name: W2, drive: single, radius: 0.1, runs: {rh: +1}}
  - {name: W3, drive: single, radius: 0.1, runs: {rm: +1}}
  - {name: W4, drive: single, radius: 0.1, runs: {rn: +1}}
reference_position: [1.0, 1.0, -0.7]
min_tension: 5.0
max_tension: 200.0
)";

// The run structure matrix's dof rows at a point, built here from the geometry (not the
// evaluator): column r = sum_l B_rl [u_l; b_l x u_l].
MatrixXd run_matrix(const CableRobot& robot, const Pose& pose) {
  const CableState st = cable_state(robot.cables(), pose);
  const MatrixXd A = st.structure;
  const MatrixXd B = robot.run_cables();
  return (A * B.transpose()).topRows(robot.dof());
}

// Brute force for redundancy r <= 2: T = T_p + N lambda with T_p the least-squares solution and
// N a kernel basis (SVD); the feasible set in lambda is a point, an interval or a polygon, and
// it is non-empty iff T_p (r = 0), the interval (r = 1) or one of the polygon's candidate
// vertices (pairs of bound lines, r = 2) meets every bound within `slack` [N] (slack > 0
// loosens, < 0 tightens). Bounds lo <= T <= hi, hi may be +inf.
bool brute_force_feasible(const MatrixXd& M, const VectorXd& w, double lo, double hi,
                          double slack) {
  const Eigen::JacobiSVD<MatrixXd> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const int n = static_cast<int>(M.cols());
  const int rank = static_cast<int>(svd.rank());
  const VectorXd tp = svd.solve(-w);
  if ((M * tp + w).norm() > 1e-8 * std::max(1.0, w.norm())) return false;
  const MatrixXd N = svd.matrixV().rightCols(n - rank);
  const int r = n - rank;
  // constraints a . lambda >= c: T_j >= lo and -T_j >= -hi
  std::vector<VectorXd> a;
  std::vector<double> c;
  for (int j = 0; j < n; ++j) {
    // no kernel (r = 0): empty rows, without indexing N's empty storage (UB on a null pointer)
    const VectorXd row = r > 0 ? VectorXd(N.row(j).transpose()) : VectorXd::Zero(0);
    a.push_back(row);
    c.push_back(lo - tp(j));
    if (std::isfinite(hi)) {
      a.push_back(-row);
      c.push_back(tp(j) - hi);
    }
  }
  const auto meets = [&](const VectorXd& lambda) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      // the candidate's own two lines hold to round-off only
      if (a[i].dot(lambda) < c[i] - slack - 1e-9 * (1.0 + std::abs(c[i]))) return false;
    }
    return true;
  };
  if (r == 0) return meets(VectorXd::Zero(0));
  if (r == 1) {
    double low = -kInf, high = kInf;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i](0) > 1e-12)
        low = std::max(low, (c[i] - slack) / a[i](0));
      else if (a[i](0) < -1e-12)
        high = std::min(high, (c[i] - slack) / a[i](0));
      else if (c[i] - slack > 0)
        return false;
    }
    return low <= high;
  }
  EXPECT_EQ(r, 2) << "brute force covers redundancy <= 2";
  // the set is pointed (N has full column rank): non-empty iff it has a vertex
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t k = i + 1; k < a.size(); ++k) {
      Eigen::Matrix2d P;
      P << a[i].transpose(), a[k].transpose();
      if (std::abs(P.determinant()) < 1e-12) continue;
      const VectorXd lambda = P.inverse() * Eigen::Vector2d(c[i] - slack, c[k] - slack);
      if (meets(lambda)) return true;
    }
  }
  return false;
}

// Index of grid point (x, y, z) of an M^3 grid, x fastest.
std::size_t cell(int M, int x, int y, int z) {
  const auto u = [](int i) { return static_cast<std::size_t>(i); };
  return (u(z) * u(M) + u(y)) * u(M) + u(x);
}

WrenchWorkspaceResult evaluate(const CableRobot& robot, WrenchWorkspaceOptions o) {
  return evaluate_wrench_workspace(robot, o);
}

// --- the point-mass criterion is check_workspace's ---

// With no wrench box and no upper bound, a seed model's wrench-feasible points are exactly
// check_workspace's (inside, below the anchors, nonsingular, taut with some pretension), away
// from the taut boundary (|margin| < 1e-6 N is round-off's).
TEST(WrenchWorkspace, PointMassMatchesCheckWorkspace) {
  for (const std::string& name : test::point_mass_builtin_names()) {
    const RobotModel model = io::load_model(name);
    const CableRobot robot = io::load_cable_robot(name);
    for (const double t_max : {kInf, 1e6}) {
      WrenchWorkspaceOptions o;
      o.resolution = 11;
      o.max_tension = t_max;
      const WrenchWorkspaceResult r = evaluate(robot, o);
      int compared = 0, in_both = 0;
      for (int iz = 0; iz < o.resolution; ++iz) {
        for (int iy = 0; iy < o.resolution; ++iy) {
          for (int ix = 0; ix < o.resolution; ++ix) {
            const Vec3 p = r.position(ix, iy, iz);
            const auto& pt = r.at(ix, iy, iz);
            const WorkspaceCheck check = check_workspace(model, p);
            if (check.nonsingular) {
              const double margin =
                  statics(model, p, Vec3::Zero(), MomentMapping::kExact).feasibility.margin;
              if (std::abs(margin) < 1e-6) continue;
            }
            ++compared;
            in_both += check.in_workspace() ? 1 : 0;
            EXPECT_EQ(pt.wrench_feasible, check.in_workspace())
                << name << " t_max " << t_max << " at " << p.transpose();
          }
        }
      }
      EXPECT_GT(compared, 1200) << name;
      EXPECT_GT(in_both, 0) << name;
    }
  }
}

// --- exactness against brute force ---

// Random points of ipanema1 (redundancy 2) under a wrench box (64 vertices) and of the routed
// seed models (redundancy 0 and 1): every verdict agrees with vertex enumeration wherever the
// enumeration is not within 1e-6 N of the boundary.
TEST(WrenchWorkspace, FeasibilityMatchesBruteForce) {
  std::mt19937 rng(20261220);
  for (const std::string name : {"ipanema1", "cogiro", "rscpr", "cpr-a", "rfcpr"}) {
    const CableRobot robot = io::load_cable_robot(name);
    WrenchWorkspaceOptions o;
    if (robot.is_rigid_body()) {
      o.wrench_half_widths << 15.0, 15.0, 25.0, 2.0, 2.0, 1.0;
    } else {
      o.wrench_half_widths << 30.0, 30.0, 20.0, 0.0, 0.0, 0.0;
    }
    const WrenchWorkspaceEvaluator ev(robot, o);
    const Box& box = robot.box();
    std::uniform_real_distribution<double> ux(0.0, box.d), uy(0.0, box.s), uz(-box.v, 0.0);
    int kinematic = 0, feasible = 0, decided = 0;
    for (int k = 0; k < 400; ++k) {
      const Vec3 p(ux(rng), uy(rng), uz(rng));
      const WrenchWorkspacePoint pt = ev.classify(p);
      if (!pt.kinematic) continue;
      ++kinematic;
      const Pose pose{p, ev.orientation()};
      const MatrixXd M = run_matrix(robot, pose);
      const VectorXd g = robot.gravity_wrench(pose).head(robot.dof());
      bool strict = true, loose = true;
      for (int v = 0; v < ev.num_vertices(); ++v) {
        const VectorXd w = g + ev.vertex_wrench(v).head(robot.dof());
        strict = strict && brute_force_feasible(M, w, ev.min_tension(), ev.max_tension(), -1e-6);
        loose = loose && brute_force_feasible(M, w, ev.min_tension(), ev.max_tension(), 1e-6);
      }
      if (strict == loose) {
        ++decided;
        EXPECT_EQ(pt.wrench_feasible, strict) << name << " at " << p.transpose();
      }
      feasible += pt.wrench_feasible ? 1 : 0;
      if (!pt.wrench_feasible) {
        EXPECT_TRUE(pt.binding == Binding::kMinTension || pt.binding == Binding::kMaxTension);
        EXPECT_GE(pt.index, 0);
        EXPECT_LT(pt.index, robot.num_runs());
        EXPECT_GE(pt.vertex, 0);
      }
    }
    EXPECT_GT(kinematic, 100) << name;
    EXPECT_GE(decided, kinematic - 4) << name;
    // the set is neither empty nor everything: the comparison tested both verdicts
    if (name != std::string("cogiro")) {
      EXPECT_GT(feasible, 0) << name;
      EXPECT_LT(feasible, kinematic) << name;
    }
  }
}

// Closure decided by the LP agrees with brute force on ipanema1 (redundancy 2: a positive kernel
// vector exists iff the pointed polygon N lambda >= 1 has a vertex); a suspended robot never has
// closure; without an upper bound every closure point is feasible under any wrench box.
TEST(WrenchWorkspace, ClosureMatchesBruteForceAndImpliesFeasibility) {
  const CableRobot robot = io::load_cable_robot("ipanema1");
  WrenchWorkspaceOptions o;
  o.resolution = 13;
  o.max_tension = 1e7;  // "large enough": far above what any closure point needs here
  o.wrench_half_widths << 50.0, 50.0, 50.0, 5.0, 5.0, 5.0;
  const WrenchWorkspaceResult r = evaluate(robot, o);
  EXPECT_GT(r.wrench_closure.points, 0u);
  int closure_checked = 0;
  for (int iz = 0; iz < o.resolution; ++iz) {
    for (int iy = 0; iy < o.resolution; ++iy) {
      for (int ix = 0; ix < o.resolution; ++ix) {
        const auto& pt = r.at(ix, iy, iz);
        if (pt.wrench_closure) {
          EXPECT_TRUE(pt.kinematic);
          EXPECT_TRUE(pt.wrench_feasible) << r.position(ix, iy, iz).transpose();
        }
        if (!pt.kinematic) continue;
        const Pose pose{r.position(ix, iy, iz), Quat::Identity()};
        const MatrixXd M = run_matrix(robot, pose);
        const VectorXd zero = VectorXd::Zero(6);
        const bool strict = brute_force_feasible(M, zero, 1.0, kInf, -1e-6);
        const bool loose = brute_force_feasible(M, zero, 1.0, kInf, 1e-6);
        if (strict == loose) {
          ++closure_checked;
          EXPECT_EQ(pt.wrench_closure, strict) << r.position(ix, iy, iz).transpose();
        }
      }
    }
  }
  EXPECT_GT(closure_checked, 500);

  WrenchWorkspaceOptions c;
  c.resolution = 9;
  EXPECT_EQ(evaluate(io::load_cable_robot("cogiro"), c).wrench_closure.points, 0u);
  // rscpr has as many runs as DOF: no kernel, no closure
  EXPECT_EQ(evaluate(io::load_cable_robot("rscpr"), c).wrench_closure.points, 0u);
}

// --- symmetry and determinism ---

// A model symmetric under x -> d - x and y -> s - y gives a set with the same symmetry (cell
// centres mirror onto cell centres).
TEST(WrenchWorkspace, SymmetricModelGivesSymmetricSet) {
  for (const bool rigid : {false, true}) {
    const CableRobot robot =
        rigid ? io::load_cable_robot("ipanema1") : io::parse_cable_robot(kSymmetricFour, "four");
    WrenchWorkspaceOptions o;
    o.resolution = 14;
    if (rigid) o.wrench_half_widths << 20.0, 20.0, 0.0, 0.0, 0.0, 0.0;
    const WrenchWorkspaceResult r = evaluate(robot, o);
    const int M = o.resolution;
    const auto at = [&](int x, int y, int z) { return r.at(x, y, z); };
    int mismatches = 0;
    for (int z = 0; z < M; ++z) {
      for (int y = 0; y < M; ++y) {
        for (int x = 0; x < M; ++x) {
          const auto& p = at(x, y, z);
          for (const auto& q : {at(M - 1 - x, y, z), at(x, M - 1 - y, z)}) {
            mismatches += p.kinematic != q.kinematic || p.wrench_feasible != q.wrench_feasible ||
                          p.wrench_closure != q.wrench_closure;
          }
        }
      }
    }
    EXPECT_EQ(mismatches, 0) << robot.name();
    EXPECT_GT(r.wrench_feasible.points, 0u) << robot.name();
    EXPECT_LT(r.wrench_feasible.points, r.points.size()) << robot.name();
    // the inscribed box of a symmetric set can be chosen symmetric; its size is what is unique
    EXPECT_TRUE(r.inscribed.found);
  }
}

// The points and every figure are bit-identical on 1 and 2 threads.
TEST(WrenchWorkspace, IdenticalForAnyThreadCount) {
  for (const std::string name : {"ipanema1", "cpr-a"}) {
    const CableRobot robot = io::load_cable_robot(name);
    WrenchWorkspaceOptions o;
    o.resolution = 15;
    if (robot.is_rigid_body()) o.wrench_half_widths << 10.0, 0.0, 10.0, 0.0, 1.0, 0.0;
    o.threads = 1;
    const WrenchWorkspaceResult one = evaluate(robot, o);
    o.threads = 2;
    const WrenchWorkspaceResult two = evaluate(robot, o);
    EXPECT_EQ(one.threads, 1);
    EXPECT_EQ(two.threads, 2);
    ASSERT_EQ(one.points.size(), two.points.size());
    EXPECT_EQ(std::memcmp(one.points.data(), two.points.data(),
                          one.points.size() * sizeof(WrenchWorkspacePoint)),
              0)
        << name;
    EXPECT_EQ(one.wrench_feasible.points, two.wrench_feasible.points);
    EXPECT_EQ(one.wrench_closure.points, two.wrench_closure.points);
    EXPECT_EQ(one.inscribed.first, two.inscribed.first);
    EXPECT_EQ(one.inscribed.count, two.inscribed.count);
  }
}

// --- figures of the built-in models ---

// The fractions of the built-in 6-DOF models (printed for docs/workspace.md): ipanema1 at its
// reference orientation holds gravity in part of its frame only, and cogiro (suspended) has no
// closure.
TEST(WrenchWorkspace, BuiltinRigidBodyFractions) {
  for (const std::string name : {"ipanema1", "cogiro"}) {
    const CableRobot robot = io::load_cable_robot(name);
    WrenchWorkspaceOptions o;
    o.resolution = 21;
    const WrenchWorkspaceResult r = evaluate(robot, o);
    std::printf("%s: kinematic %.4f, wrench-feasible %.4f, closure %.4f of %zu points\n",
                name.c_str(), r.kinematic.fraction, r.wrench_feasible.fraction,
                r.wrench_closure.fraction, r.points.size());
    ::testing::Test::RecordProperty(name + "_wrench_feasible_fraction",
                                    std::to_string(r.wrench_feasible.fraction));
    EXPECT_GT(r.wrench_feasible.fraction, 0.05) << name;
    EXPECT_LT(r.wrench_feasible.fraction, 1.0) << name;
    EXPECT_LE(r.wrench_feasible.points, r.kinematic.points);
    EXPECT_NEAR(r.wrench_feasible.volume_m3,
                r.wrench_feasible.fraction * robot.box().d * robot.box().s * robot.box().v, 1e-9);
    ASSERT_TRUE(r.inscribed.found);
    EXPECT_LE(r.inscribed.volume_m3, r.wrench_feasible.volume_m3 + 1e-12);
    // the reference pose is inside the frame and held there, so the set is around it
    const WrenchWorkspaceEvaluator ev(robot, o);
    EXPECT_TRUE(ev.classify(robot.reference_pose().position).wrench_feasible) << name;
  }
}

// A wrench box only removes points, and a wider box removes more.
TEST(WrenchWorkspace, WrenchBoxShrinksTheSet) {
  const CableRobot robot = io::load_cable_robot("ipanema1");
  std::size_t previous = std::numeric_limits<std::size_t>::max();
  for (const double h : {0.0, 20.0, 60.0}) {
    WrenchWorkspaceOptions o;
    o.resolution = 11;
    o.wrench_half_widths << h, h, h, 0.1 * h, 0.1 * h, 0.1 * h;
    const WrenchWorkspaceResult r = evaluate(robot, o);
    EXPECT_EQ(r.wrench_vertices, h > 0 ? 64 : 1);
    EXPECT_LE(r.wrench_feasible.points, previous);
    previous = r.wrench_feasible.points;
  }
}

// --- parts ---

TEST(WrenchWorkspace, InscribedBoxMatchesBruteForce) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const int M = 2 + trial % 5;
    std::bernoulli_distribution on(trial % 2 == 0 ? 0.85 : 0.6);
    std::vector<bool> mask(cell(M, M - 1, M - 1, M - 1) + 1);
    for (auto&& c : mask) c = on(rng);
    const auto at = [&](int x, int y, int z) { return mask[cell(M, x, y, z)]; };
    long best = 0;
    for (int x0 = 0; x0 < M; ++x0)
      for (int x1 = x0; x1 < M; ++x1)
        for (int y0 = 0; y0 < M; ++y0)
          for (int y1 = y0; y1 < M; ++y1)
            for (int z0 = 0; z0 < M; ++z0)
              for (int z1 = z0; z1 < M; ++z1) {
                bool all = true;
                for (int z = z0; z <= z1 && all; ++z)
                  for (int y = y0; y <= y1 && all; ++y)
                    for (int x = x0; x <= x1 && all; ++x) all = at(x, y, z);
                if (all) {
                  best = std::max(best,
                                  static_cast<long>(x1 - x0 + 1) * (y1 - y0 + 1) * (z1 - z0 + 1));
                }
              }
    const InscribedBox b = largest_inscribed_box(mask, M);
    EXPECT_EQ(b.found, best > 0);
    EXPECT_EQ(static_cast<long>(b.count[0]) * b.count[1] * b.count[2], best) << "trial " << trial;
    for (int z = b.first[2]; z < b.first[2] + b.count[2]; ++z)
      for (int y = b.first[1]; y < b.first[1] + b.count[1]; ++y)
        for (int x = b.first[0]; x < b.first[0] + b.count[0]; ++x) EXPECT_TRUE(at(x, y, z));
  }
}

TEST(WrenchWorkspace, NonnegativeSolution) {
  StructureMatrix M = StructureMatrix::Zero(6, 3);
  M.topRows(3) = Mat3::Identity();
  Vec6 b = Vec6::Zero();
  b.head(3) << 1.0, 2.0, 0.0;
  EXPECT_TRUE(nonnegative_solution_exists(M, b, 3));
  b(1) = -1e-3;
  EXPECT_FALSE(nonnegative_solution_exists(M, b, 3));
  // two opposite columns: any b on their line
  StructureMatrix L = StructureMatrix::Zero(6, 2);
  L(0, 0) = 1.0;
  L(0, 1) = -2.0;
  Vec6 c = Vec6::Zero();
  c(0) = -5.0;
  EXPECT_TRUE(nonnegative_solution_exists(L, c, 1 + 2));  // rows 1, 2 are 0 = 0
  c(1) = 1.0;
  EXPECT_FALSE(nonnegative_solution_exists(L, c, 3));
}

// The condition number (Gram eigenvalues below 1e4, the SVD above) agrees with a dense SVD over
// eight decades, for 3 and 6 rows; a rank-deficient matrix is +inf or beyond any bound.
TEST(WrenchWorkspace, ConditionNumberMatchesSvd) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (const std::string name : {"rscpr", "ipanema1"}) {
    const CableRobot robot = io::load_cable_robot(name);
    const WrenchWorkspaceEvaluator ev(robot, WrenchWorkspaceOptions{});
    const int dof = robot.dof();
    for (const double target : {1.0, 30.0, 1e3, 2e4, 1e6, 1e9}) {
      for (int trial = 0; trial < 5; ++trial) {
        // U diag(s) V^T with singular values spread from 1 to 1/target
        const int n = dof + 2;
        const MatrixXd U =
            MatrixXd::NullaryExpr(dof, dof, [&] { return g(rng); }).householderQr().householderQ();
        const MatrixXd V =
            MatrixXd::NullaryExpr(n, n, [&] { return g(rng); }).householderQr().householderQ();
        VectorXd sv = VectorXd::LinSpaced(dof, 0.0, 1.0);
        for (int i = 0; i < dof; ++i) sv(i) = std::pow(target, -sv(i));
        const MatrixXd A = U * sv.asDiagonal() * V.leftCols(dof).transpose();
        StructureMatrix M = StructureMatrix::Zero(6, n);
        M.topRows(dof) = A;
        const double expected = Eigen::JacobiSVD<MatrixXd>(A).singularValues()(0) /
                                Eigen::JacobiSVD<MatrixXd>(A).singularValues()(dof - 1);
        EXPECT_NEAR(ev.condition_number(M) / expected, 1.0, 1e-6) << name << " " << target;
      }
    }
    StructureMatrix flat = StructureMatrix::Zero(6, dof + 1);
    flat.topRows(dof - 1).setOnes();
    EXPECT_GT(ev.condition_number(flat), 1e12) << name;
  }
}

TEST(WrenchWorkspace, BindingTexts) {
  const CableRobot robot = io::load_cable_robot("ipanema1");
  Vec6 h = Vec6::Zero();
  h(0) = 5.0;
  h(5) = 1.0;
  WrenchWorkspacePoint p;
  EXPECT_EQ(binding_text(robot, p, h), "none");
  p.binding = Binding::kMaxTension;
  p.index = 2;
  p.vertex = 1 << 5;
  EXPECT_EQ(binding_text(robot, p, h), "t_max:r3@-fx+mz");
  p.binding = Binding::kOutsideBox;
  EXPECT_EQ(binding_text(robot, p, h), "outside_box:c3");
  // a corner cell of ipanema1 puts the platform's corner outside the frame
  WrenchWorkspaceOptions o;
  o.resolution = 41;
  const WrenchWorkspaceEvaluator ev(robot, o);
  EXPECT_EQ(ev.classify(Vec3(0.01, 0.01, -0.01)).binding, Binding::kOutsideBox);
  // a point mass at the anchor plane
  const CableRobot four = io::parse_cable_robot(kSymmetricFour, "four");
  const WrenchWorkspaceEvaluator ev4(four, WrenchWorkspaceOptions{});
  EXPECT_EQ(ev4.classify(Vec3(1.0, 1.0, 0.0)).binding, Binding::kAboveAnchors);
  // near the bottom corner the far cables cannot hold it above t_min... or the near one
  // exceeds t_max: either way a run and a bound are named
  const WrenchWorkspacePoint low = ev4.classify(Vec3(0.02, 0.02, -1.45));
  EXPECT_TRUE(low.kinematic);
  EXPECT_FALSE(low.wrench_feasible);
  EXPECT_TRUE(low.binding == Binding::kMinTension || low.binding == Binding::kMaxTension);
  EXPECT_GE(low.index, 0);
}

TEST(WrenchWorkspace, BadOptions) {
  const CableRobot rigid = io::load_cable_robot("ipanema1");
  const CableRobot point = io::load_cable_robot("rscpr");
  const auto refused = [](const CableRobot& robot, WrenchWorkspaceOptions o) {
    EXPECT_THROW((void)WrenchWorkspaceEvaluator(robot, o), InvalidArgument);
  };
  WrenchWorkspaceOptions o;
  o.resolution = 1;
  refused(rigid, o);
  o.resolution = kMaxWorkspaceResolution + 1;
  refused(rigid, o);
  o = {};
  o.wrench_half_widths(2) = -1.0;
  refused(rigid, o);
  o.wrench_half_widths(2) = std::nan("");
  refused(rigid, o);
  o = {};
  o.wrench_half_widths(4) = 1.0;  // a moment on a point mass
  refused(point, o);
  o = {};
  o.orientation = Vec3::Zero();  // no orientation for a point mass
  refused(point, o);
  o.orientation = Vec3(kInf, 0.0, 0.0);
  refused(rigid, o);
  o = {};
  o.min_tension = 10.0;
  o.max_tension = 5.0;
  refused(rigid, o);
  o = {};
  o.max_condition = 0.5;
  refused(rigid, o);
  o = {};
  o.threads = -1;
  refused(rigid, o);
}

}  // namespace
}  // namespace cdpr
