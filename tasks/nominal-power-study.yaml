# The multivariable study of the seed (sec. 1): does nominal power decide? Two catalogue motors
# of the same make on the same frame, drums and task: the maxon RE 40 (150 W, 48 V) with every
# gearhead maxon lists for it, and the maxon EC 90 flat (400 W, 30 V), for which maxon's archived
# combination data list no gearhead, so it runs direct. Each is tried on three drums; what
# decides is read from the data in summary.json (docs/choose.md sec. 6). Every motor and gearhead
# figure is manufacturer data (data/actuator-catalogue.yaml). Chosen here [A]: the task (payload,
# box, speed, acceleration, duty path, supply, control bandwidth) and the drums (radius; inertia
# of a steel drum of about that size, not a catalogue figure); the carrier speed and acceleration
# are the seed's (v_max 0.417 m/s reached in 0.54 s, sec. 2.3); min_fraction only decides which
# candidate the folder runs in closed loop: the study compares coverage. Units: SI.
schema_version: 1
task: nominal-power-study
description: "150 W vs 400 W maxon motors on CPR-A: same frame, drums and task"
model: cpr-a                    # the seed's CPR-A frame and routing
payload_mass: [10, 15]          # [kg] suspended mass (carrier + camera): the workspace must hold both ends
workspace:                      # the required volume [m]
  min: [0.75, 0.55, -1.2]
  max: [1.85, 1.45, -0.3]
min_fraction: 0.5               # of the required box's grid points
v_max: 0.417                    # [m/s] carrier speed in any direction (the seed's)
a_max: 0.77                     # [m/s^2] 0.417 / 0.54 (the seed's)
disturbance:                    # wind: a +-30 N box for the workspace, a 2 Hz sine on the duty run
  amplitude: [0, 30, 0]         # [N]
  frequency: [0, 2, 0]          # [Hz]
supply_voltage: 48              # [V] on every motor
ambient_temperature: 25         # [degC]
drums:
  - {radius: 0.03, inertia: 5.0e-4}   # [m], [kg m^2] [A]
  - {radius: 0.05, inertia: 1.0e-3}
  - {radius: 0.1, inertia: 2.0e-3}
candidates:
  motors: [maxon-RE40-150W-48V-148877, maxon-EC90flat-400W-30V-607930]
  gearboxes: all                # only those the catalogue lists with each motor
  direct_drive: true
duty:                           # a representative move across the box and back, 0.2 s stops
  waypoints: [[0.8, 0.6, -1.1], [1.8, 1.4, -0.4], [0.8, 1.4, -0.7], [0.8, 0.6, -1.1]]
  dwell_time: 0.2               # [s]
control:                        # the same closed-loop specification for every candidate
  bandwidth: 4.0                # [Hz] natural frequency of each drive with the carrier on its drum
  damping: 0.8                  # [-]
  period: 1.0e-3                # [s]
  step: 5.0e-4                  # [s] RK4
resolution: 9                   # workspace grid points per axis over the frame box
