# Test data (tests/cli/workspace.cmake): models/ipanema1.yaml with a motor and gearbox on every
# winch, so that `cdprsim workspace` judges the drives the model declares without a scenario.
# The motor and gearbox are the PLACEHOLDER figures of docs/examples/annotated-model.yaml
# (models.md sec. 5), not a datasheet. The rest is models/ipanema1.yaml unchanged.
# IPAnema 1: 6-DOF fully constrained cable-driven parallel robot of Fraunhofer IPA (Pott et al.,
# "IPAnema: a family of cable-driven parallel robots for industrial applications", in Cable-Driven
# Parallel Robots, Mechanisms and Machine Science vol. 12, Springer 2013, pp. 119-134): 8 cables,
# four from the top corners and four from the bottom corners of the frame to a small platform.
#
# Source of the figures: the IPAnema 1 model of CASPR, the open cable-robot library of Lau et al.
# (github.com/darwinlau/CASPR, data/model_config/models/SCDM/spatial_manipulators/IPAnema_1/,
# IPAnema_1_cables.xml cable set "original" at commit 16386930a0f95802e950482addfd6d6f95cd78d5 and
# IPAnema_1_bodies.xml at commit 0db1b8b7fd9be9a2526cb92e307cfdafebc0945f). That folder cites no
# publication for its numbers; CASPR's IPAnema_2 folder cites Pott et al. 2013. The numbers are
# taken as facts, not the file.
# Tags: [S] stated in that source, [I] inferred from it, [A] assumed here (with the reason).
#
# Frame translation: CASPR's world frame has its origin at the centre of the floor, z up, the frame
# spanning x in [-2, 2], y in [-1.5, 1.5], z in [0, 2] m. cdprsim's origin is a top corner with
# z up and the box [0,d] x [0,s] x [-v,0], so every world point moves by (+2, +1.5, -2) m:
# (x', y', z') = (x + 2, y + 1.5, z - 2). Axes keep their directions; the carrier frame and the
# attachment points (relative to the platform point A) are unchanged.
# Units: SI (m, kg, rad, N).
schema_version: 1
name: ipanema1
description: "IPAnema 1 (Fraunhofer IPA): 8 cables, fully constrained, 6-DOF platform; geometry after CASPR's model"
frame:
  d: 4.0   # [m] [S] CASPR anchors span x in [-2, 2]
  s: 3.0   # [m] [S] y in [-1.5, 1.5]
  v: 2.0   # [m] [S] top anchors at z = 2, bottom anchors at z = 0 (the floor)
  anchors:                 # [m] in cdprsim's frame; CASPR's point in the comment [S]
    a1: [0.0, 3.0, 0.0]    # top    (-2.0,  1.5, 2.0)
    a2: [4.0, 3.0, 0.0]    # top    ( 2.0,  1.5, 2.0)
    a3: [4.0, 0.0, 0.0]    # top    ( 2.0, -1.5, 2.0)
    a4: [0.0, 0.0, 0.0]    # top    (-2.0, -1.5, 2.0)
    a5: [0.0, 3.0, -2.0]   # bottom (-2.0,  1.5, 0.0)
    a6: [4.0, 3.0, -2.0]   # bottom ( 2.0,  1.5, 0.0)
    a7: [4.0, 0.0, -2.0]   # bottom ( 2.0, -1.5, 0.0)
    a8: [0.0, 0.0, -2.0]   # bottom (-2.0, -1.5, 0.0)
carrier:
  mass: 25.0                     # [kg] [S] CASPR
  center_of_mass: [0.0, 0.0, 0.0]  # [m] [S] CASPR com_location (at A)
  inertia:                       # [kg m^2] about the centre of mass [S] CASPR (isotropic 14, no
    xx: 14.0                     # products). Large for a 25 kg platform of this size (radius of
    yy: 14.0                     # gyration 0.75 m); kept as the source states it, not a measured
    zz: 14.0                     # IPAnema 1 figure
    xy: 0.0
    xz: 0.0
    yz: 0.0
  attachments:   # [m] attachment points b_j in the carrier frame, relative to A
    # [S] x, y: CASPR puts every cable at a corner (+-0.06, +-0.06) m of the platform, the upper
    # and the lower cable of a corner at the same point (z = 0). [A] z: cdprsim refuses two cables
    # on one point of a rigid body, so the cables of a corner are split 0.06 m apart in z, crossed:
    # the upper cables attach 0.03 m below A and the lower ones 0.03 m above it (a platform
    # 0.12 x 0.12 x 0.06 m with A at its centre); not a sourced height. Uncrossed (upper cables
    # above) the structure matrix is singular at the reference pose (the rotation about y is
    # free there), which cdprsim refuses.
    c1: [-0.06, 0.06, -0.03]
    c2: [0.06, 0.06, -0.03]
    c3: [0.06, -0.06, -0.03]
    c4: [-0.06, -0.06, -0.03]
    c5: [-0.06, 0.06, 0.03]
    c6: [0.06, 0.06, 0.03]
    c7: [0.06, -0.06, 0.03]
    c8: [-0.06, -0.06, 0.03]
segments:        # one per cable, CASPR's cable 1..8 [S]
  c1: {anchor: a1}
  c2: {anchor: a2}
  c3: {anchor: a3}
  c4: {anchor: a4}
  c5: {anchor: a5}
  c6: {anchor: a6}
  c7: {anchor: a7}
  c8: {anchor: a8}
runs:            # each cable is one rope from its own winch [S] (one actuator per cable)
  r1: [c1]
  r2: [c2]
  r3: [c3]
  r4: [c4]
  r5: [c5]
  r6: [c6]
  r7: [c7]
  r8: [c8]
winches:         # radius [m] [A] 0.05: no drum size found in the sources; no motor data found
  - name: W1
    drive: single
    radius: 0.05
    drum_inertia: 2.0e-3   # [kg m^2] [A]
    runs: {r1: +1}
    motor: &placeholder
      name: "SL100F (placeholder figures)"
      armature_resistance: 0.6
      armature_inductance: 0.5e-3
      torque_constant: 0.055
      back_emf_constant: 0.055
      rotor_inertia: 1.0e-4
      viscous_friction: 1.0e-5
      voltage_max: 24.0
      current_max: 10.0
      source: "placeholder for tests, models.md sec. 5 [A]; not a datasheet"
    gearbox: &gear
      name: "HFUC-14-50-2A-GR"
      ratio: 50.0
      inertia: 0.033e-4
      efficiency: 0.7
      source: "recalled catalogue figures, models.md sec. 5 [R]; verify before use"
  - {name: W2, drive: single, radius: 0.05, drum_inertia: 2.0e-3, runs: {r2: +1}, motor: *placeholder, gearbox: *gear}
  - {name: W3, drive: single, radius: 0.05, drum_inertia: 2.0e-3, runs: {r3: +1}, motor: *placeholder, gearbox: *gear}
  - {name: W4, drive: single, radius: 0.05, drum_inertia: 2.0e-3, runs: {r4: +1}, motor: *placeholder, gearbox: *gear}
  - {name: W5, drive: single, radius: 0.05, drum_inertia: 2.0e-3, runs: {r5: +1}, motor: *placeholder, gearbox: *gear}
  - {name: W6, drive: single, radius: 0.05, drum_inertia: 2.0e-3, runs: {r6: +1}, motor: *placeholder, gearbox: *gear}
  - {name: W7, drive: single, radius: 0.05, drum_inertia: 2.0e-3, runs: {r7: +1}, motor: *placeholder, gearbox: *gear}
  - {name: W8, drive: single, radius: 0.05, drum_inertia: 2.0e-3, runs: {r8: +1}, motor: *placeholder, gearbox: *gear}
reference_position: [2.0, 1.5, -1.0]     # [m] [S] CASPR q_initial (0, 0, 1.0), translated
reference_orientation: [0.0, 0.0, 0.0]   # [rad] [S] CASPR q_initial angles (0, 0, 0)
min_tension: 10.0    # [N] [A] CASPR gives 0; a fully constrained robot must keep every cable
                     # taut, so a positive floor is assumed (no published IPAnema 1 figure found)
max_tension: 720.0   # [N] [S] CASPR force_max of every cable
