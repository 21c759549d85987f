// The general plant (cable_plant.hpp): it reproduces the seed's 3-DOF forward dynamics on every
// built-in model (constant and CWU drums), its winch Jacobian is the derivative of its winch
// angles, and a rigid carrier on eight cables closes its energy ledger under RK4.
#include "cdpr/dynamics/cable_plant.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "cdpr/dynamics/dynamics.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/kinematics/inverse_kinematics.hpp"
#include "test_support/general_robots.hpp"
#include "test_support/seed_scenarios.hpp"

namespace {

using namespace cdpr;

// The seed's model as a plant: a point mass whose lines end at A + p_AC (a fixed offset, so the
// line's anchor minus its offset is an equivalent anchor at A).
CablePlant plant_of(const RobotModel& model, const DriveTrains& drives) {
  CablePlant p;
  p.dof = 3;
  p.body.mass = model.mass();
  p.gravity = model.gravity();
  p.cables.anchors = model.line_points();
  p.cables.attachments = CablePoints::Zero(3, model.num_lines());
  p.angle_map = model.angle_map();
  Pose ref;
  ref.position = model.reference_position();
  p.reference_lengths = cable_lengths(p.cables, ref);
  for (std::size_t i = 0; i < 3; ++i) {
    p.drives[i] = drives[i];
    p.windings.push_back(model.winding(static_cast<int>(i)));
    p.winch_names.push_back(model.spec().winches[i].name);
  }
  return p;
}

TEST(CablePlant, ReproducesTheSeedForwardDynamics) {
  int checked = 0;
  for (const std::string& name : test::seed_scenario_names()) {
    const io::Scenario sc = io::load_scenario(name);
    const RobotModel& model = *sc.model;
    const CablePlant plant = plant_of(model, sc.drives);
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
      PlantOutput out;
      plant_dynamics(plant, ps, u, w, ref.mesh_factor, out);
      const double scale = 1.0 + ref.acceleration.norm();
      EXPECT_LT((out.acceleration.head<3>() - ref.acceleration).norm(), 1e-11 * scale) << name;
      EXPECT_LT(out.acceleration.tail<3>().norm(), 1e-300);
      EXPECT_LT((out.torques - ref.torques).norm(), 1e-10 * (1.0 + ref.torques.norm())) << name;
      EXPECT_LT((out.winch_angles - ref.winch_angles).norm(), 1e-12) << name;
      EXPECT_LT((out.winch_accel - ref.winch_accel).norm(), 1e-10 * scale) << name;
      EXPECT_LT((out.current - ref.current).norm(), 1e-12 * (1.0 + ref.current.norm())) << name;
      ++checked;
    }
  }
  EXPECT_GE(checked, 12 * 6);
}

// An IPAnema-like rigid carrier on 8 single-cable winches (test geometry).
CablePlant rigid_plant(double inductance) {
  CablePlant p;
  p.dof = 6;
  p.body.mass = 25.0;
  p.body.center_of_mass = Vec3(0.02, -0.01, -0.05);
  p.body.inertia = Vec3(0.8, 0.6, 1.1).asDiagonal();
  p.body.inertia(0, 1) = p.body.inertia(1, 0) = 0.05;
  p.cables = test::ipanema_like();
  const int m = p.cables.size();
  p.angle_map = WinchCableMatrix::Zero(m, m);
  for (int j = 0; j < m; ++j) p.angle_map(j, j) = 1.0 / 0.05;  // drum radius 5 cm
  p.reference_lengths = cable_lengths(p.cables, Pose{});
  DriveTrain d;
  d.resistance = 0.5;
  d.inductance = inductance;
  d.torque_constant = 2.0;  // k_t = k_e: the ledger needs no datasheet mismatch term
  d.back_emf = 2.0;
  d.motor_inertia = 0.02;
  d.drum_inertia = 0.004;
  d.motor_damping = 0.01;
  d.voltage_max = 48.0;
  d.gear_model = GearEfficiencyModel::kIdeal;
  for (int j = 0; j < m; ++j) p.drives[static_cast<std::size_t>(j)] = d;
  return p;
}

TEST(CablePlant, WinchJacobianIsTheDerivativeOfTheAngles) {
  const CablePlant plant = rigid_plant(0.0);
  PlantState s;
  s.pose = integrate(Pose{}, (Vec6() << 0.1, -0.2, 0.05, 0.1, -0.15, 0.2).finished(), 1.0);
  s.current = WinchVector::Zero(8);
  const WinchVector u = WinchVector::Zero(8), e = WinchVector::Ones(8);
  PlantOutput out, plus, minus;
  plant_dynamics(plant, s, u, Vec6::Zero(), e, out);
  const double h = 1e-6;
  for (int k = 0; k < 6; ++k) {
    PlantState a = s, b = s;
    a.pose = integrate(s.pose, Vec6::Unit(k), h);
    b.pose = integrate(s.pose, Vec6::Unit(k), -h);
    plant_dynamics(plant, a, u, Vec6::Zero(), e, plus);
    plant_dynamics(plant, b, u, Vec6::Zero(), e, minus);
    const WinchVector fd = (plus.winch_angles - minus.winch_angles) / (2 * h);
    EXPECT_LT((fd - out.jacobian.col(k)).norm(), 1e-7) << "direction " << k;
  }
}

// RK4 with voltages near the holding ones: E(t) - E(0) equals the integrated supply power minus
// the resistive and viscous losses, to the integrator's error. A wrong bias h, a missing
// J^T I J or a wrong carrier bias b breaks the ledger by orders of magnitude.
void check_ledger(double inductance) {
  const CablePlant plant = rigid_plant(inductance);
  const int n = plant.num_winches();
  PlantState s;
  s.current = WinchVector::Zero(n);
  WinchVector u(n);
  for (int j = 0; j < n; ++j) u(j) = 3.0 + 0.8 * std::sin(1.7 * j);
  const WinchVector e = WinchVector::Ones(n);
  struct Deriv {
    Vec3 p;
    Eigen::Vector4d q;
    Vec6 nu;
    WinchVector i;
    double work;
  };
  PlantOutput out;
  auto rhs = [&](const PlantState& x) {
    plant_dynamics(plant, x, u, Vec6::Zero(), e, out);
    Deriv d;
    d.p = x.twist.head<3>();
    d.q = quaternion_rate(x.pose.orientation, x.twist.tail<3>());
    d.nu = out.acceleration;
    d.i = out.current_rate;
    double power = 0.0;
    for (int j = 0; j < n; ++j) {
      const DriveTrain& dr = plant.drives[static_cast<std::size_t>(j)];
      power += u(j) * out.current(j) - dr.resistance * out.current(j) * out.current(j) -
               dr.motor_damping * out.winch_rates(j) * out.winch_rates(j);
    }
    d.work = power;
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
  plant_dynamics(plant, s, u, Vec6::Zero(), e, out);
  const double e0 = plant_energy(plant, s, out.winch_rates);
  double work = 0.0, kinetic_max = 0.0;
  const double h = 2e-4;
  for (int k = 0; k < 1500; ++k) {
    const Deriv k1 = rhs(s), k2 = rhs(step(s, h / 2, k1)), k3 = rhs(step(s, h / 2, k2)),
                k4 = rhs(step(s, h, k3));
    Deriv sum{(k1.p + 2 * k2.p + 2 * k3.p + k4.p) / 6, (k1.q + 2 * k2.q + 2 * k3.q + k4.q) / 6,
              (k1.nu + 2 * k2.nu + 2 * k3.nu + k4.nu) / 6, (k1.i + 2 * k2.i + 2 * k3.i + k4.i) / 6,
              0.0};
    work += h * (k1.work + 2 * k2.work + 2 * k3.work + k4.work) / 6;
    s = step(s, h, sum);
    plant_dynamics(plant, s, u, Vec6::Zero(), e, out);
    kinetic_max = std::max(kinetic_max, kinetic_energy(plant.body, s.pose.rotation(), s.twist));
  }
  const double e1 = plant_energy(plant, s, out.winch_rates);
  ASSERT_GT(kinetic_max, 1e-3);               // it moved
  ASSERT_GT(s.twist.tail<3>().norm(), 1e-3);  // and turned
  EXPECT_NEAR(e1 - e0, work, 1e-7 * std::abs(work) + 1e-9) << "L = " << inductance;
}

TEST(CablePlant, RigidCarrierClosesItsEnergyLedger) { check_ledger(0.0); }
TEST(CablePlant, RigidCarrierWithInductanceClosesItsEnergyLedger) { check_ledger(2e-3); }

}  // namespace
