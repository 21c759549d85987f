# sweep-choose-task.yaml with an RK4 step of 1e-12 s: every duty run takes 1.9e12 steps, so choose
# refuses it without --yes (tests/cli/choose.cmake). From: the nominal-power study
# (tasks/nominal-power-study.yaml, where its figures are sourced) cut to one motor, one drum, a
# 3^3 grid and a short duty move, 6 candidates in about 0.3 s.
schema_version: 1
task: tiny-step-choice
description: "the nominal-power study cut small: RE 40 on one drum"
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
candidates:
  motors: [maxon-RE40-150W-48V-148877]
  gearboxes: all                # only those the catalogue lists with each motor
  direct_drive: true
duty:                           # a representative move across the box and back, 0.2 s stops
  waypoints: [[1.0, 0.8, -0.9], [1.2, 0.9, -0.8]]
  dwell_time: 0.2               # [s]
control:                        # the same closed-loop specification for every candidate
  bandwidth: 4.0                # [Hz] natural frequency of each drive with the carrier on its drum
  damping: 0.8                  # [-]
  period: 1.0e-3                # [s]
  step: 1.0e-12                  # [s] RK4
resolution: 3                   # workspace grid points per axis over the frame box
