# tests/cli: the report of a tracking folder (fixture of report.browser_track). track-player
# (scenarios/track-player.yaml) for 6 s on the seed's placeholder drives, whose sources hold no
# web address (a report holds none). Units: SI.
schema_version: 1
name: track-report
description: "track-player on the seed's drives for the report tests (no catalogue web addresses)"
model: cpr-a
actuators:
  motor: heinzmann-sl100f     # PLACEHOLDER figures, as scenarios/cpr-a.yaml
  gearbox: hfuc-14-50
  drum_inertia: 2.0e-3        # [kg m^2]
  neglect_inductance: true
tracking:
  object:
    type: player              # runs straight, turns after a random time, bounces off the edges
    seed: 7
    speed: [0.1, 0.6]         # [m/s] min, max: faster than v_max (per axis) at times
    turn_time: [0.8, 2.5]     # [s] between direction changes
    duration: 6               # [s]
  floor_z: -1.5               # [m] the lowest plane of the 2.6 x 2.0 x 1.5 m frame
  placement:
    height: -0.6              # [m] carrier z
    offset: [0, -0.35]        # [m] behind the player in y: the camera views at about 21 deg
    margin: 0.5               # [m] the frame box shrunk by it: where CPR-A keeps every rope taut
  limits:
    v_max: 0.5                # [m/s] per axis
    a_max: 1.0                # [m/s^2]
    j_max: 5.0                # [m/s^3]
  gimbal:
    rate_max: 3.0             # [rad/s] pan and tilt
    accel_max: 20.0            # [rad/s^2]
    jerk_max: 200.0            # [rad/s^3]
controller:
  kp: 400                     # [V/rad] as cpr-a
  kv: 2                       # [V s/rad]
  feedforward: false
  period: 1.0e-3              # [s] 1 kHz: one replan per tick
integrator:
  method: rk4
  step: 5.0e-4                # [s]
duration: auto                # [s] the object's 20 s + 0.8 s
output:
  period: 1.0e-2              # [s]
