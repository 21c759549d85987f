# CPR-A (models/cpr-a.yaml: same frame, carrier, segments, runs and drives) with the seed's
# two-cylinder winch (sec. 3.2, Fig. 19b; models.md sec. 6) on the double drum M3 instead of a
# constant 0.1 m drum. Units: SI.
# [A] drum sizing, chosen here: body radii r1 = 0.0775 m, r2 = 0.079 m, so eps = 1.5 mm and the
#     smooth-winding rope d = 2 eps = 3 mm; 12 layers; the reference pose starts on layer 7 in the
#     middle of a con sector (phase pi/2), where R = r1 + d/2 + 7 d = 0.100 m, the constant drums'
#     radius. The 7.25 turns below the start (4.0 m of rope) and 4.75 above (3.1 m) hold M3's
#     pay-out (up to 3.64 m) and take-up (up to 0.41 m) anywhere in the box; the paper
#     trajectory needs less than a turn. The pulley (rope exit towards the anchor) sits 0.5 m
#     across and 0.3 m above the drum axis (D = 0.583 m > R_max = 0.115 m); branch minus (the
#     default): gamma falls while winding, as in the seed.
# The capstans M1, M2 (differential drives) keep constant 0.1 m drums: a capstan winds one run on
# while paying the other out, so the rope on it stays the same and cannot climb layers (issue 9;
# the loader refuses a differential drive with a variable-radius drum).
schema_version: 1
name: cpr-a-two-cylinder
description: "CPR-A with a two-cylinder double drum M3 (r1 = 77.5 mm, r2 = 79 mm, d = 3 mm; R = 100 mm at p_start)"
frame:
  d: 2.6   # [m] [I]
  s: 2.0   # [m] [I]
  v: 1.5   # [m] [A]
carrier:
  mass: 20.0  # [kg] [A]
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
  - {name: M1, drive: differential, radius: 0.1, runs: {rope1_out: +1, rope1_in: -1}}  # capstan
  - {name: M2, drive: differential, radius: 0.1, runs: {rope2_out: +1, rope2_in: -1}}  # capstan
  - name: M3
    drive: double
    runs: {rope1_in: +1, rope2_in: +1}
    drum:
      type: two_cylinder
      small_radius: 0.0775       # r1 = R_i0 [m] [A]
      large_radius: 0.079       # r2 = R~_i0 [m] [A]
      rope_diameter: 0.003      # d = 2 (r2 - r1) [m]: the only smooth case
      layers: 12                # [A]
      initial_layer: 7          # R = 0.100 m on the con sector at p_start [A]
      initial_phase: 1.5707963267948966   # mid con sector [rad] [A]
      pulley: {a: 0.5, b: 0.3}  # [m] [A]
reference_position: [1.6, 1.3, -0.5]   # [m] p_start
moment_mapping: exact
