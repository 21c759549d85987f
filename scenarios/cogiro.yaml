# CoGiRo (models/cogiro.yaml: 8 suspended cables, 6-DOF platform of 91 kg) on real catalogue
# drives, under computed-torque control in pose space with the exact tension distribution
# (issue 11). Chosen here [A]: the move (2 m along x, 1 m along y, 0.5 m up from the reference
# pose at 0.25 m/s), the 50 N gust along y, the gains (pose_kp 900 1/s^2, pose_kv 60 1/s: a
# critically damped 30 rad/s error response), control period and drum inertia. No motor or
# drum data of CoGiRo were found (the model's 0.1 m drums are [A] too). Drives: maxon RE 65 48 V
# (353297) on a maxon GP 81 A 25:1 gearhead (110410), manufacturer data
# (data/actuator-catalogue.yaml), and a 4:1 belt [A]. Sizing, by hand from those data: at the
# reference each cable holds about 330 N (91 kg on 8 cables at about 20 degrees below the
# horizontal), 33 N m on a 0.1 m drum, 0.44 N m at the motor through 100:1 at the gearhead's
# 75 % (the motor's continuous 0.80 N m), 8 N m at the gearhead's output (60 N m continuous);
# 0.25 m/s of rope is 250 rad/s at the gearhead's input (3000 rpm = 314 rad/s). A 3:1 belt at
# 0.3 m/s ran winch W5's RMS current to 1.05 of its 6.8 A rating (the move goes towards W5 and
# W6); summary.json's limits say whether the run stays inside every rating. Units: SI.
schema_version: 1
name: cogiro
description: "CoGiRo, 8 suspended cables: computed-torque move with tension distribution on maxon RE 65 + GP 81 A drives"
model: cogiro
actuators:
  motor: maxon-RE65-250W-48V-353297   # 250 W, 48 V; maxon page copy, Version 2019
  gearbox: maxon-GP81A-25-110410     # 1701/68 = 25.0147:1, 60 / 90 N m
  gear_ratio: 100.0588               # gearhead x 4:1 belt [A]
  drum_inertia: 5.0e-3        # [kg m^2] [A] a steel drum of 0.1 m radius
trajectory:
  type: trapezoid_line
  start: [7.55, 5.55, -3.5]   # [m] the model's reference position
  end: [9.55, 6.55, -3.0]     # [m] [A]
  v_max: 0.25                 # [m/s] [A]
  accel_time: 0.6             # [s] [A]
disturbance:
  type: sinusoid              # [A] a gust along y
  amplitude: [0, 50, 0]       # [N]
  frequency: [0, 1, 0]        # [Hz]
controller:
  law: computed_torque        # pose-space computed torque with tension distribution
  pose_kp: 900                # [1/s^2] [A]
  pose_kv: 60                 # [1/s] [A]
  period: 1.0e-3              # [s] 1 kHz control, zero-order hold
integrator:
  method: rk4
  step: 5.0e-4                # [s]
duration: auto
output:
  period: 1.0e-3              # [s]
