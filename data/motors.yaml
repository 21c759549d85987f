# cdprsim motor and gearbox catalogue (schema_version 1).
#
# Units: SI throughout, as in docs/conventions.md.
#   armature_resistance  ohm        terminal resistance (phase-phase for brushless motors)
#   armature_inductance  H          terminal inductance
#   torque_constant      N m/A      C_M   (datasheet mNm/A / 1000)
#   back_emf_constant    V s/rad    C_E = 60 / (2 pi k_n), k_n = speed constant [rpm/V];
#                                   or a back-EMF constant in mV/rpm times 60 / (2 pi 1000)
#   rotor_inertia        kg m^2     datasheet g cm^2 * 1e-7
#   viscous_friction     N m s/rad  datasheet mNm/rpm * 60 / (2 pi 1000)
#   voltage_max          V          nominal (supply) voltage
#   current_max          A          amplifier current limit of the model (the current is held
#                                   below it); entries below set it to the max. continuous
#                                   current unless `source` says otherwise
#   current_nominal, current_peak         A      motor ratings: max. continuous, peak (stall)
#   torque_nominal, torque_peak           N m    the same as torques (used where no current)
#   speed_max                             rad/s  max. permissible motor speed (rpm * pi / 30)
#   gearbox torque_rated, torque_repeated_peak, torque_momentary   N m at the output
#   gearbox input_speed_max, input_speed_rated                     rad/s at the input
# Ratings are optional: one that no source gives is left out (no limit is checked), never 0.
#
# This file holds the paper's named drives (Heinzmann SL100F, Harmonic Drive HFUC-14-50) and a
# few others without a manufacturer datasheet copy. Sourced manufacturer data (maxon, Beckhoff)
# are in data/actuator-catalogue.yaml, in the manufacturers' units; models and scenarios name
# entries of both files by id (docs/model-format.md sec. 5).
#   gearbox ratio        -          motor angle / output angle; a belt stage is NOT included
#   gearbox inertia      kg m^2     referred to the input (motor) shaft
#   gearbox efficiency   (0, 1]     one constant value; real gearboxes vary with speed,
#                                   load and temperature. How it acts is the scenario's
#                                   actuators.gear_efficiency: passive (default: eta while
#                                   the motor drives, 1/eta while the load drives),
#                                   constant (eta both ways, seed-literal) or ideal (1)
#
# In SI units the torque constant [N m/A] and the back-EMF constant [V s/rad] of a DC motor
# are the same number. Each motor below gives both as read from its source and notes how
# closely they agree. The energy ledger closes for any of them: the gear loss and the
# (k_e - k_t) i q' of constants that differ are booked as dissipation (docs/dynamics.md sec. 6).
#
# Status labels used in `source`:
#   PLACEHOLDER   invented for tests; not data for any real product.
#   found         read in a public text during this work (the text is named). Unless it says
#                 otherwise, that text is a secondary copy, not the manufacturer's own PDF.
#   recalled      from memory of the manufacturer's catalogue; not checked. Verify before use.
#   chosen        a value picked inside a stated range, e.g. an efficiency.
# Optional figures that no source gave are left out; they are not set to zero.

schema_version: 1

motors:
  # PLACEHOLDER for tests only: these are NOT datasheet figures. The seed names this motor
  # (Heinzmann SL100F), but no datasheet was found (models.md sec. 5). The numbers are a
  # plausible ~140 W, 24 V permanent-magnet DC motor. No current limit is given, and no
  # rating (nominal or peak current or torque, max. speed): with no sourced figure the current,
  # speed and thermal checks of a run report "no limit" for this motor.
  heinzmann-sl100f:
    armature_resistance: 0.6
    armature_inductance: 0.5e-3
    torque_constant: 0.055
    back_emf_constant: 0.055
    rotor_inertia: 1.0e-4
    viscous_friction: 1.0e-5
    voltage_max: 24.0
    name: "Heinzmann SL100F (PLACEHOLDER figures)"
    source: >-
      PLACEHOLDER for tests only, not datasheet data: every figure comes from the placeholder
      set in models.md sec. 5 [A] (24 V, R_a 0.6 ohm, L_a 0.5 mH, C_M = C_E = 0.055,
      J_r 1e-4 kg m^2, B 1e-5 N m s/rad). No Heinzmann SL100F datasheet was found.

  # maxon RE 40, 40 mm, graphite brushes, 150 W, 24 V winding, order no. 148877.
  # Note: the sourced maxon page copy (data/actuator-catalogue.yaml) gives order no. 148877 as
  # the 48 V winding and 148867 as the 24 V one (maxon-RE40-150W-24V-148867: R 0.299 ohm,
  # J 142 g cm^2, nominal 6 A): prefer that entry; this one is kept for files that name it.
  maxon-re40-148877:
    armature_resistance: 0.316
    armature_inductance: 0.08e-3
    torque_constant: 0.0302
    back_emf_constant: 0.03012
    rotor_inertia: 1.34e-5
    voltage_max: 24.0
    current_max: 5.8
    name: "maxon RE 40 148877 (24 V, 150 W)"
    source: >-
      maxon motor catalogue, RE 40 150 W, order no. 148877; catalogue edition unknown.
      Found in a public Octave/MATLAB motor-model script that quotes the datasheet, not in
      maxon's own PDF: nominal voltage 24 V, terminal resistance 0.316 ohm, terminal
      inductance 0.08 mH, torque constant 30.2 mNm/A, speed constant 317 rpm/V (gives
      C_E = 0.03012 V s/rad, 0.3 % below C_M), rotor inertia 134 g cm^2. My memory of later
      editions is R = 0.299 ohm and J = 142 g cm^2 (recalled, verify which edition applies).
      current_max 5.8 A = max. continuous (nominal) current: recalled, verify.

  # maxon RE 30, 30 mm, graphite brushes, 60 W, 24 V winding, order no. 310007.
  maxon-re30-310007:
    armature_resistance: 0.611
    armature_inductance: 0.119e-3
    torque_constant: 0.0259
    back_emf_constant: 0.02588
    rotor_inertia: 3.35e-6
    voltage_max: 24.0
    current_max: 3.4
    name: "maxon RE 30 310007 (24 V, 60 W)"
    source: >-
      maxon motor catalogue, RE 30 60 W, order no. 310007; edition unknown. Every figure is
      recalled, verify: nominal voltage 24 V, terminal resistance 0.611 ohm, terminal
      inductance 0.119 mH, torque constant 25.9 mNm/A, speed constant 369 rpm/V (gives
      C_E = 0.02588 V s/rad, within 0.1 % of C_M), rotor inertia 33.5 g cm^2,
      max. continuous current about 3.4 A. Searches of the stored pages, docs and code found
      no copy of this datasheet.

  # maxon RE 25, 25 mm, graphite brushes, 20 W, 24 V winding, order no. 118752.
  maxon-re25-118752:
    armature_resistance: 2.32
    armature_inductance: 0.24e-3
    torque_constant: 0.0234
    back_emf_constant: 0.02346
    rotor_inertia: 1.03e-6
    voltage_max: 24.0
    current_max: 1.2
    name: "maxon RE 25 118752 (24 V, 20 W)"
    source: >-
      maxon motor catalogue, RE 25 20 W, order no. 118752; catalogue edition unknown.
      Found in the same public Octave/MATLAB script as the RE 40 entry, which quotes the
      datasheet (not maxon's own PDF): nominal voltage 24 V, terminal resistance 2.32 ohm,
      terminal inductance 0.24 mH, torque constant 23.4 mNm/A, speed constant 407 rpm/V
      (gives C_E = 0.02346 V s/rad, 0.3 % above C_M), rotor inertia 10.3 g cm^2.
      current_max 1.2 A = max. continuous current: recalled, verify.

  # FAULHABER brushless DC-servomotor 3564 K 024 B (24 V). It needs a block-commutating
  # (six-step) drive and is then modelled as a DC motor using its phase-phase figures.
  faulhaber-3564k024b:
    armature_resistance: 1.2
    armature_inductance: 0.194e-3
    torque_constant: 0.02012
    back_emf_constant: 0.02012
    rotor_inertia: 3.4e-6
    viscous_friction: 2.3e-6
    voltage_max: 24.0
    current_max: 2.5
    name: "FAULHABER 3564 K 024 B (brushless, 24 V)"
    source: >-
      FAULHABER datasheet "Brushless DC-Servomotors 47,1 mNm, Series 3564 ... B", column
      024 B; edition unknown. Found in a public copy (paperzz.com doc 7763922): nominal
      voltage 24 V, terminal resistance phase-phase 1.2 ohm, terminal inductance
      phase-phase 194 uH, torque constant 20.12 mNm/A, back-EMF constant 2.107 mV/rpm
      (= 0.02012 V s/rad, equal to C_M to 4 digits; speed constant 475 rpm/V agrees), rotor
      inertia 34 g cm^2, dynamic friction torque 2.4e-4 mNm/rpm (= 2.3e-6 N m s/rad).
      current_max 2.5 A is the datasheet's recommended continuous current Ie max (given at
      22 000 rpm, with thermal resistance Rth2 reduced by 55 %). Found, not recalled.

gearboxes:
  # Harmonic Drive HFUC-2A cup-type component sets. Efficiency is not a single catalogue
  # number: it varies with input speed, load torque and temperature. 0.7 is chosen inside the
  # 65-80 % range models.md sec. 5 gives for HFUC-14, and used for the other sizes too.
  # No sourced figure exists for any HFUC size: data/actuator-catalogue.yaml found catalogue
  # copies whose rating tables were not reachable. The HFUC-14-50 ratings below are the recalled
  # ones of models.md sec. 5 [R] (verify); HFUC-17-50 and HFUC-20-80 have none.
  hfuc-14-50:
    ratio: 50.0
    inertia: 0.033e-4
    efficiency: 0.7
    torque_rated: 5.4            # [N m] at 2000 rpm input
    torque_repeated_peak: 18.0   # [N m]
    torque_momentary: 35.0       # [N m]
    input_speed_max: 890.118     # [rad/s] = 8500 rpm
    input_speed_rated: 366.519   # [rad/s] = 3500 rpm, max. average input speed
    name: "Harmonic Drive HFUC-14-50-2A-GR"
    source: >-
      Harmonic Drive CSF/HFUC-2A component-set catalogue, edition unknown; recalled
      catalogue data, verify (models.md sec. 5 [R]): ratio 50, input moment of inertia
      0.033e-4 kg m^2, rated torque 5.4 N m (2000 rpm input), repeated peak torque 18 N m,
      momentary peak torque 35 N m, max. input speed 8500 rpm, max. average input speed
      3500 rpm (limit for average torque 6.9 N m, not used). Efficiency 0.7 chosen inside
      the recalled 65-80 % range. The seed's drive adds a belt stage, not included here:
      multiply the ratio by the belt ratio.

  hfuc-17-50:
    ratio: 50.0
    inertia: 0.079e-4
    efficiency: 0.7
    name: "Harmonic Drive HFUC-17-50-2A-GR"
    source: >-
      Harmonic Drive CSF/HFUC-2A component-set catalogue, edition unknown. Input moment of
      inertia 0.079e-4 kg m^2: recalled, verify. Ratio 50 comes from the type code.
      Efficiency 0.7 chosen (assumed to fall in the same 65-80 % range as size 14).

  hfuc-20-80:
    ratio: 80.0
    inertia: 0.193e-4
    efficiency: 0.7
    name: "Harmonic Drive HFUC-20-80-2A-GR"
    source: >-
      Harmonic Drive CSF/HFUC-2A component-set catalogue, edition unknown. Input moment of
      inertia 0.193e-4 kg m^2: recalled, verify. Ratio 80 comes from the type code.
      Efficiency 0.7 chosen; at ratio 80 the catalogue curves run a few percent below
      ratio 50 (recalled, verify).

  maxon-gp42c-43:
    ratio: 43.0
    inertia: 1.5e-6
    efficiency: 0.72
    name: "maxon planetary gearhead GP 42 C, 3-stage, 43:1"
    source: >-
      maxon motor catalogue, GP 42 C (42 mm, ceramic version); edition and order number
      unknown. All figures recalled, verify; the sourced entry maxon-GP42C-43-203120 of
      data/actuator-catalogue.yaml supersedes them. Ratio 43 is the nominal value; the
      catalogue lists an exact fraction close to it. Mass inertia 15 g cm^2 at the input.
      Efficiency 0.72 is the catalogue's max. efficiency for 3 stages, so the real value
      under load is lower. maxon lists it as a combination for the RE 40 (recalled).
