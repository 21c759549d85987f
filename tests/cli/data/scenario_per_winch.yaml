# CPR-A on catalogue drives with a different drive on its double drum M3 (actuators.winches):
# M1 and M2 keep the shared RE 65 + GP 81 A with a 2:1 belt, M3 runs an RE 50 on a GP 62 A 35:1
# (its own gearbox: no belt). A warm 40 degC ambient for the winding temperature. Units: SI.
schema_version: 1
name: per-winch
description: "CPR-A, per-winch drives: RE 65 + GP 81 A on M1 and M2, RE 50 + GP 62 A on M3"
model: cpr-a
actuators:
  motor: maxon-RE65-250W-48V-353297
  gearbox: maxon-GP81A-25-110410
  gear_ratio: 50.0294
  drum_inertia: 2.0e-3
  winches:
    M3: {motor: maxon-RE50-200W-48V-578298, gearbox: maxon-GP62A-35-110503}
trajectory:
  type: trapezoid_line
  start: [1.6, 1.3, -0.5]
  end: [1.0, 0.7, -0.2]
  v_max: 0.417
  accel_time: 0.54
disturbance:
  type: sinusoid
  amplitude: [0, 110, 0]
  frequency: [0, 2, 0]
controller:
  kp: 400
  kv: 2
  feedforward: false
  period: 1.0e-3
integrator:
  method: rk4
  step: 5.0e-4
duration: 3.5
output:
  period: 1.0e-3
ambient_temperature: 40
