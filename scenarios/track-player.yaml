# A cable camera following a player (issue 14, docs/tracking.md): CPR-A with the catalogue drives
# of cpr-a-maxon, the online generator of cdprsim track in the closed loop. Units: SI.
# [A] chosen here: the player's speeds and turns (seeded), the camera height and offset, the
#     motion and gimbal limits; gains, control period and drives as cpr-a-maxon.
schema_version: 1
name: track-player
description: "CPR-A camera following a player (seeded random runs), jerk-limited online reference"
model: cpr-a
actuators:
  motor: maxon-RE65-250W-48V-353297   # 250 W, 48 V; maxon page copy, Version 2019
  gearbox: maxon-GP81A-25-110410     # 1701/68 = 25.0147:1, 60 / 90 N m
  gear_ratio: 50.0294                # gearhead x 2:1 belt [A]
  drum_inertia: 2.0e-3        # [kg m^2] [A]
  neglect_inductance: true
tracking:
  object:
    type: player              # runs straight, turns after a random time, bounces off the edges
    seed: 7
    speed: [0.1, 0.6]         # [m/s] min, max: faster than v_max (per axis) at times
    turn_time: [0.8, 2.5]     # [s] between direction changes
    duration: 20              # [s]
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
