/// @file
/// The seed's CPR-A..D comparison case (sec. 2.3) with the placeholder drive data of models.md
/// sec. 5, built in code for the dynamics tests.
#pragma once

#include "cdpr/dynamics/drive_train.hpp"
#include "cdpr/sim/simulator.hpp"

namespace cdpr::test {

/// Placeholder Heinzmann SL100F (models.md sec. 5: no datasheet found) + HFUC-14-50.
inline Motor placeholder_motor() {
  Motor m;
  m.armature_resistance = 0.6;
  m.armature_inductance = 0.0;
  m.torque_constant = 0.055;
  m.back_emf_constant = 0.055;
  m.rotor_inertia = 1e-4;
  m.viscous_friction = 1e-5;
  m.voltage_max = 24.0;
  return m;
}

inline Gearbox placeholder_gearbox(double efficiency = 0.7) {
  Gearbox g;
  g.ratio = 50.0;
  g.inertia = 0.033e-4;
  g.efficiency = efficiency;
  return g;
}

inline DriveTrains placeholder_drives(double efficiency = 0.7, double inductance = 0.0,
                                      GearEfficiencyModel gear = GearEfficiencyModel::kPassive) {
  Motor motor = placeholder_motor();
  motor.armature_inductance = inductance;
  const DriveTrain d =
      make_drive_train(motor, placeholder_gearbox(efficiency), 2e-3, GearOptions{gear});
  return {d, d, d};
}

inline const Vec3 kPaperStart{1.6, 1.3, -0.5};
inline const Vec3 kPaperEnd{1.0, 0.7, -0.2};

/// p_start -> p_end, trapezoid with v_max = 0.417 m/s and t_a = 0.54 s (T = 2.70 s).
inline Trajectory paper_trajectory() {
  return Trajectory::trapezoid_line(kPaperStart, kPaperEnd, 0.417, TrapezoidTiming{0.54, 0.0});
}

/// P_p = [0, 110 sin(4 pi t), 0] N (the reading of models.md sec. 5).
inline Disturbance paper_disturbance() {
  return Disturbance::sinusoid(Vec3(0, 110, 0), Vec3(0, 2, 0));
}

inline SimulationSettings paper_settings() {
  SimulationSettings s;
  // zeta = (L_v + K_lv) / (2 sqrt(K_lp G_v)) ~ 0.5: the seed calls its responses oscillatory
  s.controller.kp = Vec3::Constant(400.0);
  s.controller.kv = Vec3::Constant(2.0);
  s.controller.period = 1e-3;
  s.integrator.step = 2.5e-4;
  s.duration = 3.5;
  s.output_period = 1e-3;
  return s;
}

}  // namespace cdpr::test
