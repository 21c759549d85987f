# Plain constant-radius drum (R = 14.8 mm, the seed case's first con radius): the baseline.
schema_version: 1
name: cwu-fine
description: "The constant drum, 60 s at 0.1 ms output: 600 001 rows (bounded-memory test)"
winch:
  type: constant
  radius: 0.0148
  pulley: {a: 0.147, b: 0.045}
load: {mass: 0.064}
trajectory: {type: trapezoid_line, start_y: -0.815, end_y: -0.335, v_max: 0.063, duration: 8.2}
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
    source: PLACEHOLDER for tests only (as scenarios/cwu/seed-two-cylinder.yaml), not datasheet data.
  gearbox: {name: "30:1 (PLACEHOLDER)", ratio: 30, efficiency: 0.8, source: PLACEHOLDER}
  drum_inertia: 1.0e-5
controller: {kp: 100.0, kv: 0.8, feedforward: false, period: 1.0e-4}
integrator: {step: 1.0e-4}
duration: 60
output: {period: 1.0e-4}
