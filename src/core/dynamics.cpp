#include "cdpr/dynamics/dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "cdpr/kinematics/inverse_kinematics.hpp"
#include "cdpr/statics/statics.hpp"
#include "winch_coupling.hpp"

namespace cdpr {
namespace {

// Lumped drum-referred coefficients of the three drives at mesh factors e.
struct DriveVectors {
  Vec3 torque_constant, inertia, damping;
};

DriveVectors lumped_vectors(const DriveTrains& drives, const std::array<double, 3>& e) {
  DriveVectors v;
  for (int i = 0; i < kNumWinches; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const LumpedDrive l = drives[k].lumped(e[k]);
    v.torque_constant(i) = l.torque_constant;
    v.inertia(i) = l.inertia;
    v.damping(i) = l.damping;
  }
  return v;
}

std::array<const DriveTrain*, 3> drive_pointers(const DriveTrains& drives) {
  return {&drives[0], &drives[1], &drives[2]};
}

// P = tau_out q' = (M + I_d q'') q' of each drum, pay-out quantities theta = -q.
Vec3 mesh_powers(const DriveTrains& drives, const Vec3& torques, const Vec3& theta_rate,
                 const Vec3& theta_acc) {
  Vec3 p;
  for (int i = 0; i < kNumWinches; ++i) {
    const double drum = drives[static_cast<std::size_t>(i)].drum_inertia;
    p(i) = -(torques(i) - drum * theta_acc(i)) * theta_rate(i);
  }
  return p;
}

Vec3 gravity_force(const RobotModel& model) {
  return Vec3(0.0, 0.0, -model.mass() * model.gravity());
}

}  // namespace

void forward_dynamics(const RobotModel& model, const DriveTrains& drives, MomentMapping mapping,
                      const DynamicsState& state, const Vec3& voltage, const Vec3& external_force,
                      DynamicsOutput& out, const Vec3* mesh_start) {
  const InverseKinematicsWithRates ik =
      inverse_kinematics_with_rates(model, state.position, state.velocity);
  const Mat3& J = ik.jacobian;
  const Vec3 theta_rate = J * state.velocity;
  const Vec3& jdot_v = ik.jdot_v;

  const std::span<const DriveTrain> drive_span(drives);
  internal::drive_currents(drive_span, kNumWinches, voltage, state.current, theta_rate, out.current,
                           out.current_rate);

  const Vec3 load = gravity_force(model) + external_force;  // m a_c + F_ext
  if (mapping == MomentMapping::kExact) {
    // the one winch-space solve of every plant (winch_coupling.hpp)
    internal::WinchSpace<3, 3> ws;
    ws.n = kNumWinches;
    ws.jacobian = J;
    ws.theta_rate = theta_rate;
    ws.bias = jdot_v;
    ws.current = out.current;
    ws.mass = model.mass() * Mat3::Identity();
    ws.wrench = load;
    internal::WinchSolution<3, 3> sol;
    internal::solve_winch_space<3, 3>(drive_span, ws, mesh_start, sol);
    out.acceleration = sol.acceleration;
    out.torques = sol.torques;
    out.mesh_factor = sol.mesh_factor;
    out.mesh_power = sol.mesh_power;
  } else {
    const Mat3 O = seed_adapted_jacobian(model, state.position).transpose().inverse();
    // The plant at mesh factors e: p'', M and the mesh powers they imply.
    auto solve = [&](const std::array<double, 3>& f, std::array<double, 3>& p_out) {
      const DriveVectors d = lumped_vectors(drives, f);
      // M = k_t i + b theta' + I theta'' with theta'' = J p'' + J'p': the part without p''
      const Vec3 net = d.torque_constant.cwiseProduct(out.current) +
                       d.inertia.cwiseProduct(jdot_v) + d.damping.cwiseProduct(theta_rate);
      const Mat3 A = d.inertia.asDiagonal() * J + model.mass() * O;
      out.acceleration = A.partialPivLu().solve(O * load - net);
      const Vec3 theta_acc = J * out.acceleration + jdot_v;
      out.torques = net + d.inertia.cwiseProduct(J * out.acceleration);
      const Vec3 p = mesh_powers(drives, out.torques, theta_rate, theta_acc);
      for (std::size_t k = 0; k < 3; ++k) p_out[k] = p(static_cast<int>(k));
    };
    std::array<double, 3> e{}, power{};
    if (mesh_start != nullptr) {
      for (std::size_t k = 0; k < 3; ++k) e[k] = (*mesh_start)(static_cast<int>(k));
    }
    (void)solve_mesh_factors(drive_pointers(drives), e, power, solve, mesh_start != nullptr);
    out.mesh_factor = Vec3(e[0], e[1], e[2]);
    out.mesh_power = Vec3(power[0], power[1], power[2]);
  }

  out.winch_angles = ik.winch_angles;
  out.winch_rates = theta_rate;
  out.winch_accel = J * out.acceleration + jdot_v;
  out.jacobian = J;
  out.tensions = run_tensions(model, out.torques, ik.winch_angles);
  const internal::DrivePower ledger =
      internal::drive_power(drive_span, kNumWinches, voltage, out.current, theta_rate,
                            out.mesh_power, out.mesh_factor, out.gear_loss_power);
  out.electrical_power = ledger.electrical;
  out.dissipated_power = ledger.dissipated;
  out.external_power = external_force.dot(state.velocity);
}

InverseDynamicsResult inverse_dynamics(const RobotModel& model, const DriveTrains& drives,
                                       MomentMapping mapping, const Vec3& position,
                                       const Vec3& velocity, const Vec3& acceleration,
                                       const Vec3& external_force, const Vec3& current_rate) {
  const InverseKinematicsWithRates ik = inverse_kinematics_with_rates(model, position, velocity);
  const Mat3& J = ik.jacobian;
  const Mat3 J_map = mapping == MomentMapping::kExact ? J : seed_adapted_jacobian(model, position);
  const Vec3 W = model.mass() * (Vec3(0, 0, -model.gravity()) - acceleration) + external_force;
  InverseDynamicsResult result;
  result.winch_angles = ik.winch_angles;
  // M = O W by the closed-form 3x3 inverse (a singular J gives non-finite M, as LU did)
  result.torques = J_map.transpose().inverse() * W;
  const Vec3 theta_rate = J * velocity;
  const Vec3 theta_acc = J * acceleration + ik.jdot_v;
  // the motion fixes the mesh power, hence the mesh factor, without iteration
  const Vec3 power = mesh_powers(drives, result.torques, theta_rate, theta_acc);
  std::array<double, 3> e{};
  for (std::size_t k = 0; k < 3; ++k) {
    e[k] =
        drives[k].mesh_factor(power(static_cast<int>(k)),
                              internal::log_efficiency(drives[k].efficiency, static_cast<int>(k)));
  }
  const DriveVectors d = lumped_vectors(drives, e);
  // k_t i = M + I q'' + b q' = M - I theta'' - b theta'
  const Vec3 drive_torque =
      result.torques - d.inertia.cwiseProduct(theta_acc) - d.damping.cwiseProduct(theta_rate);
  result.current = drive_torque.cwiseQuotient(d.torque_constant);
  for (int i = 0; i < kNumWinches; ++i) {
    const DriveTrain& dr = drives[static_cast<std::size_t>(i)];
    result.voltage(i) = dr.resistance * result.current(i) + dr.inductance * current_rate(i) -
                        dr.back_emf * theta_rate(i);
  }
  result.tensions = run_tensions(model, result.torques, ik.winch_angles);
  return result;
}

double stored_energy(const RobotModel& model, const DriveTrains& drives,
                     const DynamicsState& state) {
  return stored_energy(model, drives, state, jacobian(model, state.position) * state.velocity);
}

double stored_energy(const RobotModel& model, const DriveTrains& drives, const DynamicsState& state,
                     const Vec3& theta_rate) {
  double drives_energy = 0.0;
  for (int i = 0; i < kNumWinches; ++i) {
    const DriveTrain& d = drives[static_cast<std::size_t>(i)];
    drives_energy += 0.5 * d.total_inertia() * theta_rate(i) * theta_rate(i) +
                     0.5 * d.inductance * state.current(i) * state.current(i);
  }
  return 0.5 * model.mass() * state.velocity.squaredNorm() +
         model.mass() * model.gravity() * state.position.z() + drives_energy;
}

}  // namespace cdpr
