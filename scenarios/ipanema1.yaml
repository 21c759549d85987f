# IPAnema 1 (models/ipanema1.yaml, 8 cables, 6-DOF) on real catalogue drives, under computed-torque
# control in pose space with the exact tension distribution (issue 11). Chosen here [A]: the move
# (0.6 m right, 0.4 m back, 0.3 m up from the reference pose at 0.25 m/s), the wind-like 20 N
# disturbance, the gains (pose_kp 2500 1/s^2, pose_kv 100 1/s: a critically damped 50 rad/s
# error response), control period and drum inertia. Drives: maxon RE 65 48 V (353297) on a maxon
# GP 81 A 25:1 gearhead (110410), manufacturer data (data/actuator-catalogue.yaml), and a 2:1
# belt [A] on the model's 0.05 m drums [A]: the belt and the speed keep every motor and gearhead
# inside its ratings, the RMS (thermal) load included (summary.json limits). Units: SI.
schema_version: 1
name: ipanema1
description: "IPAnema 1, 8 cables: computed-torque move with tension distribution on maxon RE 65 + GP 81 A drives"
model: ipanema1
actuators:
  motor: maxon-RE65-250W-48V-353297   # 250 W, 48 V; maxon page copy, Version 2019
  gearbox: maxon-GP81A-25-110410     # 1701/68 = 25.0147:1, 60 / 90 N m
  gear_ratio: 50.0294                # gearhead x 2:1 belt [A]
  drum_inertia: 2.0e-3        # [kg m^2] [A]
trajectory:
  type: trapezoid_line
  start: [2.0, 1.5, -1.0]     # [m] the model's reference position
  end: [2.6, 1.9, -0.7]       # [m] [A]
  v_max: 0.25                 # [m/s] [A]
  accel_time: 0.5             # [s] [A]
disturbance:
  type: sinusoid              # [A] a gust along y
  amplitude: [0, 20, 0]       # [N]
  frequency: [0, 2, 0]        # [Hz]
controller:
  law: computed_torque        # pose-space computed torque with tension distribution
  pose_kp: 2500               # [1/s^2] [A]
  pose_kv: 100                # [1/s] [A]
  period: 1.0e-3              # [s] 1 kHz control, zero-order hold
integrator:
  method: rk4
  step: 5.0e-4                # [s]
duration: auto
output:
  period: 1.0e-3              # [s]
