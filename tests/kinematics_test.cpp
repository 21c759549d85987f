// Kinematics invariants on every built-in model: finite-difference Jacobians, FK(IK(p)) = p,
// J' p' by differences, run-length compatibility, and the seed's printed RFCPR row.
#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "cdpr/cdpr.hpp"
#include "cdpr/io/model_io.hpp"
#include "test_support/builtin_models.hpp"
#include "test_support/param_names.hpp"
#include "test_support/poses.hpp"

namespace cdpr {
namespace {

// Central differences of theta(p) with h = 1e-6 m: truncation ~ h^2 |theta'''| ~ 1e-11 and
// round-off ~ eps |theta| / h ~ 1e-9 against |J| ~ 10 rad/m, so 1e-6 relative has margin.
constexpr double kFdStep = 1e-6;
constexpr double kJacobianRelTol = 1e-6;
constexpr double kFkPositionTol = 1e-9;  // [m]

class BuiltinModel : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    model_.emplace(io::load_model(GetParam()));
    poses_ = test::workspace_poses(*model_, test::test_pose_count(), test::test_seed());
    ASSERT_EQ(static_cast<int>(poses_.size()), test::test_pose_count())
        << "workspace too small to sample (seed " << test::test_seed() << ")";
  }
  const RobotModel& model() const { return *model_; }
  std::optional<RobotModel> model_;
  std::vector<Vec3> poses_;
};

TEST_P(BuiltinModel, AnglesAreZeroAtReference) {
  EXPECT_LT(winch_angles(model(), model().reference_position()).norm(), 1e-14);
}

TEST_P(BuiltinModel, JacobianMatchesCentralDifferences) {
  for (const Vec3& p : poses_) {
    const Mat3 J = jacobian(model(), p);
    Mat3 J_fd;
    for (int c = 0; c < 3; ++c) {
      const Vec3 h = Vec3::Unit(c) * kFdStep;
      J_fd.col(c) = (winch_angles(model(), p + h) - winch_angles(model(), p - h)) / (2 * kFdStep);
    }
    ASSERT_LE(test::max_abs(J - J_fd), kJacobianRelTol * test::max_abs(J))
        << "p = " << p.transpose() << "\nJ =\n"
        << J << "\nJ_fd =\n"
        << J_fd;
  }
}

TEST_P(BuiltinModel, InverseKinematicsAgreesWithParts) {
  for (const Vec3& p : poses_) {
    const InverseKinematicsResult ik = inverse_kinematics(model(), p);
    // same sums in a different order: equal to round-off
    ASSERT_LE((ik.winch_angles - winch_angles(model(), p)).norm(),
              1e-13 * ik.winch_angles.norm() + 1e-14);
    ASSERT_LE(test::max_abs(ik.jacobian - jacobian(model(), p)),
              1e-14 * test::max_abs(ik.jacobian));
  }
}

TEST_P(BuiltinModel, ForwardOfInverseIsIdentityColdAndWarm) {
  for (const Vec3& p : poses_) {
    const Vec3 theta = winch_angles(model(), p);
    const FkResult cold = forward_kinematics(model(), theta);
    ASSERT_EQ(cold.status, FkStatus::kConverged) << "p = " << p.transpose();
    ASSERT_LE((cold.position - p).norm(), kFkPositionTol) << "p = " << p.transpose();
    const FkResult warm = forward_kinematics(model(), theta, p + Vec3(1e-3, -1e-3, 1e-3));
    ASSERT_EQ(warm.status, FkStatus::kConverged);
    ASSERT_LE((warm.position - p).norm(), kFkPositionTol);
    // quadratic convergence: a few steps (more only next to the anchor plane, where the
    // start is moved below it)
    ASSERT_LE(warm.iterations, 6);
  }
}

TEST_P(BuiltinModel, JacobianDotTimesVelocityMatchesDifferences) {
  std::mt19937 rng(test::test_seed() + 1);
  std::normal_distribution<double> normal;
  for (const Vec3& p : poses_) {
    const Vec3 v(normal(rng), normal(rng), normal(rng));
    // d/dt J(p + v t) v at t = 0
    const Vec3 fd = (jacobian(model(), p + kFdStep * v) - jacobian(model(), p - kFdStep * v)) * v /
                    (2 * kFdStep);
    const Vec3 analytic = jacobian_dot_times_velocity(model(), p, v);
    ASSERT_LE((analytic - fd).norm(), kJacobianRelTol * std::max(1.0, analytic.norm()))
        << "p = " << p.transpose() << " v = " << v.transpose();
  }
}

// Every rope run's length change equals what its winches pay out: sum_i S_ri u_i(theta_i), with
// u = R theta for a constant drum and u = -G(-theta), the drum's physical wound length, otherwise.
TEST_P(BuiltinModel, RunLengthsMatchWinchPayOut) {
  const auto& spec = model().spec();
  const SegmentVector l_ref = segment_lengths(model(), model().reference_position());
  for (const Vec3& p : poses_) {
    const SegmentVector l = segment_lengths(model(), p);
    const Vec3 theta = winch_angles(model(), p);
    for (std::size_t r = 0; r < spec.runs.size(); ++r) {
      double change = 0.0;
      for (int s : spec.runs[r].segments) change += l(s) - l_ref(s);
      double paid_out = 0.0;
      for (std::size_t i = 0; i < spec.winches.size(); ++i) {
        for (const auto& drive : spec.winches[i].runs) {
          if (drive.run == static_cast<int>(r)) {
            const int w = static_cast<int>(i);
            const CwuKinematics* drum = model().winding(w).drum_kinematics();
            paid_out += drive.sign *
                        (drum ? -drum->load_rise(-theta(w)) : spec.winches[i].radius * theta(w));
          }
        }
      }
      ASSERT_NEAR(change, paid_out, 1e-12) << "run " << spec.runs[r].name;
    }
  }
}

// The x/y pairings keep det J of one sign over the workspace (models.md sec. 2).
TEST_P(BuiltinModel, JacobianDeterminantKeepsItsSign) {
  const double sign_ref =
      std::copysign(1.0, jacobian(model(), model().reference_position()).determinant());
  for (const Vec3& p : poses_) {
    ASSERT_GT(sign_ref * jacobian(model(), p).determinant(), 0.0) << "p = " << p.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(AllBuiltins, BuiltinModel,
                         ::testing::ValuesIn(test::point_mass_builtin_names()),
                         test::model_param_name);

// The seed prints row 1 of the RFCPR Jacobian: J11 = x/(R1 k) + x/(R1 n),
// J12 = y/(R1 k) - (s-y)/(R1 n), J13 = z/(R1 k) + z/(R1 n).
TEST(Rfcpr, FirstRowEqualsSeedFormula) {
  const RobotModel model = io::load_model("rfcpr");
  const double R1 = model.radii()(0);
  const double s = model.box().s;
  for (const Vec3& p : test::workspace_poses(model, 200, test::test_seed())) {
    const SegmentVector l = segment_lengths(model, p);  // order k, h, m, n
    const double k = l(0), n = l(3);
    const Mat3 J = jacobian(model, p);
    EXPECT_NEAR(J(0, 0), p.x() / (R1 * k) + p.x() / (R1 * n), 1e-12);
    EXPECT_NEAR(J(0, 1), p.y() / (R1 * k) - (s - p.y()) / (R1 * n), 1e-12);
    EXPECT_NEAR(J(0, 2), p.z() / (R1 * k) + p.z() / (R1 * n), 1e-12);
  }
}

// models.md sec. 2 numeric test vector: d = 2.6, s = 2.0, R = 0.1 m, p = (1.6, 1.3, -0.5).
TEST(Rfcpr, ReproducesModelsMdTestVector) {
  const RobotModel model = io::load_model("rfcpr");
  ASSERT_EQ(model.radii(), Vec3::Constant(0.1));
  const Vec3 p(1.6, 1.3, -0.5);
  const SegmentVector l = segment_lengths(model, p);
  const double lengths[4] = {2.1213, 1.7146, 1.3191, 1.8166};
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(l(j), lengths[j], 5e-5);
  Mat3 expected;
  expected << 16.350, 2.275, -5.109, 1.710, 13.710, -5.273, -7.581, -5.307, -3.791;
  // printed to 3 decimals, so allow the rounding of both
  EXPECT_LE(test::max_abs(jacobian(model, p) - expected), 6e-4) << jacobian(model, p);
}

TEST(ForwardKinematics, RefusesAnglesNoPositionSatisfies) {
  const RobotModel model = io::load_model("cpr-a");
  // Winding 50 rad on every drum would need ropes 5 m shorter than the frame allows.
  const FkResult fk = forward_kinematics(model, Vec3(-50.0, -50.0, -50.0));
  EXPECT_NE(fk.status, FkStatus::kConverged);
  EXPECT_NE(fk.status, FkStatus::kOutsideBox);
  EXPECT_GT(fk.residual, 1e-3);
  EXPECT_LT(fk.position.z(), model.anchor_plane_z()) << "the solve must stay below the anchors";
}

TEST(ForwardKinematics, NonFiniteAnglesAreNotConverged) {
  const RobotModel model = io::load_model("rscpr");
  const FkResult fk = forward_kinematics(model, Vec3(std::nan(""), 0.0, 0.0));
  EXPECT_EQ(fk.status, FkStatus::kUnreachable);
  EXPECT_EQ(fk.iterations, 0);
}

TEST(ForwardKinematics, ReportsPositionOutsideTheBox) {
  const RobotModel model = io::load_model("rscpr");
  const Vec3 outside(1.3, 1.0, -2.5);  // below the 1.5 m box
  const FkResult fk = forward_kinematics(model, winch_angles(model, outside));
  EXPECT_EQ(fk.status, FkStatus::kOutsideBox);
  EXPECT_LE((fk.position - outside).norm(), kFkPositionTol);
}

TEST(Workspace, RejectsOutsideBoxAndAboveAnchors) {
  const RobotModel model = io::load_model("cpr-a");
  EXPECT_TRUE(check_workspace(model, Vec3(1.3, 1.0, -0.5)).in_workspace());
  EXPECT_FALSE(check_workspace(model, Vec3(3.0, 1.0, -0.5)).inside_box);
  EXPECT_FALSE(check_workspace(model, Vec3(1.3, 1.0, 0.0)).below_anchors);
  EXPECT_FALSE(check_workspace(model, Vec3(1.3, 1.0, 0.2)).in_workspace());
}

}  // namespace
}  // namespace cdpr
