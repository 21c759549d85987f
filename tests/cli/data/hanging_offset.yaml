# A hanging carrier whose cables meet off A (tests/cli/check_fk_ik.sh): three ropes from three
# top corners to the point b0 = (0, 0, 0.05) m of a rigid body, centre of mass below and beside
# it; ik and fk must give the pose with R (c - b0) straight down, fk the 3-cable equilibrium.
schema_version: 1
name: hanging-offset
frame: {d: 2.6, s: 2.0, v: 1.5}
carrier:
  mass: 10.0
  center_of_mass: [0.03, -0.02, -0.2]
  inertia: {xx: 0.1, yy: 0.12, zz: 0.08}
  attachments: {k: [0.0, 0.0, 0.05], h: [0.0, 0.0, 0.05], n: [0.0, 0.0, 0.05]}
segments: {k: {anchor: k}, h: {anchor: h}, n: {anchor: n}}
runs: {r1: [k], r2: [h], r3: [n]}
winches:
  - {name: M1, drive: single, radius: 0.1, runs: {r1: +1}}
  - {name: M2, drive: single, radius: 0.1, runs: {r2: +1}}
  - {name: M3, drive: single, radius: 0.1, runs: {r3: +1}}
reference_position: [0.8, 0.6, -0.6]
