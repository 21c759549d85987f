# A tracking scenario with a zero acceleration limit on y (tests/cli: located error, exit 2).
schema_version: 1
name: track-bad
model: cpr-a
actuators:
  coefficients: {gv: 0.057, lv: 2.755, sv: 0.02, voltage_max: 48}
tracking:
  object: {type: vehicle, corners: [[1.0, 0.8], [1.6, 0.8]], speed: 0.3, duration: 3}
  placement: {height: -0.5, margin: 0.5}
  limits:
    v_max: 0.4
    a_max: [1.0, 0.0, 1.0]
    j_max: 5
  gimbal: {rate_max: 3, accel_max: 20, jerk_max: 200}
controller: {kp: 400, kv: 2, period: 1.0e-3}
integrator: {method: rk4, step: 5.0e-4}
duration: auto
