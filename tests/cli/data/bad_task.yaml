schema_version: 1
task: bad
model: cpr-a
v_maxx: 0.4
a_max: 1.0
payload_mass: [10, 12]
workspace: as_much_as_possible
supply_voltage: 48
drums: [{radius: 0.05, inertia: 1.0e-3}]
duty: {waypoints: [[1.0, 0.8, -0.8], [1.6, 1.2, -0.6]]}
