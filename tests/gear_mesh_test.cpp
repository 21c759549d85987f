// The gear mesh (docs/dynamics.md sec. 6): a passive mesh loses power in both directions of flow
// and never creates energy; the constant-eta reading of the seed does, and stays available.
#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Dense>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cdpr/cdpr.hpp"
#include "cdpr/io/cwu_scenario.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/scenario.hpp"
#include "test_support/paper_case.hpp"
#include "test_support/param_names.hpp"
#include "test_support/poses.hpp"
#include "test_support/seed_scenarios.hpp"

namespace cdpr {
namespace {

using ::testing::HasSubstr;

DriveTrain drive_with(GearEfficiencyModel model, double eta = 0.7) {
  return make_drive_train(test::placeholder_motor(), test::placeholder_gearbox(eta), 2e-3,
                          GearOptions{model});
}

TEST(GearMesh, PassiveFactorIsEtaForwardAndOneOverEtaBackward) {
  const DriveTrain d = drive_with(GearEfficiencyModel::kPassive);
  const double band = d.mesh_power_band;
  EXPECT_NEAR(d.mesh_factor(50 * band), 0.7, 1e-12);
  EXPECT_NEAR(d.mesh_factor(-50 * band), 1.0 / 0.7, 1e-12);
  EXPECT_DOUBLE_EQ(d.mesh_factor(0.0), 1.0);
  EXPECT_DOUBLE_EQ(drive_with(GearEfficiencyModel::kConstant).mesh_factor(-1e3), 0.7);
  EXPECT_DOUBLE_EQ(drive_with(GearEfficiencyModel::kIdeal).mesh_factor(1e3), 1.0);
  // the loss P (1/e - 1) is never negative, and the factor falls monotonically with P
  std::mt19937 rng(test::test_seed());
  std::uniform_real_distribution<double> power(-200 * band, 200 * band);
  for (int k = 0; k < 10000; ++k) {
    const double p = power(rng);
    ASSERT_GE(DriveTrain::gear_loss(p, d.mesh_factor(p)), 0.0) << "P = " << p;
    ASSERT_LE(d.mesh_factor(p + 1e-3), d.mesh_factor(p)) << "P = " << p;
  }
  // the constant-eta mesh creates energy when the load drives: P < 0 gives a negative loss
  const DriveTrain c = drive_with(GearEfficiencyModel::kConstant);
  EXPECT_LT(DriveTrain::gear_loss(-10.0, c.mesh_factor(-10.0)), 0.0);
}

// The mesh factors forward_dynamics() settles on agree with the mesh powers they produce (the
// fixed point, to 1e-13), in a handful of passes, and a warm start from a nearby state's factors
// gives the same dynamics as the start at rest (states inside and outside the blend's band).
TEST(GearMesh, FixedPointAgreesWithItsPowersAndIgnoresTheStart) {
  const RobotModel model = io::load_model("cpr-a");
  const DriveTrains drives = test::placeholder_drives(0.7);
  std::mt19937 rng(test::test_seed() + 11);
  std::uniform_real_distribution<double> speed(-0.5, 0.5), volts(-24.0, 24.0), small(-0.02, 0.02);
  for (const Vec3& p : test::workspace_poses(model, 40, test::test_seed() + 12)) {
    for (int trial = 0; trial < 2; ++trial) {
      DynamicsState s;
      s.position = p;
      // trial 1: near rest, so the mesh powers sit inside the blend's +-20 P0
      const double scale = trial == 0 ? 1.0 : 0.01;
      s.velocity = scale * Vec3(speed(rng), speed(rng), speed(rng));
      const Vec3 u = scale * Vec3(volts(rng), volts(rng), volts(rng)) +
                     statics(model, p, Vec3::Zero(), MomentMapping::kExact).winch_torques * 0.6 /
                         drives[0].torque_constant;
      DynamicsOutput cold, warm;
      forward_dynamics(model, drives, MomentMapping::kExact, s, u, Vec3::Zero(), cold);
      const Vec3 start = cold.mesh_factor + Vec3(small(rng), small(rng), small(rng));
      forward_dynamics(model, drives, MomentMapping::kExact, s, u, Vec3::Zero(), warm, &start);
      for (int i = 0; i < 3; ++i) {
        const DriveTrain& d = drives[static_cast<std::size_t>(i)];
        ASSERT_NEAR(cold.mesh_factor(i), d.mesh_factor(cold.mesh_power(i)), 1e-13) << p.transpose();
        ASSERT_NEAR(warm.mesh_factor(i), cold.mesh_factor(i), 1e-13);
      }
      ASSERT_LT((warm.acceleration - cold.acceleration).norm(),
                1e-11 * (1.0 + cold.acceleration.norm()));
    }
  }
  // the pass count on a one-mesh plant whose power grows with its factor (root inside the band,
  // where the plain pass contracts only about 6x)
  const DriveTrain& d = drives[0];
  const std::array<const DriveTrain*, 1> one{&d};
  std::array<double, 1> e{}, power{};
  const int passes = solve_mesh_factors(
      one, e, power, [&](const auto& f, auto& out) { out[0] = 3.0 * f[0] - 1.0; });
  EXPECT_NEAR(e[0], d.mesh_factor(power[0]), 1e-14);
  EXPECT_LE(passes, 8);
}

// The exact map's coupled Newton solve finds the root of the plain fixed point: the plant of
// docs/dynamics.md sec. 6 written out here (mass matrix, net torques, mesh powers) and solved by
// solve_mesh_factors() from rest gives the same factors and p'' on states inside and outside the
// blend, for several efficiencies. Both stop at |mesh_factor(P(e)) - e| < 1e-14; the map
// contracts by >= 6x a pass, so the roots agree to a few 1e-14 and p'' to ~1e-12 relative.
TEST(GearMesh, NewtonSolveFindsTheFixedPointsRoot) {
  const RobotModel model = io::load_model("cpr-a");
  std::mt19937 rng(test::test_seed() + 21);
  std::uniform_real_distribution<double> speed(-0.5, 0.5), volts(-24.0, 24.0);
  for (const double eta : {0.5, 0.7, 0.95}) {
    const DriveTrains drives = test::placeholder_drives(eta);
    for (const Vec3& p : test::workspace_poses(model, 60, test::test_seed() + 22)) {
      for (const double scale : {1.0, 0.05, 0.002}) {
        DynamicsState s;
        s.position = p;
        s.velocity = scale * Vec3(speed(rng), speed(rng), speed(rng));
        const Vec3 u = scale * Vec3(volts(rng), volts(rng), volts(rng)) +
                       statics(model, p, Vec3::Zero(), MomentMapping::kExact).winch_torques * 0.6 /
                           drives[0].torque_constant;
        DynamicsOutput out;
        forward_dynamics(model, drives, MomentMapping::kExact, s, u, Vec3::Zero(), out);

        const InverseKinematicsWithRates ik =
            inverse_kinematics_with_rates(model, s.position, s.velocity);
        const Mat3& J = ik.jacobian;
        const Vec3 rate = J * s.velocity;
        Vec3 current, acc;
        for (int i = 0; i < 3; ++i) {
          const DriveTrain& d = drives[static_cast<std::size_t>(i)];
          current(i) = (u(i) + d.back_emf * rate(i)) / d.resistance;
        }
        const Vec3 load(0.0, 0.0, -model.mass() * model.gravity());
        const auto plant = [&](const std::array<double, 3>& e, std::array<double, 3>& power) {
          Vec3 net, inertia;
          for (int i = 0; i < 3; ++i) {
            const LumpedDrive l =
                drives[static_cast<std::size_t>(i)].lumped(e[static_cast<std::size_t>(i)]);
            inertia(i) = l.inertia;
            net(i) =
                l.torque_constant * current(i) + l.inertia * ik.jdot_v(i) + l.damping * rate(i);
          }
          const Mat3 mass =
              model.mass() * Mat3::Identity() + J.transpose() * inertia.asDiagonal() * J;
          acc = mass.inverse() * (load - J.transpose() * net);
          for (int i = 0; i < 3; ++i) {
            const double torque = net(i) + inertia(i) * J.row(i).dot(acc);
            const double theta_acc = J.row(i).dot(acc) + ik.jdot_v(i);
            const double drum = drives[static_cast<std::size_t>(i)].drum_inertia;
            power[static_cast<std::size_t>(i)] = -(torque - drum * theta_acc) * rate(i);
          }
        };
        std::array<double, 3> e{}, power{};
        (void)solve_mesh_factors(
            std::array<const DriveTrain*, 3>{&drives[0], &drives[1], &drives[2]}, e, power, plant);
        for (int i = 0; i < 3; ++i) {
          ASSERT_NEAR(out.mesh_factor(i), e[static_cast<std::size_t>(i)], 1e-13)
              << "eta " << eta << ", p " << p.transpose() << ", scale " << scale;
        }
        ASSERT_LT((out.acceleration - acc).norm(), 1e-12 * (1.0 + acc.norm()));
      }
    }
  }
}

// Lowering the carrier at constant speed, the load back-drives every motor: the passive mesh
// reflects M eta / N to the motor, the constant-eta one M / (N eta), and both pass N eta when
// lifting. (No friction or inertia, so the motor torque is the reflected load alone; theta''
// = J'p' is not zero at constant carrier speed.)
TEST(GearMesh, BackDrivenMotorSeesTheLoadTimesEta) {
  const RobotModel model = io::load_model("rscpr");
  Motor motor = test::placeholder_motor();
  motor.viscous_friction = 0.0;
  motor.rotor_inertia = 0.0;
  Gearbox gearbox = test::placeholder_gearbox(0.7);
  gearbox.inertia = 0.0;
  const double N = gearbox.ratio;
  const Vec3 p = test::kPaperStart;
  for (const double vz : {-0.3, 0.3}) {  // lowering (load drives), lifting (motor drives)
    for (const auto gear : {GearEfficiencyModel::kPassive, GearEfficiencyModel::kConstant}) {
      const DriveTrain d = make_drive_train(motor, gearbox, 0.0, GearOptions{gear, 0.01});
      const DriveTrains drives{d, d, d};
      const InverseDynamicsResult id = inverse_dynamics(model, drives, MomentMapping::kExact, p,
                                                        Vec3(0, 0, vz), Vec3::Zero(), Vec3::Zero());
      const Vec3 rates = jacobian(model, p) * Vec3(0, 0, vz);
      for (int i = 0; i < 3; ++i) {
        const double motor_torque = motor.torque_constant * id.current(i);  // C_M i
        const double M = id.torques(i);
        const double power = -M * rates(i);  // tau_out q' with q'' = 0: M q', q = -theta
        ASSERT_GT(std::abs(power), 20 * d.mesh_power_band) << "winch " << i + 1;
        const bool load_drives = power < 0.0;
        const double reflect =
            gear == GearEfficiencyModel::kConstant || !load_drives ? 1 / 0.7 : 0.7;
        EXPECT_NEAR(motor_torque, M * reflect / N, 1e-9 * std::abs(M))
            << to_string(gear) << ", vz " << vz << ", winch " << i + 1;
      }
    }
  }
}

// Every built-in scenario: no mesh ever has a negative loss energy (checked on every
// integration step), the ledger closes as before, and the seed-literal constant-eta reading of
// the same run creates energy while the motors are back-driven.
class BuiltinRun : public ::testing::TestWithParam<std::string> {};

TEST_P(BuiltinRun, PassiveMeshesNeverCreateEnergy) {
  io::Scenario s = io::load_scenario(GetParam());
  const SimulationResult r = simulate(*s.model, s.drives, s.trajectory, s.disturbance, s.settings);
  ASSERT_EQ(r.status, SimulationStatus::kCompleted);
  EXPECT_EQ(s.drives[0].gear_model, GearEfficiencyModel::kPassive);
  EXPECT_GE(r.gear_loss_min, -1e-9);
  EXPECT_LE(r.gear_energy_created, 1e-9);
  EXPECT_GT(r.energy_gear_loss, 1.0);
  double worst = 0.0;
  for (const auto& sample : r.samples) worst = std::max(worst, std::abs(sample.energy_residual));
  EXPECT_LT(worst, 1e-6 * (r.energy_input + r.energy_dissipated));

  for (auto& d : s.drives) d.gear_model = GearEfficiencyModel::kConstant;
  const SimulationResult c = simulate(*s.model, s.drives, s.trajectory, s.disturbance, s.settings);
  EXPECT_LT(c.gear_loss_min, -0.1) << "the constant-eta mesh should create energy here";
  EXPECT_GT(c.gear_energy_created, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, BuiltinRun, ::testing::ValuesIn(test::seed_scenario_names()),
                         test::model_param_name);

TEST(GearMesh, CwuRunsNeverCreateEnergy) {
  for (const std::string& name : io::builtin_cwu_scenario_names()) {
    const io::CwuScenario s = io::load_cwu_scenario(name);
    const CwuDynamicsResult r = io::run_cwu_scenario(s);
    EXPECT_GE(r.summary.gear_loss_min, -1e-9) << name;
    EXPECT_LT(r.summary.energy_residual_max, 1e-6 * r.summary.energy_input + 1e-9) << name;
  }
}

TEST(GearMesh, ScenarioOptions) {
  const std::string base(io::builtin_scenario_text("cpr-a"));
  const auto with = [&](const std::string& lines) {
    std::string text = base;
    const std::string key = "  neglect_inductance: true";
    text.replace(text.find(key), key.size(), key + "\n" + lines);
    return text;
  };
  EXPECT_EQ(io::parse_scenario(base, "s.yaml", "").drives[2].gear_model,
            GearEfficiencyModel::kPassive);
  const io::Scenario c = io::parse_scenario(with("  gear_efficiency: constant"), "s.yaml", "");
  EXPECT_EQ(c.drives[1].gear_model, GearEfficiencyModel::kConstant);
  const io::Scenario b = io::parse_scenario(with("  gear_power_band: 0.5"), "s.yaml", "");
  EXPECT_DOUBLE_EQ(b.drives[0].mesh_power_band, 0.5);
  for (const auto& [lines, message] :
       {std::pair{"  gear_efficiency: lossy", "unknown gear efficiency model 'lossy'"},
        std::pair{"  gear_efficiency: ideal\n  gear_power_band: 2", "only a passive mesh"},
        std::pair{"  gear_power_band: -1", "> 0"}}) {
    try {
      (void)io::parse_scenario(with(lines), "s.yaml", "");
      ADD_FAILURE() << "accepted: " << lines;
    } catch (const io::FileError& e) {
      EXPECT_THAT(e.what(), HasSubstr("s.yaml:")) << lines;
      EXPECT_THAT(e.what(), HasSubstr("actuators.gear_")) << lines;
      EXPECT_THAT(e.what(), HasSubstr(message)) << e.what();
    }
  }
}

}  // namespace
}  // namespace cdpr
