# Greenhouse carrier (seed sec. 1, ref. [16]; issue 11 "The greenhouse case"): the CPR-A robot of
# models/cpr-a.yaml (frame, anchors, segments, runs, winches, reference position, 20 kg) carrying
# a camera and a light diffuser for monitoring plants. Ref. [16] states only that the carrier's
# hanging point and centre of mass do not coincide, so that position and orientation deviate
# during motion; every figure of the carrier below is [A] assumed here (no published value found).
#
# The carrier is a rigid body hanging from ONE point A: all four rope segments end at A (every
# attachment [0, 0, 0]), so the cables hold the position of A (3 DOF) and exert no moment about
# it. The body is a spherical pendulum about A: gravity restores the tilt (the centre of mass
# settles straight below A), and the yaw about the vertical through A is neutral (nothing
# restores it). cdprsim accepts such a carrier because its centre of mass lies off A
# (model-format.md sec. 2.2); `cdprsim ik` and `fk` give the static hanging pose.
# Tags: [S] stated in the seed, [I] inferred, [A] assumed here (with the reason). Units: SI.
schema_version: 1
name: greenhouse
description: "CPR-A with a camera + diffuser carrier hanging from one point A, centre of mass below and beside it"
frame:
  d: 2.6   # [m] [I] as cpr-a
  s: 2.0   # [m] [I] as cpr-a
  v: 1.5   # [m] [A] as cpr-a
carrier:
  mass: 20.0   # [kg] [A] as cpr-a (camera + diffuser + bracket)
  center_of_mass: [0.06, 0.0, -0.25]   # [m] [A] in the carrier frame, relative to A: 0.25 m below
                                       # the hook and 0.06 m beside it (the camera sits off-centre
                                       # under the diffuser); |c| = 0.2571 m
  inertia:   # [kg m^2] [A] about the centre of mass: a uniform solid box of 20 kg, 0.40 m (x) by
             # 0.30 m (y) by 0.25 m (z), axes along the carrier frame; I = m/12 (b^2 + c^2) etc.:
    xx: 0.2541667   # 20/12 (0.30^2 + 0.25^2) = 1.66667 * 0.1525 = 0.25417
    yy: 0.3708333   # 20/12 (0.40^2 + 0.25^2) = 1.66667 * 0.2225 = 0.37083
    zz: 0.4166667   # 20/12 (0.40^2 + 0.30^2) = 1.66667 * 0.2500 = 0.41667
    xy: 0.0         # box axes are principal axes: no products
    xz: 0.0
    yz: 0.0
  attachments:   # [m] [A] every rope ends at the hanging point A (one hook)
    k: [0.0, 0.0, 0.0]
    h: [0.0, 0.0, 0.0]
    m: [0.0, 0.0, 0.0]
    n: [0.0, 0.0, 0.0]
segments:        # as cpr-a
  k: {anchor: k}
  h: {anchor: h}
  m: {anchor: m}
  n: {anchor: n}
runs:            # as cpr-a: each direction passed by one rope 1 and one rope 2 run
  rope1_out: [k, n]
  rope1_in: [h, m]
  rope2_out: [k, h]
  rope2_in: [n, m]
winches:         # as cpr-a
  - {name: M1, drive: differential, radius: 0.1, runs: {rope1_out: +1, rope1_in: -1}}
  - {name: M2, drive: differential, radius: 0.1, runs: {rope2_out: +1, rope2_in: -1}}
  - {name: M3, drive: double, radius: 0.1, runs: {rope1_in: +1, rope2_in: +1}}
reference_position: [1.6, 1.3, -0.5]   # [m] [S] p_start, as cpr-a (position of A)
# [I] the hanging rest orientation: R c straight down needs a pitch ry = atan(0.06 / 0.25)
# = 0.2355449807 rad (13.50 deg) about y; roll 0, yaw 0 [A] (the neutral yaw is chosen)
reference_orientation: [0.0, 0.2355449807, 0.0]
moment_mapping: exact   # as cpr-a
