// The general plant's mesh solve, builder and inverse dynamics (cable_plant.hpp): the seed's
// 3-DOF forward and inverse dynamics with the scenarios' own gears, Theta of RobotModel, an
// 8-cable ledger with passive gears, and inverse-then-forward giving back the motion.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "cdpr/dynamics/cable_plant.hpp"
#include "cdpr/dynamics/dynamics.hpp"
#include "cdpr/error.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/scenario.hpp"
#include "test_support/builtin_models.hpp"
#include "test_support/general_robots.hpp"
#include "test_support/seed_scenarios.hpp"

namespace {

using namespace cdpr;

CablePlant seed_plant(const RobotModel& model, const DriveTrains& drives) {
  return make_cable_plant(CableRobot(model.spec()), std::span<const DriveTrain>(drives));
}

// A geared test drive (k_t = k_e: no datasheet mismatch term).
DriveTrain test_drive(GearEfficiencyModel gear, double inductance) {
  DriveTrain d;
  d.resistance = 0.5;
  d.inductance = inductance;
  d.torque_constant = 2.0;
  d.back_emf = 2.0;
  d.motor_inertia = 0.02;
  d.drum_inertia = 0.004;
  d.motor_damping = 0.01;
  d.voltage_max = 48.0;
  d.efficiency = 0.7;
  d.gear_model = gear;
  return d;
}

// A rigid carrier on an 8-cable IPAnema-like frame, one winch per cable (drum radius 5 cm).
CablePlant rigid_plant(GearEfficiencyModel gear, double inductance) {
  CablePlant p;
  p.dof = 6;
  p.body.mass = 25.0;
  p.body.center_of_mass = Vec3(0.02, -0.01, -0.05);
  p.body.inertia = Vec3(0.8, 0.6, 1.1).asDiagonal();
  p.body.inertia(0, 1) = p.body.inertia(1, 0) = 0.05;
  p.cables = test::ipanema_like();
  const int m = p.cables.size();
  p.angle_map = WinchCableMatrix::Zero(m, m);
  for (int j = 0; j < m; ++j) p.angle_map(j, j) = 1.0 / 0.05;
  p.reference_lengths = cable_lengths(p.cables, Pose{});
  for (int j = 0; j < m; ++j) p.drives[static_cast<std::size_t>(j)] = test_drive(gear, inductance);
  return p;
}

TEST(CablePlantBuilder, AngleMapIsRobotModels) {
  const std::vector<std::string> names = test::point_mass_builtin_names();
  ASSERT_GE(names.size(), 6u);
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const RobotModel model = io::load_model(name);
    const CablePlant plant = seed_plant(model, DriveTrains{});
    ASSERT_EQ(plant.num_winches(), 3);
    EXPECT_EQ(plant.dof, 3);
    EXPECT_EQ(plant.body.mass, model.mass());
    const Eigen::MatrixXd diff = plant.angle_map - model.angle_map();
    EXPECT_LT(diff.cwiseAbs().maxCoeff(), 1e-12);
    // zero winch angles at the reference, and RobotModel's angles elsewhere
    Pose pose;
    pose.position = model.reference_position();
    EXPECT_LT(
        (plant.angle_map * (cable_lengths(plant.cables, pose) - plant.reference_lengths)).norm(),
        1e-12);
  }
  for (const char* name : {"ipanema1", "cogiro"}) {
    SCOPED_TRACE(name);
    const CableRobot robot = io::load_cable_robot(name);
    const std::vector<DriveTrain> drives(static_cast<std::size_t>(robot.num_winches()));
    const CablePlant plant = make_cable_plant(robot, drives);
    EXPECT_EQ(plant.dof, 6);
    EXPECT_EQ(plant.body.inertia, robot.inertia());
    for (int i = 0; i < plant.num_winches(); ++i) {
      EXPECT_NEAR(plant.angle_map.row(i).cwiseAbs().sum(), 1.0 / robot.winch_radii()(i), 1e-12);
    }
  }
}

TEST(CablePlantBuilder, RejectsAWrongNumberOfDrives) {
  const CableRobot robot = io::load_cable_robot("ipanema1");
  const std::vector<DriveTrain> drives(3);
  EXPECT_THROW((void)make_cable_plant(robot, drives), InvalidArgument);
}

// Forward dynamics with the mesh factors solved: the seed's forward_dynamics (exact mapping) on
// every built-in scenario (constant and CWU drums) with its own gears, cold and warm started.
TEST(CablePlantMesh, ReproducesTheSeedWithTheScenariosGears) {
  int checked = 0, passive = 0, max_evaluations = 0, max_warm = 0;
  double worst_e = 0.0, worst_acc = 0.0;
  for (const std::string& name : test::seed_scenario_names()) {
    const io::Scenario sc = io::load_scenario(name);
    const RobotModel& model = *sc.model;
    const CablePlant plant = seed_plant(model, sc.drives);
    for (const DriveTrain& d : sc.drives) passive += d.gear_model == GearEfficiencyModel::kPassive;
    for (int k = 0; k < 12; ++k) {
      const TrajectorySample s = sc.trajectory.sample(0.25 * k);
      DynamicsState state{s.position, s.velocity + Vec3(0.05, -0.03, 0.02) * k, Vec3::Zero()};
      state.current = Vec3(0.3, -0.2, 0.5) * k;
      const Vec3 u(2.0 - 0.4 * k, -1.0 + 0.3 * k, 6.0);
      const Vec3 f(0.0, 40.0 * std::sin(k), 5.0);
      DynamicsOutput ref;
      forward_dynamics(model, sc.drives, MomentMapping::kExact, state, u, f, ref);

      PlantState ps;
      ps.pose.position = state.position;
      ps.twist.head<3>() = state.velocity;
      ps.current = state.current;
      Vec6 w = Vec6::Zero();
      w.head<3>() = f;
      PlantOutput out, warm;
      plant_forward_dynamics(plant, ps, u, w, out);
      const WinchVector start = out.mesh_factor;
      plant_forward_dynamics(plant, ps, u, w, warm, &start);
      max_evaluations = std::max(max_evaluations, out.mesh_evaluations);
      max_warm = std::max(max_warm, warm.mesh_evaluations);
      const double scale = 1.0 + ref.acceleration.norm();
      worst_acc =
          std::max(worst_acc, (out.acceleration.head<3>() - ref.acceleration).norm() / scale);
      worst_e = std::max(worst_e, (out.mesh_factor - ref.mesh_factor).cwiseAbs().maxCoeff());
      EXPECT_LT((out.acceleration.head<3>() - ref.acceleration).norm(), 1e-11 * scale) << name;
      EXPECT_LT((out.torques - ref.torques).norm(), 1e-10 * (1.0 + ref.torques.norm())) << name;
      EXPECT_LT((out.current - ref.current).norm(), 1e-12 * (1.0 + ref.current.norm())) << name;
      EXPECT_LT((out.mesh_factor - ref.mesh_factor).cwiseAbs().maxCoeff(), 1e-11) << name;
      EXPECT_LT((warm.mesh_factor - out.mesh_factor).cwiseAbs().maxCoeff(), 1e-13) << name;
      const double p_scale = 1.0 + ref.mesh_power.cwiseAbs().sum() + std::abs(ref.electrical_power);
      EXPECT_LT((out.mesh_power - ref.mesh_power).norm(), 1e-10 * p_scale) << name;
      EXPECT_LT((out.gear_loss_power - ref.gear_loss_power).norm(), 1e-10 * p_scale) << name;
      EXPECT_NEAR(out.electrical_power, ref.electrical_power, 1e-10 * p_scale) << name;
      EXPECT_NEAR(out.dissipated_power, ref.dissipated_power, 1e-10 * p_scale) << name;
      EXPECT_NEAR(out.external_power, ref.external_power, 1e-10 * p_scale) << name;
      ++checked;
    }
  }
  EXPECT_GE(checked, 12 * 6);
  EXPECT_GT(passive, 0);
  EXPECT_LE(max_evaluations, 12);
  RecordProperty("max_mesh_evaluations", max_evaluations);
  RecordProperty("max_warm_evaluations", max_warm);
  std::printf(
      "seed comparison: %d states, worst |de| %.2e, worst acc %.2e, evaluations <= %d "
      "(warm %d)\n",
      checked, worst_e, worst_acc, max_evaluations, max_warm);
}

// Meshes inside the passive blend (|P| < 20 P_0, a steep band too) from bad starts: the solve
// stops on its own test (|mesh_factor(P) - e| < 1e-14) at the one root, whatever the start.
TEST(CablePlantMesh, ConvergesInsideTheBlendFromAnyStart) {
  int in_band = 0, max_evaluations = 0, states = 0;
  double worst = 0.0;
  for (const double band : {1.0, 0.05}) {
    CablePlant plant = rigid_plant(GearEfficiencyModel::kPassive, 0.0);
    const int n = plant.num_winches();
    for (int j = 0; j < n; ++j) plant.drives[static_cast<std::size_t>(j)].mesh_power_band = band;
    for (int k = 0; k < 40; ++k) {
      const double speed = 0.002 * (1 + k);
      PlantState s;
      s.pose = integrate(
          Pose{},
          (Vec6() << 0.1 * std::sin(k), 0.05, -0.05 * std::cos(k), 0.1, 0.0, -0.1).finished(), 1.0);
      s.twist =
          speed * (Vec6() << std::sin(k), std::cos(2 * k), 0.5, std::sin(3 * k), 0.7, -std::cos(k))
                      .finished();
      s.current = WinchVector::Zero(n);
      // near holding: the inverse at zero acceleration, then a few volts off
      const PlantInverse hold =
          plant_inverse_dynamics(plant, s.pose, s.twist, Vec6::Zero(), Vec6::Zero(), 10.0, 3000.0,
                                 TensionMethod::kClosedForm);
      WinchVector u = hold.voltage;
      for (int j = 0; j < n; ++j) u(j) += 0.3 * std::sin(0.7 * k + 1.3 * j);
      PlantOutput cold;
      plant_forward_dynamics(plant, s, u, Vec6::Zero(), cold);
      for (int j = 0; j < n; ++j) in_band += std::abs(cold.mesh_power(j)) < 20.0 * band ? 1 : 0;
      WinchVector low(n), high(n), mixed(n);
      for (int j = 0; j < n; ++j) {
        low(j) = 0.7;
        high(j) = 1.0 / 0.7;
        mixed(j) = j % 2 == 0 ? 0.7 : 1.0 / 0.7;
      }
      const std::array<const WinchVector*, 4> starts{nullptr, &low, &high, &mixed};
      for (const WinchVector* start : starts) {
        PlantOutput out;
        plant_forward_dynamics(plant, s, u, Vec6::Zero(), out, start);
        max_evaluations = std::max(max_evaluations, out.mesh_evaluations);
        for (int j = 0; j < n; ++j) {
          const double e = plant.drives[static_cast<std::size_t>(j)].mesh_factor(out.mesh_power(j));
          EXPECT_LT(std::abs(e - out.mesh_factor(j)), 1e-14) << "band " << band << " state " << k;
        }
        const double d = (out.mesh_factor - cold.mesh_factor).cwiseAbs().maxCoeff();
        worst = std::max(worst, d);
        EXPECT_LT(d, 1e-12) << "band " << band << " state " << k;
        ++states;
      }
    }
  }
  EXPECT_GT(in_band, 100);
  EXPECT_LT(max_evaluations, 60);
  std::printf("blend: %d solves, %d meshes in the band, starts agree to %.2e, evaluations <= %d\n",
              states, in_band, worst, max_evaluations);
}

// 8 cables, passive gears, RK4 at 0.2 ms: E(t) - E(0) = int (u.i + w.nu - dissipated) dt.
// The gear loss is a sizeable share of the ledger: dropped, it misses by far more than the
// tolerance.
struct Ledger {
  double stored{0.0}, balance{0.0}, gear_loss{0.0}, input{0.0};
  int max_evaluations{0};
};

Ledger run_ledger(double inductance) {
  const CablePlant plant = rigid_plant(GearEfficiencyModel::kPassive, inductance);
  const int n = plant.num_winches();
  PlantState s;
  s.current = WinchVector::Zero(n);
  WinchVector u(n);
  const Vec6 w = (Vec6() << 3.0, -2.0, 1.0, 0.2, -0.1, 0.3).finished();
  struct Deriv {
    Vec3 p;
    Eigen::Vector4d q;
    Vec6 nu;
    WinchVector i;
    double balance, gear, input;
  };
  PlantOutput out;
  WinchVector mesh = WinchVector::Ones(n);
  Ledger ledger;
  double t = 0.0;
  auto voltages = [&](double time) {
    for (int j = 0; j < n; ++j) u(j) = 3.0 + 2.5 * std::sin(1.7 * j + 6.0 * time);
  };
  auto rhs = [&](const PlantState& x, double time) {
    voltages(time);
    plant_forward_dynamics(plant, x, u, w, out, &mesh);
    ledger.max_evaluations = std::max(ledger.max_evaluations, out.mesh_evaluations);
    Deriv d;
    d.p = x.twist.head<3>();
    d.q = quaternion_rate(x.pose.orientation, x.twist.tail<3>());
    d.nu = out.acceleration;
    d.i = out.current_rate;
    d.balance = out.electrical_power + out.external_power - out.dissipated_power;
    d.gear = out.gear_loss_power.sum();
    d.input = std::abs(out.electrical_power);
    return d;
  };
  auto step = [&](const PlantState& x, double h, const Deriv& d) {
    PlantState y = x;
    y.pose.position += h * d.p;
    Eigen::Vector4d q(x.pose.orientation.w(), x.pose.orientation.x(), x.pose.orientation.y(),
                      x.pose.orientation.z());
    q += h * d.q;
    y.pose.orientation = Quat(q(0), q(1), q(2), q(3)).normalized();
    y.twist += h * d.nu;
    y.current += h * d.i;
    return y;
  };
  plant_forward_dynamics(plant, s, u, w, out);
  mesh = out.mesh_factor;
  const double e0 = plant_energy(plant, s, out.winch_rates);
  const double h = 2e-4;
  for (int k = 0; k < 2000; ++k) {
    const Deriv k1 = rhs(s, t), k2 = rhs(step(s, h / 2, k1), t + h / 2),
                k3 = rhs(step(s, h / 2, k2), t + h / 2), k4 = rhs(step(s, h, k3), t + h);
    Deriv sum{(k1.p + 2 * k2.p + 2 * k3.p + k4.p) / 6,
              (k1.q + 2 * k2.q + 2 * k3.q + k4.q) / 6,
              (k1.nu + 2 * k2.nu + 2 * k3.nu + k4.nu) / 6,
              (k1.i + 2 * k2.i + 2 * k3.i + k4.i) / 6,
              0.0,
              0.0,
              0.0};
    ledger.balance += h * (k1.balance + 2 * k2.balance + 2 * k3.balance + k4.balance) / 6;
    ledger.gear_loss += h * (k1.gear + 2 * k2.gear + 2 * k3.gear + k4.gear) / 6;
    ledger.input += h * (k1.input + 2 * k2.input + 2 * k3.input + k4.input) / 6;
    s = step(s, h, sum);
    t += h;
    voltages(t);
    plant_forward_dynamics(plant, s, u, w, out, &mesh);
    mesh = out.mesh_factor;
  }
  ledger.stored = plant_energy(plant, s, out.winch_rates) - e0;
  EXPECT_GT(s.twist.tail<3>().norm(), 1e-3);  // it turned
  return ledger;
}

void check_passive_ledger(double inductance) {
  const Ledger l = run_ledger(inductance);
  const double tol = 1e-7 * l.input;
  std::printf(
      "ledger L = %g: stored %.6e J, balance %.6e J, miss %.2e (rel. %.2e), gear loss "
      "%.3e J, evaluations <= %d\n",
      inductance, l.stored, l.balance, l.stored - l.balance,
      std::abs(l.stored - l.balance) / l.input, l.gear_loss, l.max_evaluations);
  EXPECT_NEAR(l.stored, l.balance, tol);
  EXPECT_GT(l.gear_loss, 0.0);  // a passive mesh never produces energy
  // without the gear loss in the dissipation the ledger misses by the loss itself
  EXPECT_GT(std::abs(l.stored - (l.balance + l.gear_loss)), 1e3 * tol);
}

TEST(CablePlantMesh, PassiveGearsCloseTheEnergyLedger) { check_passive_ledger(0.0); }
TEST(CablePlantMesh, PassiveGearsWithInductanceCloseTheEnergyLedger) { check_passive_ledger(2e-3); }

// The inverse on the seed models is the seed's inverse_dynamics (exact mapping).
TEST(CablePlantInverse, IsTheSeedsInverseOnTheSeedModels) {
  int checked = 0;
  double worst = 0.0, worst_round = 0.0;
  for (const std::string& name : test::seed_scenario_names()) {
    const io::Scenario sc = io::load_scenario(name);
    const RobotModel& model = *sc.model;
    const CablePlant plant = seed_plant(model, sc.drives);
    for (int k = 0; k < 12; ++k) {
      const TrajectorySample s = sc.trajectory.sample(0.25 * k);
      const Vec3 v = s.velocity + Vec3(0.05, -0.03, 0.02) * k;
      const Vec3 a = s.acceleration + Vec3(0.4, 0.1, -0.3) * std::sin(k);
      const Vec3 f(0.0, 40.0 * std::sin(k), 5.0);
      const Vec3 di(0.5, -1.0, 2.0);
      const InverseDynamicsResult ref =
          inverse_dynamics(model, sc.drives, MomentMapping::kExact, s.position, v, a, f, di);
      Pose pose;
      pose.position = s.position;
      Vec6 twist = Vec6::Zero(), acc = Vec6::Zero(), w = Vec6::Zero();
      twist.head<3>() = v;
      acc.head<3>() = a;
      w.head<3>() = f;
      const WinchVector rate = di;
      const PlantInverse inv =
          plant_inverse_dynamics(plant, pose, twist, acc, w, model.spec().min_tension,
                                 model.spec().max_tension, TensionMethod::kClosedForm, &rate);
      EXPECT_EQ(inv.controlled_rows, 3);
      const double ts = 1.0 + ref.torques.norm();
      EXPECT_LT((inv.torques - ref.torques).norm(), 1e-10 * ts) << name;
      EXPECT_LT((inv.current - ref.current).norm(), 1e-10 * (1.0 + ref.current.norm())) << name;
      EXPECT_LT((inv.voltage - ref.voltage).norm(), 1e-10 * (1.0 + ref.voltage.norm())) << name;
      worst = std::max(worst, (inv.torques - ref.torques).norm() / ts);
      EXPECT_LT(inv.residual, 1e-9 * (1.0 + inv.required_wrench.norm()));

      // forward at the inverse's voltages (and currents) gives the motion back
      PlantState ps;
      ps.pose = pose;
      ps.twist = twist;
      ps.current = inv.current;
      PlantOutput out;
      plant_forward_dynamics(plant, ps, inv.voltage, w, out);
      const double err = (out.acceleration.head<3>() - a).norm() / (1.0 + a.norm());
      worst_round = std::max(worst_round, err);
      EXPECT_LT(err, 1e-9) << name;
      EXPECT_LT((out.mesh_factor - inv.mesh_factor).cwiseAbs().maxCoeff(), 1e-11) << name;
      ++checked;
    }
  }
  EXPECT_GE(checked, 12 * 6);
  std::printf("seed inverse: %d states, worst torque %.2e, inverse-forward %.2e\n", checked, worst,
              worst_round);
}

// Inverse then forward on 8-cable rigid bodies (the tests' IPAnema-like frame and the built-in
// ipanema1) returns the requested twist rate on all six rows.
void check_round_trip(const CablePlant& plant, const Pose& centre, double t_min, double t_max,
                      const char* label) {
  double worst = 0.0;
  int feasible = 0;
  for (int k = 0; k < 10; ++k) {
    const Pose pose = integrate(
        centre,
        (Vec6() << 0.05 * std::sin(k), -0.04 * k / 10.0, 0.03, 0.05, -0.04, 0.1 * std::cos(k))
            .finished(),
        1.0);
    const Vec6 twist =
        (Vec6() << 0.3, -0.2 * std::cos(k), 0.1, 0.2, 0.4, -0.3 * std::sin(k)).finished();
    const Vec6 acc =
        (Vec6() << 0.5 * std::cos(k), 1.0, -0.7, 0.8 * std::sin(k), -0.5, 1.2).finished();
    const Vec6 w = (Vec6() << 2.0, -5.0, 3.0 * k, 0.5, -0.2, 0.1).finished();
    for (const TensionMethod method : {TensionMethod::kClosedForm, TensionMethod::kExact}) {
      const PlantInverse inv =
          plant_inverse_dynamics(plant, pose, twist, acc, w, t_min, t_max, method);
      EXPECT_EQ(inv.controlled_rows, 6) << label;
      EXPECT_TRUE(inv.bounds_checked) << label;
      feasible += inv.feasible;
      EXPECT_LT(inv.residual, 1e-9 * (1.0 + inv.required_wrench.norm())) << label;
      PlantState s;
      s.pose = pose;
      s.twist = twist;
      s.current = inv.current;
      PlantOutput out;
      plant_forward_dynamics(plant, s, inv.voltage, w, out);
      const double err = (out.acceleration - acc).norm() / (1.0 + acc.norm());
      worst = std::max(worst, err);
      EXPECT_LT(err, 1e-9) << label << " pose " << k;
      EXPECT_LT((out.torques - inv.torques).norm(), 1e-8 * (1.0 + inv.torques.norm())) << label;
      EXPECT_LT((out.mesh_factor - inv.mesh_factor).cwiseAbs().maxCoeff(), 1e-11) << label;
    }
  }
  EXPECT_GT(feasible, 0) << label;
  std::printf("%s: inverse-forward worst %.2e, %d of 20 feasible\n", label, worst, feasible);
}

TEST(CablePlantInverse, ForwardGivesTheMotionBackOnEightCables) {
  check_round_trip(rigid_plant(GearEfficiencyModel::kPassive, 0.0), Pose{}, 10.0, 3000.0,
                   "ipanema_like");
  check_round_trip(rigid_plant(GearEfficiencyModel::kPassive, 2e-3), Pose{}, 10.0, 3000.0,
                   "ipanema_like, L > 0");
  const CableRobot robot = io::load_cable_robot("ipanema1");
  const std::vector<DriveTrain> drives(static_cast<std::size_t>(robot.num_winches()),
                                       test_drive(GearEfficiencyModel::kPassive, 0.0));
  check_round_trip(make_cable_plant(robot, drives), robot.reference_pose(), robot.min_tension(),
                   robot.max_tension(), "ipanema1");
}

// A rigid body hanging from ropes that meet at A: the winches control the translation only.
// The inverse solves the force rows and reports the moment the cables cannot give. Three cables
// on three winches (tension distribution) and four on three, one rope over two of them (the
// least-squares torques).
void check_hanging(const CableSet& cables, const WinchCableMatrix& angle_map, const Pose& pose,
                   bool own_winches, const char* label) {
  CablePlant p;
  p.dof = 6;
  p.body.mass = 12.0;
  p.body.inertia = Vec3(0.5, 0.7, 0.9).asDiagonal();  // c = 0: translation and rotation decouple
  p.cables = cables;
  p.angle_map = angle_map;
  p.reference_lengths = cable_lengths(p.cables, pose);
  for (int j = 0; j < p.num_winches(); ++j)
    p.drives[static_cast<std::size_t>(j)] = test_drive(GearEfficiencyModel::kPassive, 0.0);
  const Vec6 twist = (Vec6() << 0.2, -0.1, 0.05, 0.3, -0.2, 0.4).finished();
  const Vec6 acc = (Vec6() << 0.3, 0.2, -0.4, 1.0, 0.5, -0.8).finished();
  const PlantInverse inv = plant_inverse_dynamics(p, pose, twist, acc, Vec6::Zero(), 0.0, 1e4,
                                                  TensionMethod::kClosedForm);
  EXPECT_EQ(inv.controlled_rows, 3) << label;
  EXPECT_EQ(inv.bounds_checked, own_winches) << label;
  EXPECT_TRUE(inv.feasible) << label;
  EXPECT_LT(inv.residual, 1e-9 * inv.required_wrench.norm()) << label;
  const Mat3 I_W = pose.rotation() * p.body.inertia * pose.rotation().transpose();
  const Vec3 omega = twist.tail<3>();
  const Vec3 moment = I_W * acc.tail<3>() + omega.cross(I_W * omega);
  EXPECT_NEAR(inv.moment_residual, moment.norm(), 1e-12 * moment.norm()) << label;
  PlantState s;
  s.pose = pose;
  s.twist = twist;
  s.current = inv.current;
  PlantOutput out;
  plant_forward_dynamics(p, s, inv.voltage, Vec6::Zero(), out);
  const double err = (out.acceleration.head<3>() - acc.head<3>()).norm() / (1.0 + acc.norm());
  EXPECT_LT(err, 1e-9) << label;
  EXPECT_LT((out.torques - inv.torques).norm(), 1e-9 * inv.torques.norm()) << label;
  std::printf("%s: inverse-forward on the force rows %.2e, moment residual %.4f N m\n", label, err,
              inv.moment_residual);
}

TEST(CablePlantInverse, UnderConstrainedCarrierIsFedForwardAsAPointMass) {
  Pose pose;
  pose.position = Vec3(1.4, 0.8, 0.5);
  pose.orientation = Quat(Eigen::AngleAxisd(0.3, Vec3(0.2, 1.0, -0.4).normalized()));
  WinchCableMatrix three = WinchCableMatrix::Zero(3, 3);
  for (int j = 0; j < 3; ++j) three(j, j) = 1.0 / 0.04;
  check_hanging(test::point_mass_three(), three, pose, true, "three cables");

  CableSet four = test::suspended_four();
  four.attachments.setZero();
  WinchCableMatrix shared = WinchCableMatrix::Zero(3, 4);
  shared(0, 0) = shared(0, 1) = 1.0 / 0.04;  // one rope over cables 0 and 1
  shared(1, 2) = shared(2, 3) = 1.0 / 0.04;
  pose.position = Vec3(0.05, 0.02, 0.4);
  check_hanging(four, shared, pose, false, "four cables, three winches");
}

}  // namespace
