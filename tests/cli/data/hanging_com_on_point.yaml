# A hanging carrier broken in one way for a CLI test (tests/cli/CMakeLists.txt): every rope
# attaches at A and so does the centre of mass, which leaves the orientation undetermined.
schema_version: 1
name: hanging-com-on-point
frame: {d: 2.6, s: 2.0, v: 1.5}
carrier:
  mass: 20.0
  center_of_mass: [0.0, 0.0, 0.0]
  inertia: {xx: 0.25, yy: 0.37, zz: 0.42}
  attachments: {k: [0.0, 0.0, 0.0], h: [0.0, 0.0, 0.0], m: [0.0, 0.0, 0.0], n: [0.0, 0.0, 0.0]}
segments: {k: {anchor: k}, h: {anchor: h}, m: {anchor: m}, n: {anchor: n}}
runs: {r1: [n, k], r2: [h], r3: [m]}
winches:
  - {name: M1, drive: single, radius: 0.1, runs: {r1: +1}}
  - {name: M2, drive: single, radius: 0.1, runs: {r2: +1}}
  - {name: M3, drive: single, radius: 0.1, runs: {r3: +1}}
reference_position: [1.6, 1.3, -0.5]
