# A CPR-A variant whose capstan M1 (differential drive) sits on a two-cylinder drum: refused, a
# capstan's wound rope is constant so it cannot climb layers (for the CLI test).
schema_version: 1
name: differential-drum
frame: {d: 2.6, s: 2.0, v: 1.5}
carrier: {mass: 20.0}
segments:
  k: {anchor: k}
  h: {anchor: h}
  m: {anchor: m}
  n: {anchor: n}
runs:
  rope1_out: [k, n]
  rope1_in: [h, m]
  rope2_out: [k, h]
  rope2_in: [n, m]
winches:
  - name: M1
    drive: differential
    runs: {rope1_out: +1, rope1_in: -1}
    drum: {type: two_cylinder, small_radius: 0.0775, large_radius: 0.079, rope_diameter: 0.003,
           layers: 12, initial_layer: 7, initial_phase: 1.5707963267948966, pulley: {a: 0.5, b: 0.3}}
  - {name: M2, drive: differential, radius: 0.1, runs: {rope2_out: +1, rope2_in: -1}}
  - {name: M3, drive: double, radius: 0.1, runs: {rope1_in: +1, rope2_in: +1}}
reference_position: [1.6, 1.3, -0.5]
