# The rigid-body CLI case (scenario_rigid_body.yaml) for 1e9 s: its reference box check, before
# the run, is interrupted by SIGINT (cli.simulate_sigint_in_check_rigid).
# scenario_short.yaml on the 6-DOF rigid body ipanema1 (tests/cli/CMakeLists.txt): simulate runs
# it on the general robot; started at rest away from the reference pose without feedforward, its
# cables go slack, which the run reports (never clamps).
# The rest is scenario_short.yaml's:
# [S] stated in the seed: p_start, p_end, trapezoidal speed with v_max = 0.417 m/s, the wind-like
#     disturbance, the Heinzmann SL100F motor and HFUC-14-50 gearbox.
# [A] chosen here (the seed gives none of them; docs/validation.md): accel time 0.54 s
#     (T = 2.70 s), duration, gains, control period, drum inertia, a 1:1 belt, and the motor's
#     figures, which are PLACEHOLDERS (data/motors.yaml).
schema_version: 1
name: paper-cpr-a
description: "Seed sec. 2.3 case on CPR-A: p_start -> p_end, trapezoid 0.417 m/s, 110 N wind"
model: ipanema1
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
duration: 1e9
output:
  period: 1.0e-3              # [s]
