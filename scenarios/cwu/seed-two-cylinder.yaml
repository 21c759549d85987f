# The seed's CWUSOFT case (sec. 3.6-3.7, Figs. 24-31): a 0.064 kg load lifted from y = -0.815 m to
# -0.335 m in 8.2 s (trapezoidal speed, max 0.063 m/s) by a two-cylinder winch, R_i0 = 0.0136 m,
# R~_i0 = 0.014 m, pulley a = 0.147 m, b = 0.045 m, driven by a 12 V DC motor under PD control.
# Geometry as cwusoft_seed_case() (cwu_kinematics.hpp): rope d = 2 (R~_i0 - R_i0) = 0.8 mm [I],
# 8 layers [A], start in the con sector of layer 1 (R = 14.8 mm) at the phase that ends the con
# sector at t = 0.48 s: initial_phase = pi - rise(0.48 s) / R = pi - 0.0124920 / 0.0148 [I].
schema_version: 1
name: seed-two-cylinder
description: >-
  Seed CWUSOFT case: two-cylinder winch lifting 0.064 kg by 0.48 m in 8.2 s, 12 V DC motor
  (PLACEHOLDER figures), PD control on the winding angle.
winch:
  type: two_cylinder
  small_radius: 0.0136
  large_radius: 0.014
  rope_diameter: 0.0008
  layers: 8
  initial_layer: 1
  initial_phase: 2.2974987235942232
  pulley: {a: 0.147, b: 0.045, branch: minus}   # gamma falls while winding (seed Fig. 28)
load:
  mass: 0.064
trajectory:
  type: trapezoid_line
  start_y: -0.815
  end_y: -0.335
  v_max: 0.063
  duration: 8.2
form: exact   # theta' = y'/R (the default); physical, seed_literal: labelled variants
actuator:
  motor:
    name: "12 V 20 W geared DC motor (PLACEHOLDER figures)"
    armature_resistance: 2.0
    armature_inductance: 0.5e-3
    torque_constant: 0.02
    back_emf_constant: 0.02
    rotor_inertia: 1.5e-6
    viscous_friction: 1.0e-6
    voltage_max: 12.0
    current_max: 1.7
    source: >-
      PLACEHOLDER for tests only, not datasheet data: the seed names only "a 12 V DC motor" of
      about 20 W. Plausible figures for a small 12 V brushed motor: R_a 2 ohm (stall 6 A),
      L_a 0.5 mH, C_M = C_E = 0.02 (no-load ~5700 rpm), J_r 1.5 g cm^2, B 1e-6 N m s/rad,
      1.7 A continuous (~20 W).
  gearbox:
    name: "30:1 spur gearbox (PLACEHOLDER)"
    ratio: 30
    inertia: 0.0
    efficiency: 0.8
    source: PLACEHOLDER, chosen so the 4.2 rad/s drum rate is ~1200 rpm at the motor.
  drum_inertia: 1.0e-5
  neglect_inductance: false
controller:
  kp: 100.0
  kv: 0.8
  feedforward: false
  period: 0.001
integrator:
  step: 1.0e-4
duration: 8.5
output:
  period: 0.01
