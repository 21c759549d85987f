// The closed loop held at a reference: the equilibrium start (no droop transient at t0), the
// old rest start, and the linearised modes (a decoupled analytic case, a central-difference
// check of the Jacobian, the built-in scenarios).
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "cdpr/cdpr.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/scenario.hpp"

namespace cdpr {
namespace {

// The equilibrium solve stops at |p''| <= 1e-12 m/s^2; the test allows 1e-9 (the brief's bound).
constexpr double kAccelerationTol = 1e-9;
// A carrier held 50 ms from rest at equilibrium moves by ~1/2 |p''| t^2 + rounding: < 1e-12 m.
constexpr double kHoldTol = 1e-9;

// The scenario with its reference standing still at the trajectory's start for `duration`.
io::Scenario held_scenario(const std::string& name, double duration) {
  io::Scenario s = io::load_scenario(name);
  const Vec3 p = s.trajectory.start_position();
  s.trajectory = Trajectory::sampled({0.0, 1.0}, {p, p});
  s.disturbance = Disturbance{};
  s.settings.duration = duration;
  return s;
}

double max_displacement(const SimulationResult& r) {
  double d = 0.0;
  for (const auto& s : r.samples) d = std::max(d, (s.position - r.samples[0].position).norm());
  return d;
}

class BuiltinScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinScenario, EquilibriumStartHoldsTheCarrier) {
  const io::Scenario s = held_scenario(GetParam(), 0.05);
  ASSERT_EQ(s.settings.initial_state, InitialState::kEquilibrium);  // the default
  const SimulationResult r = simulate(*s.model, s.drives, s.trajectory, s.disturbance, s.settings);
  ASSERT_EQ(r.status, SimulationStatus::kCompleted);
  EXPECT_TRUE(r.equilibrium_converged);
  // p'' at t0 from the recorded state and voltage
  const SimulationSample& first = r.samples.front();
  DynamicsState x0;
  x0.position = first.position;
  x0.velocity = first.velocity;
  x0.current = first.current;
  DynamicsOutput out;
  forward_dynamics(*s.model, s.drives, s.settings.mapping, x0, first.voltage, Vec3::Zero(), out);
  EXPECT_LT(out.acceleration.norm(), kAccelerationTol);
  EXPECT_GT(r.initial_droop, 0.0);
  EXPECT_NEAR((first.position - s.trajectory.start_position()).norm(), r.initial_droop, 1e-15);
  EXPECT_LT(max_displacement(r), kHoldTol);
}

TEST_P(BuiltinScenario, RestAtReferenceDropsToTheSameEquilibrium) {
  io::Scenario s = held_scenario(GetParam(), 0.05);
  s.settings.initial_state = InitialState::kRestAtReference;
  const SimulationResult r = simulate(*s.model, s.drives, s.trajectory, s.disturbance, s.settings);
  ASSERT_EQ(r.status, SimulationStatus::kCompleted);
  EXPECT_EQ(r.samples.front().position, s.trajectory.start_position());
  EXPECT_EQ(r.initial_droop, 0.0);
  const ClosedLoopEquilibrium eq = closed_loop_equilibrium(
      *s.model, s.drives, s.settings, s.trajectory.start_position(), Vec3::Zero());
  ASSERT_TRUE(eq.converged);
  // the old start falls: within 50 ms the carrier has moved by a good part of the static droop,
  // and downwards
  EXPECT_GT(max_displacement(r), 0.5 * eq.droop);
  EXPECT_LT(r.samples.back().position.z(), s.trajectory.start_position().z());
  // given more time it settles at the equilibrium the default start begins from
  s.settings.duration = 3.0;
  const SimulationResult settled =
      simulate(*s.model, s.drives, s.trajectory, s.disturbance, s.settings);
  EXPECT_LT((settled.samples.back().position - eq.position).norm(), 1e-3 * eq.droop);
}

TEST_P(BuiltinScenario, ModesAreStableAndTheJacobianPassesACentralDifferenceCheck) {
  const io::Scenario s = io::load_scenario(GetParam());
  const Vec3 ref = s.trajectory.start_position();
  const ClosedLoopModes m = closed_loop_modes(*s.model, s.drives, s.settings, ref, Vec3::Zero());
  ASSERT_TRUE(m.equilibrium.converged);
  const Eigen::Index n = m.system_matrix.rows();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  x.head<3>() = m.equilibrium.position;
  int k = 6;
  for (int i = 0; i < kNumWinches; ++i) {
    if (s.drives[static_cast<std::size_t>(i)].inductance > 0.0) x(k++) = m.equilibrium.current(i);
  }
  const Eigen::VectorXd f0 = closed_loop_rhs(*s.model, s.drives, s.settings, ref, Vec3::Zero(), x);
  EXPECT_LT(f0.norm(), kAccelerationTol);
  // an independent central difference, 10x the step: the two agree to O(h^2) + round-off
  constexpr double h = 1e-5;
  Eigen::MatrixXd check(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    Eigen::VectorXd a = x, b = x;
    a(j) += h;
    b(j) -= h;
    check.col(j) = (closed_loop_rhs(*s.model, s.drives, s.settings, ref, Vec3::Zero(), a) -
                    closed_loop_rhs(*s.model, s.drives, s.settings, ref, Vec3::Zero(), b)) /
                   (2 * h);
  }
  EXPECT_LT((m.system_matrix - check).norm(), 1e-6 * check.norm())
      << "A =\n"
      << m.system_matrix << "\ncheck =\n"
      << check;
  ASSERT_FALSE(m.modes.empty());
  for (const ClosedLoopMode& mode : m.modes) {
    EXPECT_LT(mode.eigenvalue.real(), 0.0) << GetParam();
    EXPECT_GT(mode.damping_ratio, 0.0);
    EXPECT_LE(mode.damping_ratio, 1.0 + 1e-12);
  }
}

std::string scenario_test_name(const ::testing::TestParamInfo<std::string>& param) {
  std::string name = param.param;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(Paper, BuiltinScenario,
                         ::testing::Values("cpr-a", "cpr-b", "cpr-c", "cpr-d", "cpr-a-maxon"),
                         scenario_test_name);

// With a carrier of negligible mass the drives decouple in q (J^T I J p'' = -J^T (...) gives
// I q'' = k_t i - b q' per drum), so each is the seed's one-axis loop (eq. 5 with eq. 22):
// G_v q'' + (L_v + K_lv) q' + K_lp q = 0, omega_n = sqrt(K_lp / G_v),
// zeta = (L_v + K_lv) / (2 sqrt(K_lp G_v)).
TEST(ClosedLoopModes, DecoupledDrivesMatchThePerAxisFormula) {
  ModelSpec spec = io::load_model("cpr-a").spec();
  spec.carrier_mass = 1e-6;  // its m / (J^T I J) ~ 1e-9 is far below the tolerance
  const RobotModel model(std::move(spec));
  const double gv = 0.05, lv = 0.9, sv = 0.02;
  const DriveTrain d = drive_train_from_coefficients(gv, lv, sv, 1e3);
  const DriveTrains drives{d, d, d};
  SimulationSettings settings;
  settings.controller.kp = Vec3(300, 400, 500);
  settings.controller.kv = Vec3(1.0, 2.0, 3.0);
  const ClosedLoopModes m =
      closed_loop_modes(model, drives, settings, Vec3(1.6, 1.3, -0.5), Vec3::Zero());
  ASSERT_TRUE(m.equilibrium.converged);
  ASSERT_EQ(m.modes.size(), 3U);  // three complex pairs
  for (int i = 0; i < 3; ++i) {
    const double kp = settings.controller.kp(i), kv = settings.controller.kv(i);
    const double w = std::sqrt(kp / gv);
    const double zeta = (lv + kv) / (2 * std::sqrt(kp * gv));
    SCOPED_TRACE(i);
    const ClosedLoopMode& mode = m.modes[static_cast<std::size_t>(i)];  // kp rises with i
    EXPECT_NEAR(mode.natural_frequency, w, 1e-6 * w);
    EXPECT_NEAR(mode.damping_ratio, zeta, 1e-6);
    EXPECT_NEAR(mode.eigenvalue.imag(), w * std::sqrt(1 - zeta * zeta), 1e-6 * w);
  }
}

// modes_of() on a known matrix: a damped pair and a real root.
TEST(ClosedLoopModes, ModesOfABlockDiagonalMatrix) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3, 3);
  // x'' + 2 zeta w x' + w^2 x = 0 with w = 10, zeta = 0.3; and x' = -5 x
  A << 0, 1, 0, -100, -6, 0, 0, 0, -5;
  const auto modes = modes_of(A);
  ASSERT_EQ(modes.size(), 2U);
  EXPECT_NEAR(modes[0].natural_frequency, 5.0, 1e-12);
  EXPECT_NEAR(modes[0].damping_ratio, 1.0, 1e-12);
  EXPECT_NEAR(modes[1].natural_frequency, 10.0, 1e-12);
  EXPECT_NEAR(modes[1].damping_ratio, 0.3, 1e-12);
  EXPECT_GT(modes[1].eigenvalue.imag(), 0.0);
}

// initial_position starts at rest there, and needs the rest start.
TEST(ClosedLoopModes, InitialPositionNeedsTheRestStart) {
  io::Scenario s = held_scenario("cpr-a", 0.01);
  s.settings.initial_position = Vec3(1.5, 1.2, -0.6);
  EXPECT_THROW((void)simulate(*s.model, s.drives, s.trajectory, s.disturbance, s.settings),
               InvalidArgument);
  s.settings.initial_state = InitialState::kRestAtReference;
  const SimulationResult r = simulate(*s.model, s.drives, s.trajectory, s.disturbance, s.settings);
  EXPECT_EQ(r.samples.front().position, Vec3(1.5, 1.2, -0.6));
}

}  // namespace
}  // namespace cdpr
