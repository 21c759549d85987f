#include "cdpr/dynamics/dynamics.hpp"

#include <Eigen/Dense>

#include "cdpr/kinematics/inverse_kinematics.hpp"
#include "cdpr/statics/statics.hpp"

namespace cdpr {
namespace {

struct DriveVectors {
  Vec3 resistance, inductance, torque_constant, back_emf, inertia, damping, efficiency;
};

DriveVectors drive_vectors(const DriveTrains& drives) {
  DriveVectors v;
  for (int i = 0; i < kNumWinches; ++i) {
    const DriveTrain& d = drives[static_cast<std::size_t>(i)];
    v.resistance(i) = d.resistance;
    v.inductance(i) = d.inductance;
    v.torque_constant(i) = d.torque_constant;
    v.back_emf(i) = d.back_emf;
    v.inertia(i) = d.inertia;
    v.damping(i) = d.damping;
    v.efficiency(i) = d.efficiency;
  }
  return v;
}

Vec3 gravity_force(const RobotModel& model) {
  return Vec3(0.0, 0.0, -model.mass() * model.gravity());
}

}  // namespace

void forward_dynamics(const RobotModel& model, const DriveTrains& drives, MomentMapping mapping,
                      const DynamicsState& state, const Vec3& voltage, const Vec3& external_force,
                      DynamicsOutput& out) {
  const DriveVectors d = drive_vectors(drives);
  const InverseKinematicsWithRates ik =
      inverse_kinematics_with_rates(model, state.position, state.velocity);
  const Mat3& J = ik.jacobian;
  const Vec3 theta_rate = J * state.velocity;
  const Vec3 q_rate = -theta_rate;
  const Vec3& jdot_v = ik.jdot_v;

  // currents: states where there is inductance, algebraic (u - k_e q') / R elsewhere
  for (int i = 0; i < kNumWinches; ++i) {
    if (d.inductance(i) > 0.0) {
      out.current(i) = state.current(i);
      out.current_rate(i) =
          (voltage(i) - d.resistance(i) * state.current(i) - d.back_emf(i) * q_rate(i)) /
          d.inductance(i);
    } else {
      out.current(i) = (voltage(i) - d.back_emf(i) * q_rate(i)) / d.resistance(i);
      out.current_rate(i) = 0.0;
    }
  }

  const Vec3 drive_torque = d.torque_constant.cwiseProduct(out.current);  // k_t i
  // M = k_t i + b theta' + I theta'' with theta'' = J p'' + J'p': the part without p''
  const Vec3 net =
      drive_torque + d.inertia.cwiseProduct(jdot_v) + d.damping.cwiseProduct(theta_rate);
  const Vec3 load = gravity_force(model) + external_force;  // m a_c + F_ext
  Vec3 acceleration;
  if (mapping == MomentMapping::kExact) {
    const Mat3 mass = model.mass() * Mat3::Identity() + J.transpose() * d.inertia.asDiagonal() * J;
    // closed-form 3x3 inverse: the mass matrix is SPD and well conditioned (m 1 + ...)
    acceleration = mass.inverse() * (load - J.transpose() * net);
  } else {
    const Mat3 O = seed_adapted_jacobian(model, state.position).transpose().inverse();
    const Mat3 A = d.inertia.asDiagonal() * J + model.mass() * O;
    acceleration = A.partialPivLu().solve(O * load - net);
  }
  out.acceleration = acceleration;
  out.winch_angles = ik.winch_angles;
  out.winch_rates = theta_rate;
  out.winch_accel = J * acceleration + jdot_v;
  out.jacobian = J;
  out.torques = net + d.inertia.cwiseProduct(J * acceleration);
  out.tensions = run_tensions(model, out.torques, ik.winch_angles);
  out.electrical_power = voltage.dot(out.current);
  // gear loss: the motor's C_M N i q' minus the k_t i q' that reaches the drum
  const Vec3 gear_loss = (d.efficiency.cwiseInverse().array() - 1.0)
                             .matrix()
                             .cwiseProduct(drive_torque.cwiseProduct(q_rate));
  out.dissipated_power = (d.resistance.cwiseProduct(out.current.cwiseAbs2())).sum() +
                         (d.damping.cwiseProduct(theta_rate.cwiseAbs2())).sum() + gear_loss.sum();
  out.external_power = external_force.dot(state.velocity);
}

InverseDynamicsResult inverse_dynamics(const RobotModel& model, const DriveTrains& drives,
                                       MomentMapping mapping, const Vec3& position,
                                       const Vec3& velocity, const Vec3& acceleration,
                                       const Vec3& external_force, const Vec3& current_rate) {
  const DriveVectors d = drive_vectors(drives);
  const InverseKinematicsWithRates ik = inverse_kinematics_with_rates(model, position, velocity);
  const Mat3& J = ik.jacobian;
  const Mat3 J_map = mapping == MomentMapping::kExact ? J : seed_adapted_jacobian(model, position);
  const Vec3 W = model.mass() * (Vec3(0, 0, -model.gravity()) - acceleration) + external_force;
  InverseDynamicsResult result;
  result.winch_angles = ik.winch_angles;
  result.torques = J_map.transpose().partialPivLu().solve(W);  // M = O W
  const Vec3 theta_rate = J * velocity;
  const Vec3 theta_acc = J * acceleration + ik.jdot_v;
  // k_t i = M + I q'' + b q' = M - I theta'' - b theta'
  const Vec3 drive_torque =
      result.torques - d.inertia.cwiseProduct(theta_acc) - d.damping.cwiseProduct(theta_rate);
  result.current = drive_torque.cwiseQuotient(d.torque_constant);
  result.voltage = d.resistance.cwiseProduct(result.current) +
                   d.inductance.cwiseProduct(current_rate) - d.back_emf.cwiseProduct(theta_rate);
  result.tensions = run_tensions(model, result.torques, ik.winch_angles);
  return result;
}

double stored_energy(const RobotModel& model, const DriveTrains& drives,
                     const DynamicsState& state) {
  return stored_energy(model, drives, state, jacobian(model, state.position) * state.velocity);
}

double stored_energy(const RobotModel& model, const DriveTrains& drives, const DynamicsState& state,
                     const Vec3& theta_rate) {
  const DriveVectors d = drive_vectors(drives);
  return 0.5 * model.mass() * state.velocity.squaredNorm() +
         model.mass() * model.gravity() * state.position.z() +
         0.5 * d.inertia.dot(theta_rate.cwiseAbs2()) +
         0.5 * d.inductance.dot(state.current.cwiseAbs2());
}

}  // namespace cdpr
