// Forward kinematics of the general cable robot (issue 11): FK(IK(pose)) = pose for a fully
// constrained 8-cable robot, inconsistent lengths, the static equilibrium of a suspended rigid
// body with an off-centre centre of mass and of a point mass on 1 and 3 cables, slack cables,
// and bad input.
#include "cdpr/kinematics/pose_solver.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cdpr/error.hpp"
#include "test_support/general_robots.hpp"
#include "test_support/poses.hpp"

namespace cdpr {
namespace {

constexpr double kPoseTol = 1e-9;  // [m], [rad]

TEST(PoseSolver, ForwardOfInverseIsIdentityForEightCables) {
  std::mt19937 rng(test::test_seed() + 20);
  const CableSet cables = test::ipanema_like();
  int max_iterations = 0;
  double sum_iterations = 0.0;
  double worst = 0.0;
  constexpr int kCases = 500;
  for (int i = 0; i < kCases; ++i) {
    const Pose pose = test::random_pose(rng, Vec3::Zero(), 0.6, 0.4);
    const CableVector L = cable_lengths(cables, pose);
    // a guess up to 0.2 m and 0.3 rad away
    const Vec6 offset = test::random_twist(rng, 0.2 / std::sqrt(3.0), 0.3 / std::sqrt(3.0));
    const Pose guess = integrate(pose, offset, 1.0);
    const PoseSolveResult r = pose_from_lengths(cables, L, guess, Vec6::Zero());
    ASSERT_EQ(r.status, PoseSolveStatus::kConverged) << "case " << i << ": " << to_string(r.status);
    ASSERT_LE(r.residual, 1e-12);
    const double err =
        std::max((r.pose.position - pose.position).norm(), test::angle_between(r.pose, pose));
    worst = std::max(worst, err);
    ASSERT_LE(err, kPoseTol) << "case " << i;
    ASSERT_EQ(r.tensions.size(), 0);
    max_iterations = std::max(max_iterations, r.iterations);
    sum_iterations += r.iterations;
  }
  std::printf(
      "8-cable FK from guesses <= 0.2 m / 0.3 rad away: max pose error %.2e, "
      "iterations mean %.1f, max %d\n",
      worst, sum_iterations / kCases, max_iterations);
  EXPECT_LE(max_iterations, 12);  // quadratic convergence from such guesses
}

TEST(PoseSolver, InconsistentLengthsStall) {
  const CableSet cables = test::ipanema_like();
  CableVector L = cable_lengths(cables, Pose{});
  L(3) += 0.05;  // no pose has these 8 lengths
  const PoseSolveResult r = pose_from_lengths(cables, L, Pose{}, Vec6::Zero());
  EXPECT_EQ(r.status, PoseSolveStatus::kStalled);
  EXPECT_GT(r.residual, 1e-3);
  EXPECT_STREQ(to_string(r.status), "stalled");
}

TEST(PoseSolver, IterationBudgetIsReported) {
  const CableSet cables = test::ipanema_like();
  const Pose pose = pose_from_xyz_rpy((Vec6() << 0.2, 0.1, -0.1, 0.1, 0.2, -0.1).finished());
  PoseSolveOptions options;
  options.max_iterations = 1;
  const PoseSolveResult r =
      pose_from_lengths(cables, cable_lengths(cables, pose), Pose{}, Vec6::Zero(), options);
  EXPECT_EQ(r.status, PoseSolveStatus::kMaxIterations);
  EXPECT_EQ(r.iterations, 1);
}

// A 20 kg body on four cables from the top corners, its centre of mass c below A and off in x.
struct Hanging {
  CableSet cables = test::suspended_four();
  Pose reference{Vec3(0.0, 0.0, 0.5), Quat::Identity()};
  CableVector lengths = cable_lengths(cables, reference);
  PoseSolveOptions options;
  explicit Hanging(const Vec3& com) {
    options.weight.force = Vec3(0.0, 0.0, -20.0 * 9.81);
    options.weight.com_offset = com;
  }
  [[nodiscard]] PoseSolveResult solve() const {
    return pose_from_lengths(cables, lengths, reference, Vec6::Zero(), options);
  }
};

// The balance recomputed here from the definitions: sum_j t_j u_j + f_g = 0 and
// sum_j (R b_j) x t_j u_j + (R c) x f_g = 0.
void expect_equilibrium(const CableSet& cables, const CableVector& L, const PoseSolveResult& r,
                        const CarrierWeight& weight) {
  const Mat3 R = r.pose.rotation();
  Vec3 force = weight.force;
  Vec3 moment = (R * weight.com_offset).cross(weight.force);
  for (int j = 0; j < cables.size(); ++j) {
    const Vec3 rj = R * cables.attachments.col(j);
    const Vec3 d = cables.anchors.col(j) - r.pose.position - rj;
    EXPECT_NEAR(d.norm(), L(j), 1e-12);
    force += r.tensions(j) * d.normalized();
    moment += rj.cross(r.tensions(j) * d.normalized());
  }
  EXPECT_LT(force.norm(), 1e-9);
  EXPECT_LT(moment.norm(), 1e-9);
}

TEST(PoseSolver, SuspendedBodyTiltsTowardsItsCentreOfMass) {
  const Hanging symmetric(Vec3(0.0, 0.0, -0.2));
  const PoseSolveResult r0 = symmetric.solve();
  ASSERT_EQ(r0.status, PoseSolveStatus::kConverged);
  // symmetric load: the reference pose is the equilibrium
  EXPECT_LE((r0.pose.position - symmetric.reference.position).norm(), 1e-9);
  EXPECT_LE(test::angle_between(r0.pose, symmetric.reference), 1e-9);

  const Hanging heavy_x(Vec3(0.05, 0.0, -0.2));
  const PoseSolveResult r = heavy_x.solve();
  ASSERT_EQ(r.status, PoseSolveStatus::kConverged) << to_string(r.status);
  EXPECT_LE(r.iterations, 6);  // Newton with the analytic Jacobian: quadratic
  EXPECT_GT(r.tensions.minCoeff(), 0.0);
  EXPECT_LT(r.wrench_residual, 1e-9);
  expect_equilibrium(heavy_x.cables, heavy_x.lengths, r, heavy_x.options.weight);
  // the +x side goes down: R = Ry(beta) maps the carrier's x axis to (cos b, 0, -sin b), b > 0
  const Vec6 rpy = xyz_rpy_from_pose(r.pose);
  std::printf(
      "hanging body, c = (0.05, 0, -0.2) m: rpy %.4f %.4f %.4f rad after %d iterations, "
      "tensions %.2f %.2f %.2f %.2f N\n",
      rpy(3), rpy(4), rpy(5), r.iterations, r.tensions(0), r.tensions(1), r.tensions(2),
      r.tensions(3));
  EXPECT_GT(rpy(4), 0.01);
  EXPECT_NEAR(rpy(3), 0.0, 1e-9);  // no roll or yaw: the load is symmetric in y
  EXPECT_NEAR(rpy(5), 0.0, 1e-9);
  EXPECT_LT((r.pose.rotation() * heavy_x.options.weight.com_offset).x(), 0.05);
  // a stable equilibrium: the centre of mass lies lower than in the untilted pose with the same
  // lengths (the reference)
  const auto com_height = [&](const Pose& p) {
    return (p.position + p.rotation() * heavy_x.options.weight.com_offset).z();
  };
  EXPECT_LT(com_height(r.pose), com_height(heavy_x.reference) - 1e-4);
  // the heavier side's cables carry more
  EXPECT_GT(r.tensions(0) + r.tensions(1), r.tensions(2) + r.tensions(3));
  // mirrored centre of mass, mirrored tilt
  const Hanging heavy_minus_x(Vec3(-0.05, 0.0, -0.2));
  const PoseSolveResult rm = heavy_minus_x.solve();
  ASSERT_EQ(rm.status, PoseSolveStatus::kConverged);
  EXPECT_NEAR(xyz_rpy_from_pose(rm.pose)(4), -rpy(4), 1e-9);
  // a constant wrench without the weight moment would not tilt it: the moment must follow R
  PoseSolveOptions constant = heavy_x.options;
  constant.weight = {};
  Vec6 w0 = Vec6::Zero();
  w0.head<3>() = heavy_x.options.weight.force;
  w0.tail<3>() = heavy_x.options.weight.com_offset.cross(heavy_x.options.weight.force);
  const PoseSolveResult rc =
      pose_from_lengths(heavy_x.cables, heavy_x.lengths, heavy_x.reference, w0, constant);
  ASSERT_EQ(rc.status, PoseSolveStatus::kConverged);
  EXPECT_GT(std::abs(xyz_rpy_from_pose(rc.pose)(4) - rpy(4)), 1e-3);
}

TEST(PoseSolver, PointMassOnThreeCables) {
  const CableSet cables = test::point_mass_three();
  const Vec6 weight = (Vec6() << 0, 0, -5 * 9.81, 0, 0, 0).finished();
  const Pose target{Vec3(1.4, 0.9, 0.5), Quat::Identity()};
  const CableVector L = cable_lengths(cables, target);
  Pose guess = target;
  guess.position += Vec3(0.15, -0.1, 0.1);
  guess.orientation = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  const PoseSolveResult r = pose_from_lengths(cables, L, guess, weight);
  ASSERT_EQ(r.status, PoseSolveStatus::kConverged) << to_string(r.status);
  EXPECT_LE((r.pose.position - target.position).norm(), kPoseTol);
  // the orientation of a point mass is irrelevant: kept
  EXPECT_LE(test::angle_between(r.pose, guess), 1e-15);
  ASSERT_EQ(r.tensions.size(), 3);
  EXPECT_GT(r.tensions.minCoeff(), 0.0);
  Vec3 force = weight.head<3>();
  for (int j = 0; j < 3; ++j) {
    force += r.tensions(j) * (cables.anchors.col(j) - r.pose.position).normalized();
  }
  EXPECT_LT(force.norm(), 1e-9);
  std::printf("point mass on 3 cables: %d iterations, tensions %.3f %.3f %.3f N\n", r.iterations,
              r.tensions(0), r.tensions(1), r.tensions(2));

  // outside the anchors' triangle the lengths still fit, but the mass would need a push
  const Pose outside{Vec3(3.5, -0.5, 0.5), Quat::Identity()};
  const PoseSolveResult slack =
      pose_from_lengths(cables, cable_lengths(cables, outside), outside, weight);
  EXPECT_EQ(slack.status, PoseSolveStatus::kSlackCable);
  EXPECT_LT(slack.tensions.minCoeff(), 0.0);
  EXPECT_LE((slack.pose.position - outside.position).norm(), kPoseTol);
}

TEST(PoseSolver, PendulumHangsBelowItsAnchorAndNotAbove) {
  CableSet cables;
  cables.anchors = Vec3(1.0, 2.0, 3.0);
  cables.attachments = Vec3::Zero();
  CableVector L(1);
  L << 1.5;
  const Vec6 weight = (Vec6() << 0, 0, -9.81, 0, 0, 0).finished();
  const PoseSolveResult below =
      pose_from_lengths(cables, L, Pose{Vec3(1.4, 2.3, 1.0), Quat::Identity()}, weight);
  ASSERT_EQ(below.status, PoseSolveStatus::kConverged);
  EXPECT_LE((below.pose.position - Vec3(1.0, 2.0, 1.5)).norm(), kPoseTol);
  EXPECT_NEAR(below.tensions(0), 9.81, 1e-9);
  // the inverted pendulum is an equilibrium too, with a strut instead of a cable
  const PoseSolveResult above =
      pose_from_lengths(cables, L, Pose{Vec3(1.2, 2.1, 4.0), Quat::Identity()}, weight);
  EXPECT_EQ(above.status, PoseSolveStatus::kSlackCable);
  EXPECT_LE((above.pose.position - Vec3(1.0, 2.0, 4.5)).norm(), kPoseTol);
  EXPECT_NEAR(above.tensions(0), -9.81, 1e-9);
}

TEST(PoseSolver, BadInputIsInvalidArgument) {
  const CableSet cables = test::ipanema_like();
  const CableVector L = cable_lengths(cables, Pose{});
  using ::testing::HasSubstr;
  const auto message = [&](const CableVector& lengths, const Pose& guess,
                           const PoseSolveOptions& options) -> std::string {
    try {
      (void)pose_from_lengths(cables, lengths, guess, Vec6::Zero(), options);
    } catch (const InvalidArgument& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_THAT(message(L.head(7), Pose{}, {}), HasSubstr("7 lengths for 8 cables"));
  CableVector negative = L;
  negative(2) = -1.0;
  EXPECT_THAT(message(negative, Pose{}, {}), HasSubstr("length of cable 2 must be finite and > 0"));
  CableVector nan_length = L;
  nan_length(0) = std::nan("");
  EXPECT_THAT(message(nan_length, Pose{}, {}), HasSubstr("length of cable 0"));
  Pose nan_guess;
  nan_guess.orientation.w() = std::nan("");
  EXPECT_THAT(message(L, nan_guess, {}), HasSubstr("guess: the pose is not finite"));
  Pose on_anchor;
  on_anchor.position = cables.anchors.col(5) - cables.attachments.col(5);
  EXPECT_THAT(message(L, on_anchor, {}), HasSubstr("cable 5 has zero length"));
  PoseSolveOptions bad;
  bad.tolerance = 0.0;
  EXPECT_THAT(message(L, Pose{}, bad), HasSubstr("tolerance"));
  EXPECT_THROW((void)pose_from_lengths(cables, L, Pose{},
                                       Vec6::Constant(std::numeric_limits<double>::infinity())),
               InvalidArgument);
}

}  // namespace
}  // namespace cdpr
