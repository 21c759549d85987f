# The seed's comparison case (sec. 2.3) on the CPR-A model with real catalogue drives instead of
# the paper's (whose motor figures are PLACEHOLDERS): maxon RE 65 48 V (353297) on a maxon GP 81 A
# 25:1 planetary gearhead (110410), a combination maxon lists, and a 2:1 belt after the gearhead.
# Every figure of motor and gearhead is manufacturer data (data/actuator-catalogue.yaml). Chosen
# here [A]: the belt, so that the run stays within every limit of these drives (docs/validation.md
# sec. 10: peak ratios); gains, control period and drum inertia as in cpr-a, not retuned. Units: SI.
schema_version: 1
name: paper-cpr-a-maxon
description: "Seed sec. 2.3 case on CPR-A with maxon RE 65 + GP 81 A drives (catalogue data)"
model: cpr-a
actuators:
  motor: maxon-RE65-250W-48V-353297   # 250 W, 48 V; maxon page copy, Version 2019
  gearbox: maxon-GP81A-25-110410     # 1701/68 = 25.0147:1, 60 / 90 N m
  gear_ratio: 50.0294                # gearhead x 2:1 belt [A]
  drum_inertia: 2.0e-3        # [kg m^2] [A]
  neglect_inductance: true    # the seed's eq. (5) has no armature inductance
trajectory:
  type: trapezoid_line
  start: [1.6, 1.3, -0.5]     # [m] p_start [S]
  end: [1.0, 0.7, -0.2]       # [m] p_end [S]
  v_max: 0.417                # [m/s] [S]
  accel_time: 0.54            # [s] [A] T - t_a = 2.16 s is fixed by the seed's figures
disturbance:
  type: sinusoid              # P_p = [0, 110 sin(4 pi t), 0] N, models.md's reading [I]
  amplitude: [0, 110, 0]      # [N]
  frequency: [0, 2, 0]        # [Hz]
controller:                   # the seed's local PD law (eq. 22) on every motor
  kp: 400                     # [V/rad] [A] zeta ~ 0.5 with G_v = 0.057, L_v = 2.755
  kv: 2                       # [V s/rad] [A]
  feedforward: false
  period: 1.0e-3              # [s] 1 kHz control, zero-order hold
integrator:
  method: rk4
  step: 5.0e-4                # [s] 2 steps per tick; 0.25 ms changes the path by < 1e-9 m
duration: 3.5                 # [s] the motion ends at 2.70 s; 0.8 s to settle
output:
  period: 1.0e-3              # [s]
