# A CPR-ACM task on IPAnema 1 (a rigid body on 8 winches): the general plant (tests/choose_general_test.cpp has the same task).
schema_version: 1
task: ipanema1-test
model: ipanema1
payload_mass: [20, 30]
workspace:
  min: [1.0, 0.5, -1.5]
  max: [3.0, 2.5, -0.5]
min_fraction: 0.5
v_max: 0.25
a_max: 0.5
disturbance:
  amplitude: [0, 20, 0]
  frequency: [0, 2, 0]
supply_voltage: 48
drums:
  - {radius: 0.025, inertia: 1.0e-3}
  - {radius: 0.05, inertia: 2.0e-3}
candidates:
  motors: [maxon-RE65-250W-48V-353297, maxon-RE40-150W-48V-148877]
  gearboxes: [maxon-GP81A-25-110410, maxon-GP81A-14-110409, maxon-GP52C-43-223089]
  direct_drive: false
duty:
  waypoints: [[2.0, 1.5, -1.0], [2.4, 1.8, -0.8], [2.0, 1.5, -1.0]]
  dwell_time: 0.2
control:
  bandwidth: 8.0
  damping: 1.0
  period: 1.0e-3
  step: 5.0e-4
resolution: 5
