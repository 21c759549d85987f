# The greenhouse case (issue 11; seed sec. 1, ref. [16]): the seed's sec. 2.3 run of
# scenarios/cpr-a.yaml (same trajectory, wind, drives, gains, control period, integrator) on the
# greenhouse carrier of models/greenhouse.yaml, a camera + diffuser body hanging from the
# hanging point A with its centre of mass 0.25 m below and 0.06 m beside it. The controller is
# CPR-A's local PD law on the winch angles, unaware of the swing; the run reports the tilt and
# orientation deviation over time and the camera point's deviation, next to the point-mass run of
# `cdprsim simulate cpr-a`. Units: SI.
schema_version: 1
name: greenhouse
description: "Seed sec. 2.3 case on the greenhouse carrier (CPR-A, centre of mass off the hanging point)"
model: greenhouse
actuators:
  motor: heinzmann-sl100f     # PLACEHOLDER figures (models.md sec. 5)
  gearbox: hfuc-14-50         # ratio 50, recalled catalogue data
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
