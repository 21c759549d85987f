# End-to-end CLI cases: each runs the real binary and checks exit code and output (expect.sh).
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
function(cli_case name code pattern)
  add_test(NAME cli.${name} COMMAND bash ${EXPECT} ${code} ${pattern} $<TARGET_FILE:cdprsim> ${ARGN})
endfunction()

cli_case(models 0 "^rscpr$" models)
cli_case(show_yaml 0 "schema_version: 1" show cpr-a)
cli_case(show_json 0 "\"radius\": 0.1" show rfcpr --json)
cli_case(show_file 0 "name: .?cpr-d" show ${PROJECT_SOURCE_DIR}/models/cpr-d.yaml)
cli_case(validate_ok 0 "valid model 'cpr-b'" validate ${PROJECT_SOURCE_DIR}/models/cpr-b.yaml)
cli_case(validate_unknown_key 2 "unknown_key.yaml:5:3: carrier.colour: unknown key" validate ${DATA}/unknown_key.yaml)
cli_case(validate_negative_radius 2 "negative_radius.yaml:17:39: winches\\[1\\].radius: must be > 0" validate ${DATA}/negative_radius.yaml)
cli_case(validate_malformed 2 "malformed.yaml:[0-9]+:[0-9]+: \\(root\\): malformed YAML" validate ${DATA}/malformed.yaml)
cli_case(validate_missing_file 2 "cannot open the file" validate ${DATA}/does-not-exist.yaml)
cli_case(ik_json 0 "\"in_workspace\": true" ik cpr-a --position 1.6 1.3 -0.5 --json)
cli_case(ik_seed_mapping 0 "\"moment_mapping\": \"seed_adapted\"" ik cpr-c --position 1.0 0.7 -0.2 --json --mapping seed_adapted)
cli_case(ik_outside_box 3 "outside the workspace box" ik rscpr --position 3.0 1.0 -0.5)
cli_case(ik_nan 64 "must be finite" ik rscpr --position nan 1.0 -0.5)
cli_case(ik_bad_model_file 2 "negative_radius.yaml:17:39" ik ${DATA}/negative_radius.yaml --position 1 1 -1)
cli_case(ik_unknown_builtin 2 "no built-in model" ik cpr-z --position 1 1 -1)
cli_case(ik_missing_position 64 "position" ik cpr-a)
cli_case(ik_anchor_plane 3 "not below the anchor plane" ik rscpr --position 1.3 1.0 0.0)
cli_case(validate_builtin_name 2 "is a built-in model" validate rfcpr)
cli_case(validate_example 0 "valid model" validate ${PROJECT_SOURCE_DIR}/docs/examples/annotated-model.yaml)
cli_case(fk_json 0 "\"status\": \"converged\"" fk rfcpr --angles 0 0 0 --json)
cli_case(fk_unreachable 4 "no carrier position below the anchors" fk cpr-a --angles -50 -50 -50)
cli_case(fk_outside_box 3 "outside the workspace box" fk rscpr --angles 8 8 8)
cli_case(bad_subcommand 64 "subcommand" frobnicate)

# issue 11: the 6-DOF rigid-body models, and every class of bad rigid-body model at its key
cli_case(models_rigid 0 "^ipanema1$" models)
cli_case(validate_ipanema1 0 "valid model 'ipanema1' \\(6-DOF rigid body, 8 cables, 8 rope runs, 8 winches" validate ${PROJECT_SOURCE_DIR}/models/ipanema1.yaml)
cli_case(validate_cogiro 0 "valid model 'cogiro' \\(6-DOF rigid body, 8 cables, 8 rope runs, 8 winches" validate ${PROJECT_SOURCE_DIR}/models/cogiro.yaml)
cli_case(show_rigid_body 0 "# carrier: rigid body, 6 DOF, mass 25.0 kg. 8 cables" show ipanema1)
cli_case(show_rigid_body_cable 0 "#   c5: a5 \\(0.0000, 3.0000, -2.0000\\) -> \\(-0.0600, 0.0600, 0.0300\\)" show ipanema1)
cli_case(show_rigid_body_json 0 "\"inertia\": \\{" show cogiro --json)
set(RIGID_REFUSED "carrier.inertia: model '[a-z0-9]+' is a 6-DOF rigid-body robot with 8 winches. the 3-DOF core \\(the seed's dynamics, compare, report\\) takes point-mass carriers with 3 winches")
# ik of a rigid body: the general path (apps/cdprsim/general_ik.cpp), contract keys of issue 11
cli_case(ik_rigid_body_position 64 "is a 6-DOF rigid body: give its pose with --pose" ik ipanema1 --position 2 1.5 -1)
cli_case(ik_rigid_body_json 0 "\"structure_matrix\": \\[" ik ipanema1 --json)
cli_case(ik_rigid_body_bounds 0 "tensions \\(exact, bounds \\[100, 5000\\] N\\): feasible" ik cogiro)
cli_case(ik_rigid_body_pose 0 "rx ry rz = \\(0.100000, 0.000000, 0.200000\\) rad" ik ipanema1 --pose 2 1.5 -1 0.1 0 0.2)
cli_case(ik_rigid_body_infeasible 0 "tensions \\(closed_form, bounds \\[10, 720\\] N\\): INFEASIBLE" ik ipanema1 --pose 2 1.5 -1 0.1 0 0.2 --wrench 0 0 0 0 0 5 --method closed_form)
cli_case(ik_rigid_body_outside 3 "the carrier point A lies at \\(9.0000, 1.5000, -1.0000\\) m, outside the frame box" ik ipanema1 --pose 9 1.5 -1 0 0 0)
cli_case(ik_rigid_body_bad_method 64 "method" ik ipanema1 --method lp)
cli_case(ik_point_mass_pose 64 "is a point-mass carrier: give --position" ik cpr-a --pose 1 1 -1 0 0 0)
cli_case(ik_point_mass_no_position 64 "--position X Y Z \\[m\\] is required for point-mass model 'cpr-a'" ik cpr-a)
add_test(NAME cli.ik_rigid_body_balance
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_ik_balance.sh $<TARGET_FILE:cdprsim>)
# fk of a rigid body: cable lengths (or winch angles) to the pose, and its bad input
cli_case(fk_rigid_body_angles 0 "geometric problem: status converged after 0 iterations" fk cogiro --angles 0 0 0 0 0 0 0 0)
cli_case(fk_rigid_body_angle_count 64 "'cogiro' has 8 winches: --angles takes 8 numbers, got 3" fk cogiro --angles 0 0 0)
cli_case(fk_rigid_body_no_input 64 "give either --lengths L1 .. L8 \\[m\\] \\(one per cable\\) or --angles" fk ipanema1)
cli_case(fk_rigid_body_length_count 64 "'ipanema1' has 8 cables \\(c1 c2 c3 c4 c5 c6 c7 c8\\): --lengths takes 8 numbers, got 3" fk ipanema1 --lengths 1 1 1)
cli_case(fk_rigid_body_nan 64 "--lengths must be finite numbers" fk ipanema1 --lengths 2 2 2 2 2 2 2 nan)
cli_case(fk_rigid_body_negative 64 "the length of cable 'c3' must be > 0, got -1 m" fk ipanema1 --lengths 2 2 -1 2 2 2 2 2)
cli_case(fk_rigid_body_unreachable 4 "no pose has these cable lengths \\(stalled" fk ipanema1 --lengths 0.2 0.2 0.2 0.2 0.2 0.2 0.2 0.2)
cli_case(fk_rigid_body_rounded 0 "least-squares pose: the lengths agree with it to" fk ipanema1 --lengths 2.471728 2.768457 2.869640 2.580209 2.385861 2.686289 2.797755 2.506228)
cli_case(fk_rigid_body_rounded_strict 4 "best length residual 1.56e-07 m, --tolerance 1e-09 m" fk ipanema1 --tolerance 1e-9 --lengths 2.471728 2.768457 2.869640 2.580209 2.385861 2.686289 2.797755 2.506228)
cli_case(fk_rigid_body_slack 3 "no pose meets every length. the carrier hangs on the other cables, with cable\\(s\\) 'c8' slack" fk ipanema1 --winch-angles 0 0 0 0 0 0 0 0.1)
cli_case(fk_point_mass_lengths 64 "is a point-mass carrier with 3 winches: give --angles T1 T2 T3" fk cpr-a --lengths 1 1 1 1)
add_test(NAME cli.fk_ik_roundtrip COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_fk_ik.sh $<TARGET_FILE:cdprsim>)
# the hanging greenhouse carrier: accepted (all ropes at A, centre of mass off A), its static pose
cli_case(models_greenhouse 0 "^greenhouse$" models)
cli_case(validate_greenhouse 0 "valid model 'greenhouse' \\(6-DOF rigid body, 4 cables, 4 rope runs, 3 winches" validate ${PROJECT_SOURCE_DIR}/models/greenhouse.yaml)
cli_case(validate_hanging_com_on_point 2 "hanging_com_on_point.yaml:8:3: carrier.center_of_mass: every cable attaches at one point \\(0, 0, 0\\) m and the centre of mass lies on it.*orientation is undetermined.*point mass" validate ${DATA}/hanging_com_on_point.yaml)
cli_case(ik_hanging 0 "hanging carrier: every cable meets at \\(0, 0, 0\\) m \\(carrier frame\\).*tilt 0.235545 rad \\(13.496 deg\\)" ik greenhouse)
cli_case(ik_hanging_position 0 "rx ry rz = \\(0.000000, 0.235545, 0.000000\\) rad" ik greenhouse --position 1.0 0.8 -0.9)
cli_case(ik_hanging_pose_yaw 0 "rx ry rz = \\(0.000000, 0.235545, 0.400000\\) rad" ik greenhouse --pose 1.0 0.8 -0.9 0.3 -0.2 0.4)
cli_case(ik_hanging_moment 64 "'greenhouse' hangs from one point: an external load must be a force" ik greenhouse --wrench 0 0 0 1 0 0)
cli_case(ik_hanging_position_and_pose 64 "give either --position or --pose for the hanging carrier" ik greenhouse --position 1 1 -1 --pose 1 1 -1 0 0 0)
cli_case(fk_hanging 0 "hanging problem: status converged after 0 iterations" fk greenhouse --lengths 2.121320343559643 1.7146428199482249 1.3190905958272918 1.8165902124584952)
cli_case(fk_hanging_slack 3 "the carrier hangs on the other cables, with cable\\(s\\) 'k' slack" fk greenhouse --lengths 2.421320 1.714643 1.319091 1.816590)
cli_case(fk_hanging_unreachable 4 "no pose has these cable lengths" fk greenhouse --lengths 0.3 0.3 0.3 0.3)
cli_case(fk_hanging_angles 64 "the winch angles of 'greenhouse' fix its 4 rope-run lengths but not its 4 cable lengths" fk greenhouse --angles 0 0 0)
cli_case(ik_rigid_body_file 0 "\"model\": \"ipanema1\"" ik ${PROJECT_SOURCE_DIR}/models/ipanema1.yaml --json)
# a rigid body runs the general robot (sim/robot_simulation.hpp): ipanema1 started at rest away
# from its reference, with no feedforward, goes slack at once, which --strict turns into exit 5
cli_case(simulate_rigid_body 5 "--strict: events at [0-9]+ step point"
  simulate ${DATA}/scenario_rigid_body.yaml --strict --out ${CMAKE_CURRENT_BINARY_DIR}/out/simulate_rigid_body)
cli_case(simulate_rigid_body_summary 0 "paper-cpr-a \\(ipanema1, 6-DOF, 8 cables, 8 winches\\): position error max"
  simulate ${DATA}/scenario_rigid_body.yaml --force --out ${CMAKE_CURRENT_BINARY_DIR}/out/simulate_rigid_body_summary)
cli_case(simulate_greenhouse 0 "\"orientation_error_max\": 0\\.1[0-9]+"
  simulate greenhouse --json --force --out ${CMAKE_CURRENT_BINARY_DIR}/out/simulate_greenhouse)
cli_case(simulate_ipanema1 0 "\"control_law\": \"computed_torque\""
  simulate ipanema1 --json --force --out ${CMAKE_CURRENT_BINARY_DIR}/out/simulate_ipanema1)
# CoGiRo on catalogue drives: every event count 0, the drives inside their ratings
cli_case(simulate_cogiro 0 "^events: none. [0-9]+ steps"
  simulate cogiro --force --out ${CMAKE_CURRENT_BINARY_DIR}/out/simulate_cogiro)
cli_case(workspace_actuator_cogiro 0 "actuator +[0-9]+ +[0-9.]+ +0\\.[0-9]+"
  workspace cogiro --scenario cogiro --resolution 7 --force --out ${CMAKE_CURRENT_BINARY_DIR}/out/workspace_cogiro)
cli_case(simulate_greenhouse_mapping 64 "--mapping and --repeat are for the 3-DOF point-mass models"
  simulate greenhouse --mapping exact --force --out ${CMAKE_CURRENT_BINARY_DIR}/out/simulate_greenhouse_mapping)
cli_case(validate_inertia_not_spd 2 "rigid_inertia_not_spd.yaml:20:3: carrier.inertia: is not positive definite" validate ${DATA}/rigid_inertia_not_spd.yaml)
cli_case(validate_inertia_triangle 2 "rigid_inertia_triangle.yaml:20:3: carrier.inertia: is physically impossible: the principal moments 0.1, 0.1, 0.3 kg m\\^2 violate the triangle inequality" validate ${DATA}/rigid_inertia_triangle.yaml)
cli_case(validate_coincident_attachments 2 "rigid_coincident.yaml:29:9: carrier.attachments.c5: coincides with the attachment point of segment 'c1'" validate ${DATA}/rigid_coincident.yaml)
cli_case(validate_collinear_attachments 2 "rigid_collinear.yaml:24:3: carrier.attachments: all 8 attachment points lie on one line .* rotation of the rigid body about it is uncontrolled" validate ${DATA}/rigid_collinear.yaml)
cli_case(validate_pose_outside_box 2 "rigid_outside_box.yaml:45:1: reference_position: at the reference pose the attachment point of segment 'c1' lies at \\(-0.01, 1.56, -1.03\\) m, outside the box" validate ${DATA}/rigid_outside_box.yaml)
cli_case(validate_com_without_inertia 2 "com_without_inertia.yaml:8:3: carrier.center_of_mass: a centre of mass away from A needs carrier.inertia" validate ${DATA}/com_without_inertia.yaml)
cli_case(validate_too_many_cables 2 "too_many_cables.yaml:34:1: segments: at most 16 segments \\(cables, kMaxCables\\) are supported, got 17" validate ${DATA}/too_many_cables.yaml)
cli_case(validate_too_few_winches 2 "rigid_five_winches.yaml:33:1: winches: a 6-DOF rigid body needs at least 6 winches to control its pose, got 5" validate ${DATA}/rigid_five_winches.yaml)

# Scenarios: simulate and compare (outputs under the build's tests/cli/out/).
set(CHECK_RUN ${CMAKE_CURRENT_SOURCE_DIR}/check_run.sh)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
# check_run(name CHECKS... -- CMD...): runs CMD and checks its exit code, output and files.
function(check_run name)
  add_test(NAME cli.${name} COMMAND bash ${CHECK_RUN} ${ARGN})
endfunction()

cli_case(scenarios 0 "^cpr-a$" scenarios)
# a different drive on one winch (actuators.winches) and a warm ambient: M3's RE 50 + GP 62 A
# 35:1 is its own (no belt), over its RMS current rating on CPR-A's double drum, and its winding
# is the warmest; M1 and M2 keep the shared RE 65 + GP 81 A with the 2:1 belt
check_run(simulate_per_winch --out ${OUT}/simulate_per_winch
  --json-eq summary.json status completed
  --json-eq summary.json limits.thermal_limit.ambient_temperature_degC 40.0
  --json-eq summary.json limits.thermal_limit.winches.2.exceeded true
  --json-eq summary.json limits.thermal_limit.winches.0.exceeded false
  --json-gt summary.json limits.thermal_limit.winches.2.winding_temperature_max_degC 42
  --json-gt summary.json limits.thermal_limit.winches.0.winding_temperature_max_degC 40
  --contains summary.json "catalogue motor 'maxon-RE50-200W-48V-578298'"
  --contains summary.json "total ratio set to 50.0294 (belt included)"
  --match "^events: 1 thermal_limit"
  -- $<TARGET_FILE:cdprsim> simulate ${DATA}/scenario_per_winch.yaml --out ${OUT}/simulate_per_winch)
cli_case(simulate_results 0 "^results: .*/timeseries\\.csv" simulate cpr-a --out ${OUT}/simulate_results)
check_run(simulate_files --out ${OUT}/simulate_files
  --header timeseries.csv "t[s],x[m],y[m],z[m],x_ref[m]"
  --lines timeseries.csv 3502
  --json-keys summary.json "carrier_error_max,carrier_error_rms,motor_error_max,voltage_max,tension_min,tension_max,events,steps,wall_time_s,cdprsim_version,model_hash,scenario_hash"
  --json-eq summary.json status completed
  --json-eq summary.json scenario_file builtin:cpr-a
  --json-eq summary.json moment_mapping exact
  --json-eq summary.json samples 3501
  -- $<TARGET_FILE:cdprsim> simulate cpr-a --out ${OUT}/simulate_files)
check_run(simulate_seed_mapping --out ${OUT}/simulate_seed_mapping
  --json-eq summary.json moment_mapping seed_adapted
  --json-eq summary.json scenario_file builtin:cpr-a
  -- $<TARGET_FILE:cdprsim> simulate cpr-a --mapping seed_adapted --out ${OUT}/simulate_seed_mapping)
check_run(simulate_two_cylinder --out ${OUT}/simulate_two_cylinder
  --json-keys summary.json "carrier_error_max,constant_drum_comparison"
  --json-eq summary.json status completed
  --json-eq summary.json constant_drum_comparison.constant_status completed
  --json-eq summary.json events.slack_rope 0
  --json-gt summary.json constant_drum_comparison.carrier_error_max_m.constant 0
  -- $<TARGET_FILE:cdprsim> simulate cpr-a-two-cylinder --out ${OUT}/simulate_two_cylinder)
cli_case(validate_bad_drum 2 "bad_drum.yaml:20:18: winches\\[0\\].drum.type: unknown winch type 'oval'" validate ${DATA}/bad_drum.yaml)
# a capstan (differential drive) on a variable-radius drum is refused at its drum key
cli_case(validate_differential_drum 2 "differential_drum.yaml:21:5: winches\\[0\\].drum: a differential \\(capstan\\) drive cannot wind on a variable-radius drum" validate ${DATA}/differential_drum.yaml)
cli_case(ik_differential_drum 2 "differential_drum.yaml:21:5: winches\\[0\\].drum:" ik ${DATA}/differential_drum.yaml --position 1.6 1.3 -0.5)
cli_case(simulate_json 0 "\"carrier_error_max\": [0-9]" simulate cpr-a --json --out ${OUT}/simulate_json)
cli_case(simulate_unknown_scenario 2 "cannot open the file" simulate cpr-z --out ${OUT}/simulate_unknown_scenario)
cli_case(simulate_leaves_box 3 "scenario_leaves_box\\.yaml: trajectory refused before simulating: at t = 2\\.6690 s, p = \\(1\\.3000, 1\\.0000, -1\\.500[0-9]\\) m, the reference leaves the workspace box"
  simulate ${DATA}/scenario_leaves_box.yaml --out ${OUT}/simulate_leaves_box)
check_run(simulate_blow_up --out ${OUT}/simulate_blow_up --code 4
  --match "scenario_blow_up\\.yaml: numerical blow-up at t = [0-9.]+ s. partial results and repro\\.yaml in .*/simulate_blow_up"
  --header repro.yaml "# cdprsim reproduction file: the run blew up at t = "
  --exists timeseries.csv
  --json-eq summary.json status blow_up
  --json-gt summary.json events.blow_up 0
  -- $<TARGET_FILE:cdprsim> simulate ${DATA}/scenario_blow_up.yaml --out ${OUT}/simulate_blow_up)
cli_case(simulate_strict_events 5 "--strict: events at [1-9][0-9]* step point"
  simulate ${DATA}/scenario_saturates.yaml --strict --out ${OUT}/simulate_strict_events)
# issue 10 part 1: recorded only every 0.25 s, the seed map's slack ropes are still found on the
# steps between the rows, so --strict still fails (it exited 0, "events: none", before)
cli_case(simulate_strict_coarse_output 5 "events: [1-9][0-9]* slack_rope"
  simulate ${DATA}/scenario_coarse_output.yaml --strict --out ${OUT}/simulate_strict_coarse_output)
check_run(simulate_events_not_strict --out ${OUT}/simulate_events_not_strict
  --match "events: [0-9]+ voltage_saturation"
  --json-gt summary.json events.voltage_saturation 0
  --json-eq summary.json status completed
  -- $<TARGET_FILE:cdprsim> simulate ${DATA}/scenario_saturates.yaml --out ${OUT}/simulate_events_not_strict)
cli_case(simulate_unknown_key 2 "scenario_unknown_key\\.yaml:29:3: controller\\.ki: unknown key \\(did you mean 'kp'\\?\\)"
  simulate ${DATA}/scenario_unknown_key.yaml --out ${OUT}/simulate_unknown_key)
cli_case(simulate_negative_duration 2 "scenario_negative_duration\\.yaml:34:11: duration: must be > 0 s, got -1"
  simulate ${DATA}/scenario_negative_duration.yaml --out ${OUT}/simulate_negative_duration)
cli_case(simulate_zero_gain 2 "scenario_zero_gain\\.yaml:27:7: controller\\.kp: must be > 0 .*zero gain leaves"
  simulate ${DATA}/scenario_zero_gain.yaml --out ${OUT}/simulate_zero_gain)
cli_case(simulate_nan 2 "scenario_nan\\.yaml:20:10: trajectory\\.v_max: must be a finite number"
  simulate ${DATA}/scenario_nan.yaml --out ${OUT}/simulate_nan)
cli_case(simulate_no_trajectory_type 2 "scenario_no_trajectory_type\\.yaml:[0-9]+:[0-9]+: trajectory\\.type: unknown or missing trajectory type"
  simulate ${DATA}/scenario_no_trajectory_type.yaml --out ${OUT}/simulate_no_trajectory_type)
# Drive limits (docs/scenario-format.md sec. 7.4): the paper drives exceed the recalled HFUC-14-50
# torques; catalogue drives by id, over and within their limits; the catalogue and bad entries.
check_run(simulate_limits --out ${OUT}/simulate_limits
  --json-keys summary.json limits
  --json-gt summary.json events.torque_limit 0
  --json-gt summary.json limits.torque_limit.peak_ratio 1
  --json-eq summary.json limits.torque_limit.winches.2.limit 18.0
  --json-eq summary.json limits.current_limit.peak_ratio null
  --json-eq summary.json events.current_limit 0
  --json-eq summary.json events.speed_limit 0
  --header timeseries.csv "t[s],x[m]"
  --contains timeseries.csv "blow_up,torque_limit,current_limit,speed_limit"
  -- $<TARGET_FILE:cdprsim> simulate cpr-a --out ${OUT}/simulate_limits)
check_run(simulate_catalogue_exceeds --out ${OUT}/simulate_catalogue_exceeds
  --match "events: .*[0-9]+ torque_limit"
  --json-gt summary.json events.torque_limit 0
  --json-gt summary.json limits.torque_limit.peak_ratio 1.3
  --json-eq summary.json limits.torque_limit.winches.2.limit 22.0
  --json-eq summary.json events.current_limit 0
  -- $<TARGET_FILE:cdprsim> simulate ${DATA}/scenario_catalogue_exceeds.yaml --out ${OUT}/simulate_catalogue_exceeds)
cli_case(simulate_catalogue_strict 5 "--strict: events at [1-9][0-9]* step point"
  simulate ${DATA}/scenario_catalogue_exceeds.yaml --strict --out ${OUT}/simulate_catalogue_strict)
check_run(simulate_catalogue_within --out ${OUT}/simulate_catalogue_within
  --match "events: none"
  --json-eq summary.json events.torque_limit 0
  --json-eq summary.json events.current_limit 0
  --json-eq summary.json events.speed_limit 0
  --json-eq summary.json events.thermal_limit 0
  --json-gt summary.json limits.speed_limit.peak_ratio 0.5
  -- $<TARGET_FILE:cdprsim> simulate cpr-a-maxon --strict --out ${OUT}/simulate_catalogue_within)
cli_case(catalogue_json 0 "\"id\": \"maxon-RE40-150W-24V-148867\"" catalogue --json)
cli_case(catalogue_list 0 "gearbox +hfuc-14-50 +50:1 +rated +5.4 N m" catalogue)
cli_case(catalogue_file_ok 0 "motor +maxon-EC45flat-70W-24V-397172" catalogue ${DATA}/catalogue_ok.yaml)
cli_case(catalogue_unknown_key 2 "catalogue_unknown_key\\.yaml:33:5: motors\\[0\\]\\.max_speed_rmp: unknown key \\(did you mean 'max_speed_rpm'\\?\\)"
  catalogue ${DATA}/catalogue_unknown_key.yaml)
cli_case(catalogue_wrong_unit 2 "catalogue_wrong_unit\\.yaml:16:5: motors\\[0\\]\\.nominal_torque_Nm: unknown key \\(did you mean 'nominal_torque_mNm'\\?\\)"
  catalogue ${DATA}/catalogue_wrong_unit.yaml)
cli_case(catalogue_missing_key 2 "catalogue_missing_key\\.yaml:6:5: motors\\[0\\]\\.terminal_resistance_Ohm: missing required key"
  catalogue ${DATA}/catalogue_missing_key.yaml)
check_run(compare_exact --out ${OUT}/compare_exact
  --match "^results: .*/comparison\\.csv"
  --lines comparison.csv 5
  --csv-column comparison.csv configuration "cpr-a,cpr-b,cpr-c,cpr-d"
  --csv-column comparison.csv moment_mapping "exact,exact,exact,exact"
  --header cpr-a/timeseries.csv "t[s],x[m],y[m],z[m],x_ref[m]"
  --lines cpr-a/timeseries.csv 3502
  --exists cpr-d/summary.json
  --exists comparison.json
  -- $<TARGET_FILE:cdprsim> compare --out ${OUT}/compare_exact --mapping exact)
check_run(compare_full --out ${OUT}/compare_full
  --lines comparison.csv 9
  --csv-column comparison.csv configuration "cpr-a,cpr-b,cpr-c,cpr-d,cpr-a,cpr-b,cpr-c,cpr-d"
  --csv-column comparison.csv moment_mapping "exact,exact,exact,exact,seed_adapted,seed_adapted,seed_adapted,seed_adapted"
  --exists cpr-a/timeseries.csv
  --exists cpr-a-seed_adapted/timeseries.csv
  -- $<TARGET_FILE:cdprsim> compare --out ${OUT}/compare_full)

# CWU: the seed's CWUSOFT case by built-in name, and a missing file.
cli_case(cwu_seed_json 0 "\"theta_total\"" cwu seed-two-cylinder --json --out ${CMAKE_CURRENT_BINARY_DIR}/out/cwu_seed)
cli_case(cwu_missing_file 2 "cannot open the file" cwu ${DATA}/does-not-exist.yaml)
# Every built-in winch type runs end to end and writes its files; the other forms by flag.
foreach(case standard-drum spiral multi-row constant-drum)
  check_run(cwu_${case} --out ${OUT}/cwu_${case}
    --match "results: .*timeseries\\.csv"
    --header timeseries.csv "t[s],y[m],y_ref[m],y'[m/s],theta[rad]"
    --json-keys summary.json theta_total,theta_dot_max,phases,R_initial,R_final,torque_max,voltage_max
    --json-eq summary.json status completed
    --json-eq summary.json events.out_of_range 0
    -- $<TARGET_FILE:cdprsim> cwu ${case} --out ${OUT}/cwu_${case})
endforeach()
check_run(cwu_seed_literal --out ${OUT}/cwu_seed_literal
  --json-eq summary.json form seed_literal
  --json-gt summary.json theta_total 26
  --exists timeseries.csv
  -- $<TARGET_FILE:cdprsim> cwu seed-two-cylinder --form seed_literal --out ${OUT}/cwu_seed_literal)
# the default form is exact; physical is still a named variant; moment_arm is the exact form's
# former name
cli_case(cwu_seed_json_form 0 "\"form\": \"exact\"" cwu seed-two-cylinder --json --out ${OUT}/cwu_seed_form)
check_run(cwu_physical --out ${OUT}/cwu_physical
  --json-eq summary.json form physical
  --json-gt summary.json reference.theta_total 28.73
  -- $<TARGET_FILE:cdprsim> cwu seed-two-cylinder --form physical --out ${OUT}/cwu_physical)
check_run(cwu_moment_arm_alias --out ${OUT}/cwu_moment_arm_alias
  --json-eq summary.json form exact
  -- $<TARGET_FILE:cdprsim> cwu seed-two-cylinder --form moment_arm --out ${OUT}/cwu_moment_arm_alias)
cli_case(cwu_bad_form 64 "form" cwu seed-two-cylinder --form literal)
# Bad winch data: the message names the file, line, column and key.
cli_case(cwu_unknown_type 2 "cwu_unknown_type\\.yaml:13:9: winch\\.type: unknown winch type 'two_cylindre'"
  cwu ${DATA}/cwu_unknown_type.yaml)
cli_case(cwu_radii_swapped 2 "cwu_radii_swapped\\.yaml:15:17: winch\\.large_radius: R~_i0 = 0\\.013 m must be > R_i0"
  cwu ${DATA}/cwu_radii_swapped.yaml)
cli_case(cwu_negative_rope 2 "cwu_negative_rope\\.yaml:16:18: winch\\.rope_diameter: must be > 0"
  cwu ${DATA}/cwu_negative_rope.yaml)
cli_case(cwu_pulley_inside 2 "cwu_pulley_inside\\.yaml:[0-9]+:[0-9]+: winch: .*lies inside the winding"
  cwu ${DATA}/cwu_pulley_inside.yaml)
cli_case(cwu_too_many_layers 2 "cwu_too_many_layers\\.yaml:[0-9]+:[0-9]+: winch: .*more than flange_height"
  cwu ${DATA}/cwu_too_many_layers.yaml)
cli_case(cwu_negative_inertia 2 "cwu_negative_inertia\\.yaml:37:20: actuator\\.motor\\.rotor_inertia: must be >= 0 kg m\\^2"
  cwu ${DATA}/cwu_negative_inertia.yaml)
cli_case(cwu_zero_inertia 2 "cwu_zero_inertia\\.yaml:30:1: actuator: the drum-referred inertia"
  cwu ${DATA}/cwu_zero_inertia.yaml)
cli_case(cwu_unwritable_out 2 "cannot create the directory" cwu seed-two-cylinder --out /proc/cdprsim-no-such-dir)
cli_case(cwu_unknown_key 2 "cwu_unknown_key\\.yaml:23:3: load\\.colour: unknown key"
  cwu ${DATA}/cwu_unknown_key.yaml)
cli_case(cwu_output_not_multiple 2 "cwu_output_not_multiple\\.yaml:29:18: output\\.period: output period must be a whole multiple of the control period"
  cwu ${DATA}/cwu_output_not_multiple.yaml --out ${OUT}/cwu_output_not_multiple)

# Reports (docs/report-format.md). The result folders are fixtures shared with the browser tests
# (tests/report.cmake): REPORTS/simulate, simulate-seed (slack events), compare, cwu.
set(CHECK_REPORT ${CMAKE_CURRENT_SOURCE_DIR}/check_report.sh)
set(CHECK_PNG ${CMAKE_CURRENT_SOURCE_DIR}/check_png.sh)
set(REPORTS ${CDPR_REPORT_RESULTS})
set(RDATA ${DATA}/report)
function(report_results name)
  add_test(NAME cli.report_results_${name} COMMAND $<TARGET_FILE:cdprsim> ${ARGN})
  set_tests_properties(cli.report_results_${name} PROPERTIES FIXTURES_SETUP report_results_${name})
endfunction()
report_results(simulate simulate cpr-a --out ${REPORTS}/simulate)
report_results(simulate-seed simulate cpr-a --mapping seed_adapted --out ${REPORTS}/simulate-seed)
report_results(compare compare --out ${REPORTS}/compare)
report_results(cwu cwu seed-two-cylinder --out ${REPORTS}/cwu)
report_results(drums simulate cpr-a-two-cylinder --out ${REPORTS}/drums)
# general robots (summary kind robot): the greenhouse carrier (a body hanging from A) and the
# 8-cable ipanema1 (a hull of eight attachments; its cables go slack)
report_results(robot simulate greenhouse --out ${REPORTS}/robot)
report_results(robot-ipanema1 simulate ${DATA}/scenario_rigid_body.yaml --out ${REPORTS}/robot-ipanema1)
# report_case(name results KIND [EVENT]): writes REPORTS/<results>/report.html and checks it
function(report_case name results kind)
  add_test(NAME cli.report_${name}
    COMMAND bash ${CHECK_RUN} --match "report\\.html$" --
            bash -c "\"$0\" report \"$1\" && bash \"$2\" \"$1/report.html\" $3 $4"
            $<TARGET_FILE:cdprsim> ${REPORTS}/${results} ${CHECK_REPORT} ${kind} "${ARGN}")
  set_tests_properties(cli.report_${name} PROPERTIES FIXTURES_REQUIRED report_results_${results}
                       FIXTURES_SETUP report_html_${results})
endfunction()
report_case(simulate simulate simulate torque_limit)
report_case(simulate_seed simulate-seed simulate slack_rope)
report_case(compare compare compare slack_rope)
report_case(cwu cwu cwu)
report_case(drums drums simulate)
report_case(robot robot robot)
report_case(robot_ipanema1 robot-ipanema1 robot slack_rope)
# the greenhouse report names the robot and holds the body view's data
add_test(NAME cli.report_robot_body
  COMMAND bash -c "\"$0\" report \"$1\" -o \"$2\" && grep -q '\"kind\":\"robot\"' \"$2\" && grep -q '\"center_of_mass\":\\[0.06,0.0,-0.25\\]' \"$2\" && grep -q '\"orientation_columns\":\\[\"roll\\[rad\\]\",\"pitch\\[rad\\]\",\"yaw\\[rad\\]\"\\]' \"$2\" && grep -q '<title>cdprsim simulate: greenhouse (greenhouse, 6-DOF, 4 cables, 3 winches)</title>' \"$2\""
          $<TARGET_FILE:cdprsim> ${REPORTS}/robot ${OUT}/report_robot_body.html)
set_tests_properties(cli.report_robot_body PROPERTIES FIXTURES_REQUIRED report_results_robot)
check_run(report_files --out ${OUT}/report_files
  --exists model.yaml --exists scenario.yaml --contains scenario.yaml "name: paper-cpr-a"
  --contains model.yaml "name: cpr-a"
  -- $<TARGET_FILE:cdprsim> simulate cpr-a --out ${OUT}/report_files)
check_run(report_cwu_files --out ${OUT}/report_cwu_files
  --contains scenario.yaml "name: seed-two-cylinder"
  -- $<TARGET_FILE:cdprsim> cwu seed-two-cylinder --out ${OUT}/report_cwu_files)
# a folder from before model.yaml/scenario.yaml: the built-ins named in summary.json
add_test(NAME cli.report_old_folder
  COMMAND bash -c "\"$0\" report \"$1\" -o \"$2\" && bash \"$3\" \"$2\" simulate"
          $<TARGET_FILE:cdprsim> ${RDATA}/old_folder ${OUT}/report_old_folder.html ${CHECK_REPORT})
cli_case(report_max_samples 64 "max-samples" report ${RDATA}/old_folder --max-samples 1)
cli_case(report_missing_folder 2 "nosuch:1:1: \\(root\\): no such result folder" report ${OUT}/nosuch)
cli_case(report_not_a_result 2 "summary\\.json:1:1: \\(root\\): missing file: not a result folder" report ${DATA})
cli_case(report_ragged 2 "ragged/timeseries\\.csv:4:1: \\(row\\): ragged row: 3 cells, the header has 60 columns"
  report ${RDATA}/ragged -o ${OUT}/report_ragged.html)
cli_case(report_non_numeric 2 "non_numeric/timeseries\\.csv:4:4: z\\[m\\]: expected a finite number, got 'x1\\.5"
  report ${RDATA}/non_numeric -o ${OUT}/report_non_numeric.html)
cli_case(report_bad_json 2 "bad_json/summary\\.json:2:[0-9]+: \\(root\\): malformed JSON"
  report ${RDATA}/bad_json -o ${OUT}/report_bad_json.html)
cli_case(report_no_csv 2 "no_csv/timeseries\\.csv:1:1: \\(root\\): cannot open the file"
  report ${RDATA}/no_csv -o ${OUT}/report_no_csv.html)
cli_case(report_unknown_model 2 "unknown_model/scenario\\.yaml:1:1: \\(root\\): missing, and summary\\.json names no built-in scenario"
  report ${RDATA}/unknown_model -o ${OUT}/report_unknown_model.html)
# --png: the panels through gnuplot; without gnuplot on PATH a distinct exit code (6)
add_test(NAME cli.report_png_compare
  COMMAND bash -c "rm -rf \"$2\" && \"$0\" report \"$1\" -o \"$2/report.html\" --png \"$2\" && bash \"$3\" \"$2\" 51 cpr-a-a_position.png cpr-a-seed_adapted-f_control.png overlay-q1.png overlay-q3.png"
          $<TARGET_FILE:cdprsim> ${REPORTS}/compare ${OUT}/report_png_compare ${CHECK_PNG})
set_tests_properties(cli.report_png_compare PROPERTIES FIXTURES_REQUIRED report_results_compare)
add_test(NAME cli.report_png_cwu
  COMMAND bash -c "rm -rf \"$2\" && \"$0\" report \"$1\" -o \"$2/report.html\" --png \"$2\" && bash \"$3\" \"$2\" 12 fig24a_load_position.png fig29b_load_torque.png"
          $<TARGET_FILE:cdprsim> ${REPORTS}/cwu ${OUT}/report_png_cwu ${CHECK_PNG})
set_tests_properties(cli.report_png_cwu PROPERTIES FIXTURES_REQUIRED report_results_cwu)
add_test(NAME cli.report_png_no_gnuplot
  COMMAND bash ${EXPECT} 6 "gnuplot is not on PATH" env PATH=/nonexistent
          $<TARGET_FILE:cdprsim> report ${RDATA}/old_folder -o ${OUT}/report_png_no_gnuplot.html
          --png ${OUT}/report_png_no_gnuplot)

# demo: the comparison, the CWU seed case, the greenhouse carrier, their reports and an index
# linking them
check_run(demo --out ${OUT}/demo
  --match "^cpr-a +exact +[0-9.]+ +[0-9.]+ +[0-9.-]+ +[0-9.]+ +[0-9.]+$"
  --match "^open: /.*/demo/index\\.html$"
  --match "^cpr-a on catalogue drives \\(maxon RE 65 \\+ GP 81 A\\): max carrier [0-9.]+ mm, gearbox torque 0\\.[0-9]+ of its rating"
  --exists cpr-a-maxon/report.html
  --contains index.html "href=\"cpr-a-maxon/report.html\""
  --exists compare/report.html --exists cwu-seed-two-cylinder/report.html
  --exists compare/cpr-a/report.html
  --contains index.html "href=\"compare/report.html\""
  --contains index.html "href=\"cwu-seed-two-cylinder/report.html\""
  --contains index.html "href=\"compare/cpr-a/report.html\""
  --match "^cpr-a on two-cylinder drums: max carrier [0-9.]+ mm \\(constant drums [0-9.]+ mm\\)"
  --exists cpr-a-two-cylinder/report.html
  --contains index.html "href=\"cpr-a-two-cylinder/report.html\""
  --match "^greenhouse \\(rigid carrier on CPR-A\\): max orientation error 0\\.[0-9]+ rad, tilt 0\\.[0-9]+ rad, camera point [0-9.]+ mm"
  --exists greenhouse/report.html --exists greenhouse/timeseries.csv
  --contains index.html "href=\"greenhouse/report.html\""
  --contains greenhouse/report.html "\"kind\":\"robot\""
  --match "^nominal-power-study \\(cdprsim choose\\): 150 W maxon-RE40"
  --exists nominal-power-study/report.html --exists nominal-power-study/chosen/run/report.html
  --contains index.html "href=\"nominal-power-study/report.html\""
  --match "^sweep carrier mass 18\\.\\.22 kg x kp 300\\.\\.500 V/rad on cpr-a: 4 runs \\(4 completed\\)"
  --exists sweep-mass-kp/results.csv --exists sweep-mass-kp/runs/run-000003/report.html
  --contains index.html "href=\"sweep-mass-kp/report.html\""
  --match "^track-player \\(camera following a player on CPR-A\\): view error max [0-9.]+ rad, lag max [0-9.]+ m"
  --exists track-player/report.html --exists track-player/timeseries.csv
  --contains index.html "href=\"track-player/report.html\""
  --match "^ipanema1 workspace \\(13\\^3 grid, reference orientation, its scenario's drives\\): wrench-feasible [0-9.]+ % of the frame, actuator-feasible [0-9.]+ %"
  --exists ipanema1-workspace/points.csv --exists ipanema1-workspace/report.html
  --contains index.html "href=\"ipanema1-workspace/report.html\""
  --match "^cogiro \\(computed torque, 8 suspended cables\\): max position error [0-9.]+ mm, cable forces [0-9.]+\\.\\.[0-9.]+ N, drives at most 0\\.[0-9]+ of a rating"
  --exists cogiro/report.html --contains index.html "href=\"cogiro/report.html\""
  -- $<TARGET_FILE:cdprsim> demo --out ${OUT}/demo)
# progress goes to a terminal only: piped stderr holds none; under script(1) it shows
check_run(progress_piped --out ${OUT}/progress_piped --no-match "\\[[0-9]+/[0-9]+\\]"
  -- $<TARGET_FILE:cdprsim> compare --mapping exact --out ${OUT}/progress_piped)
find_program(SCRIPT_PROGRAM script)
if(SCRIPT_PROGRAM)
  add_test(NAME cli.progress_tty
    COMMAND bash ${EXPECT} 0 "\\[4/4\\] cpr-d \\(exact\\)" ${SCRIPT_PROGRAM} -qec
            "$<TARGET_FILE:cdprsim> compare --mapping exact --out ${OUT}/progress_tty >/dev/null"
            /dev/null)
endif()
add_test(NAME cli.report_png_gnuplot_fails
  COMMAND bash ${EXPECT} 6 "gnuplot failed \\(status 3\\): gnuplot: cannot open the pngcairo terminal"
          env PATH=${DATA}/failing-gnuplot $<TARGET_FILE:cdprsim> report ${RDATA}/old_folder
          -o ${OUT}/report_png_gnuplot_fails.html --png ${OUT}/report_png_gnuplot_fails)

# Result folders (docs/reliability.md). A folder is a result only when complete and consistent:
# report refuses (exit 2, naming the file) every corruption of a good folder.
set(CORRUPT ${CMAKE_CURRENT_SOURCE_DIR}/corrupt_folder.sh)
add_test(NAME cli.folder_base_simulate
  COMMAND $<TARGET_FILE:cdprsim> simulate ${DATA}/scenario_short.yaml --out ${OUT}/folder_base_simulate)
set_tests_properties(cli.folder_base_simulate PROPERTIES FIXTURES_SETUP folder_base_simulate)
add_test(NAME cli.folder_base_cwu
  COMMAND $<TARGET_FILE:cdprsim> cwu seed-two-cylinder --out ${OUT}/folder_base_cwu)
set_tests_properties(cli.folder_base_cwu PROPERTIES FIXTURES_SETUP folder_base_cwu)
# folder_case(name base corruption code regex)
function(folder_case name base corruption code regex)
  add_test(NAME cli.folder_${name}
    COMMAND bash ${CORRUPT} $<TARGET_FILE:cdprsim> ${OUT}/folder_base_${base} ${OUT}/folder_${name}
            ${corruption} ${code} ${regex})
  set_tests_properties(cli.folder_${name} PROPERTIES FIXTURES_REQUIRED folder_base_${base})
endfunction()
set(TS "folder_[a-z_0-9]+/timeseries\\.csv")
folder_case(intact simulate none 0 "folder_intact\\.html$")
folder_case(truncated simulate truncate-rows 2 "${TS}:1:1: \\(series\\): 100 data rows, but the summary says 201")
folder_case(header_only simulate header-only 2 "${TS}:2:1: \\(row\\): no data rows")
folder_case(no_header simulate no-header 2 "${TS}:1:1: \\(header\\): the header differs from the one the run's model gives: column 1 is '0'")
folder_case(renamed_column simulate rename-column 2 "${TS}:1:2: \\(header\\): the header differs .* column 2 is 'x\\[mm\\]', expected 'x\\[m\\]'")
folder_case(nan_cell simulate cell:nan 2 "${TS}:21:3: y\\[m\\]: expected a finite number, got 'nan'")
folder_case(inf_cell simulate cell:-inf 2 "${TS}:21:3: y\\[m\\]: expected a finite number, got '-inf'")
folder_case(empty_cell simulate cell: 2 "${TS}:21:3: y\\[m\\]: expected a finite number, got ''")
folder_case(text_cell simulate cell:x1 2 "${TS}:21:3: y\\[m\\]: expected a finite number, got 'x1'")
folder_case(same_time simulate same-time 2 "${TS}:22:1: t\\[s\\]: time 0\\.019 is not after the previous row's 0\\.019")
folder_case(flipped_digit simulate flip-digit 2 "${TS}:1:1: \\(series\\): CRC-32 [0-9a-f]{8}, but the summary says [0-9a-f]{8}")
folder_case(appended_row simulate append-row 2 "${TS}:1:1: \\(series\\): 202 data rows, but the summary says 201")
folder_case(summary_empty simulate summary-empty 2 "summary\\.json:1:1: cdprsim_version: missing required key")
folder_case(no_series simulate drop-key:series 2 "summary\\.json:1:1: series: missing required key")
folder_case(no_status simulate drop-key:status 2 "summary\\.json:1:1: status: missing required key")
folder_case(cwu_intact cwu none 0 "folder_cwu_intact\\.html$")
folder_case(cwu_truncated cwu truncate-rows 2 "${TS}:1:1: \\(series\\): 100 data rows, but the summary says")
folder_case(cwu_nan_cell cwu cell:nan 2 "${TS}:21:3: y_ref\\[m\\]: expected a finite number, got 'nan'")
folder_case(cwu_summary_empty cwu summary-empty 2 "summary\\.json:1:1: cdprsim_version: missing required key")
# a general robot's folder (summary kind robot): the same checks
add_test(NAME cli.folder_base_robot
  COMMAND $<TARGET_FILE:cdprsim> simulate greenhouse --out ${OUT}/folder_base_robot)
set_tests_properties(cli.folder_base_robot PROPERTIES FIXTURES_SETUP folder_base_robot)
folder_case(robot_intact robot none 0 "folder_robot_intact\\.html$")
folder_case(robot_truncated robot truncate-rows 2 "${TS}:1:1: \\(series\\): 100 data rows, but the summary says 3501")
folder_case(robot_appended_row robot append-row 2 "${TS}:1:1: \\(series\\): 3502 data rows, but the summary says 3501")
folder_case(robot_flipped_digit robot flip-digit 2 "${TS}:1:1: \\(series\\): CRC-32 [0-9a-f]{8}, but the summary says [0-9a-f]{8}")
folder_case(robot_nan_cell robot cell:nan 2 "${TS}:21:3: y\\[m\\]: expected a finite number, got 'nan'")
folder_case(robot_renamed_column robot rename-column 2 "${TS}:1:2: \\(header\\): the header differs .* column 2 is 'x\\[mm\\]', expected 'x\\[m\\]'")
folder_case(robot_no_orientation_error robot drop-key:orientation_error_max 2 "summary\\.json:1:1: orientation_error_max: missing required key")
folder_case(robot_no_center_of_mass robot drop-key:center_of_mass 2 "summary\\.json:1:1: center_of_mass: missing required key")
folder_case(robot_no_series robot drop-key:series 2 "summary\\.json:1:1: series: missing required key")
folder_case(robot_summary_empty robot summary-empty 2 "summary\\.json:1:1: cdprsim_version: missing required key")
folder_case(robot_unknown_kind robot set-kind:robots 2 "summary\\.json:1:1: kind: unknown result kind \"robots\"")
add_test(NAME cli.folder_compare_truncated
  COMMAND bash ${CORRUPT} $<TARGET_FILE:cdprsim> ${REPORTS}/compare ${OUT}/folder_compare_truncated
          truncate-rows 2 "cpr-a/timeseries\\.csv:1:1: \\(series\\): 100 data rows, but the summary says 3501")
set_tests_properties(cli.folder_compare_truncated PROPERTIES FIXTURES_REQUIRED report_results_compare)
# the summary is written last, atomically, with the series block; the marker first
check_run(folder_series_block --out ${OUT}/folder_series_block
  --exists .cdprsim
  --json-eq summary.json series.file timeseries.csv
  --json-eq summary.json series.rows 201
  --json-eq summary.json samples 201
  --json-gt summary.json series.bytes 100000
  --no-match "tmp-"
  -- bash -c "\"$0\" simulate \"$1\" --out \"$2\" && ls -a \"$2\"" $<TARGET_FILE:cdprsim> ${DATA}/scenario_short.yaml ${OUT}/folder_series_block)
check_run(folder_cwu_series_block --out ${OUT}/folder_cwu_series_block
  --exists .cdprsim
  --json-eq summary.json series.file timeseries.csv
  --json-gt summary.json series.rows 100
  --json-keys summary.json cdprsim_version
  -- $<TARGET_FILE:cdprsim> cwu seed-two-cylinder --out ${OUT}/folder_cwu_series_block)
# a stale summary.json of an earlier run is gone as soon as the new run starts: a run killed
# (SIGKILL, no chance to clean up) over an earlier result leaves a folder report refuses
add_test(NAME cli.folder_stale_summary_removed
  COMMAND bash -c "rm -rf \"$2\" && \"$0\" simulate cpr-a --out \"$2\" >/dev/null && { \"$0\" simulate \"$1\" --out \"$2\" & pid=$!; while test -e \"$2/summary.json\"; do sleep 0.05; done; sleep 0.5; kill -KILL $pid; wait $pid; } ; ! test -e \"$2/summary.json\" && test -s \"$2/timeseries.csv\" && ! \"$0\" report \"$2\""
          $<TARGET_FILE:cdprsim> ${DATA}/scenario_long.yaml ${OUT}/folder_stale_summary_removed)
set_tests_properties(cli.folder_stale_summary_removed PROPERTIES TIMEOUT 60)

# Long runs: memory independent of the duration. 300 s of the paper case at 1 ms (300001 rows,
# 267 MB of CSV) runs within 100 MiB of virtual memory; keeping the samples (1.35 KiB each) and
# the CSV text in memory, as before, needed about 0.7 GB.
# ASan's shadow memory needs terabytes of address space: there the bound is on the peak RSS
if(CDPR_SANITIZE)
  set(CDPR_MEMORY_MODE rss)
else()
  set(CDPR_MEMORY_MODE vm)
endif()
# the bound: 100 MiB of virtual memory in a normal build; under ASan (peak RSS mode) the
# sanitizer's own shadow and allocator memory, about 100 MiB for this binary whatever the run's
# length, comes on top
if(CDPR_SANITIZE)
  set(BOUNDED_MEMORY_KIB 153600)
else()
  set(BOUNDED_MEMORY_KIB 102400)
endif()
add_test(NAME cli.simulate_bounded_memory
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_memory.sh ${CDPR_MEMORY_MODE} ${BOUNDED_MEMORY_KIB} bash -c "\"$0\" simulate \"$1\" --out \"$2\" && test $(wc -l < \"$2/timeseries.csv\") -eq 300002 && rm \"$2/timeseries.csv\""
          $<TARGET_FILE:cdprsim> ${DATA}/scenario_long.yaml ${OUT}/simulate_bounded_memory)
# 300 s of the paper case: about 8 s in Release, 95 s under ASan + UBSan at -O1
if(CDPR_SANITIZE)
  set_tests_properties(cli.simulate_bounded_memory PROPERTIES TIMEOUT 400)
else()
  set_tests_properties(cli.simulate_bounded_memory PROPERTIES TIMEOUT 120)
endif()
# SIGINT / SIGTERM: a consistent folder with the rows up to t, status interrupted, exit 130
add_test(NAME cli.simulate_sigint
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_interrupt.sh INT 2000000 ${OUT}/simulate_sigint
          $<TARGET_FILE:cdprsim> simulate ${DATA}/scenario_long.yaml)
set_tests_properties(cli.simulate_sigint PROPERTIES TIMEOUT 90)
add_test(NAME cli.simulate_sigterm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_interrupt.sh TERM 2000000 ${OUT}/simulate_sigterm
          $<TARGET_FILE:cdprsim> simulate ${DATA}/scenario_long.yaml)
set_tests_properties(cli.simulate_sigterm PROPERTIES TIMEOUT 90)
# With --yes, a reference of 1e9 s takes hours to check before the run: SIGINT stops the check
# (polled every 4096 instants), exit 130, nothing written; on the point-mass core and a rigid body
add_test(NAME cli.simulate_sigint_in_check
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_interrupt_in_check.sh ${OUT}/simulate_sigint_in_check
          $<TARGET_FILE:cdprsim> ${DATA}/scenario_huge_duration.yaml)
set_tests_properties(cli.simulate_sigint_in_check PROPERTIES TIMEOUT 90)
add_test(NAME cli.simulate_sigint_in_check_rigid
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_interrupt_in_check.sh ${OUT}/simulate_sigint_in_check_rigid
          $<TARGET_FILE:cdprsim> ${DATA}/scenario_rigid_huge_duration.yaml)
set_tests_properties(cli.simulate_sigint_in_check_rigid PROPERTIES TIMEOUT 90)
# Before a silly run: the estimate, and a refusal without --yes when stdin is not a terminal
cli_case(simulate_huge_duration 7 "a large run: about 2e\\+12 integrator steps, 1e\\+12 rows"
  simulate ${DATA}/scenario_huge_duration.yaml --out ${OUT}/simulate_huge_duration)
cli_case(simulate_tiny_step 7 "about 3\\.5e\\+09 integrator steps"
  simulate ${DATA}/scenario_tiny_step.yaml --out ${OUT}/simulate_tiny_step)
# cwu, the same classes: rows streamed (memory bounded), the estimate and --yes before a silly
# run, SIGINT/SIGTERM leaving a consistent folder. 60 s at a 0.1 ms output (600 001 rows,
# 180 MB of CSV) within 100 MiB of virtual memory; the samples kept in memory, as before, needed
# 115 MB (192 bytes each) on top of the process.
add_test(NAME cli.cwu_bounded_memory
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_memory.sh ${CDPR_MEMORY_MODE} ${BOUNDED_MEMORY_KIB} bash -c "\"$0\" cwu \"$1\" --out \"$2\" --force >/dev/null && test $(wc -l < \"$2/timeseries.csv\") -eq 600002 && rm \"$2/timeseries.csv\""
          $<TARGET_FILE:cdprsim> ${DATA}/cwu_fine.yaml ${OUT}/cwu_bounded_memory)
if(CDPR_SANITIZE)
  set_tests_properties(cli.cwu_bounded_memory PROPERTIES TIMEOUT 400)
else()
  set_tests_properties(cli.cwu_bounded_memory PROPERTIES TIMEOUT 120)
endif()
add_test(NAME cli.cwu_sigint
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_interrupt.sh INT 200000 ${OUT}/cwu_sigint
          $<TARGET_FILE:cdprsim> cwu ${DATA}/cwu_long.yaml)
set_tests_properties(cli.cwu_sigint PROPERTIES TIMEOUT 90)
add_test(NAME cli.cwu_sigterm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_interrupt.sh TERM 200000 ${OUT}/cwu_sigterm
          $<TARGET_FILE:cdprsim> cwu ${DATA}/cwu_long.yaml)
set_tests_properties(cli.cwu_sigterm PROPERTIES TIMEOUT 90)
cli_case(cwu_huge_duration 7 "a large run: about 1e\\+13 integrator steps, 1e\\+11 rows"
  cwu ${DATA}/cwu_huge_duration.yaml --out ${OUT}/cwu_huge_duration)
cli_case(cwu_tiny_step 7 "about 8\\.5e\\+12 integrator steps"
  cwu ${DATA}/cwu_tiny_step.yaml --out ${OUT}/cwu_tiny_step)
add_test(NAME cli.cwu_huge_writes_nothing
  COMMAND bash -c "rm -rf \"$2\"; \"$0\" cwu \"$1\" --out \"$2\" </dev/null; test $? -eq 7 && ! test -e \"$2\""
          $<TARGET_FILE:cdprsim> ${DATA}/cwu_huge_duration.yaml ${OUT}/cwu_huge_writes_nothing)
add_test(NAME cli.simulate_huge_writes_nothing
  COMMAND bash -c "rm -rf \"$2\"; \"$0\" simulate \"$1\" --out \"$2\" </dev/null; test $? -eq 7 && ! test -e \"$2\""
          $<TARGET_FILE:cdprsim> ${DATA}/scenario_huge_duration.yaml ${OUT}/simulate_huge_writes_nothing)
# Never destroy or escape: --out . in a folder holding the user's model.yaml is refused and the
# file left as it was; --force writes; a scenario named ../../ESCAPED stays under cdprsim-out/.
add_test(NAME cli.simulate_out_dot_refused
  COMMAND bash -c "rm -rf \"$1\" && mkdir -p \"$1\" && cd \"$1\" && echo 'my own model' > model.yaml && \"$0\" simulate cpr-a --out . 2>err.txt; code=$?; cat err.txt; test $code -eq 64 && grep -q 'refusing to write into a folder that is not empty and is not a cdprsim result' err.txt && test \"$(cat model.yaml)\" = 'my own model' && ! test -e .cdprsim && ! test -e timeseries.csv"
          $<TARGET_FILE:cdprsim> ${OUT}/simulate_out_dot_refused)
add_test(NAME cli.simulate_out_dot_force
  COMMAND bash -c "rm -rf \"$1\" && mkdir -p \"$1\" && cd \"$1\" && echo 'my own model' > model.yaml && \"$0\" simulate cpr-a --out . --force >/dev/null && grep -q 'name: cpr-a' model.yaml && test -e summary.json"
          $<TARGET_FILE:cdprsim> ${OUT}/simulate_out_dot_force)
add_test(NAME cli.cwu_out_foreign_refused
  COMMAND bash -c "rm -rf \"$1\" && mkdir -p \"$1\" && echo mine > \"$1/scenario.yaml\" && \"$0\" cwu seed-two-cylinder --out \"$1\"; test $? -eq 64 && test \"$(cat \"$1/scenario.yaml\")\" = mine"
          $<TARGET_FILE:cdprsim> ${OUT}/cwu_out_foreign_refused)
add_test(NAME cli.compare_out_foreign_refused
  COMMAND bash -c "rm -rf \"$1\" && mkdir -p \"$1\" && echo mine > \"$1/notes.txt\" && \"$0\" compare --mapping exact --out \"$1\"; test $? -eq 64 && test \"$(ls -A \"$1\")\" = notes.txt"
          $<TARGET_FILE:cdprsim> ${OUT}/compare_out_foreign_refused)
add_test(NAME cli.out_is_a_file
  COMMAND bash ${EXPECT} 64 "the output path exists and is not a folder"
          $<TARGET_FILE:cdprsim> simulate cpr-a --out ${DATA}/scenario_short.yaml)
add_test(NAME cli.simulate_name_escape
  COMMAND bash -c "rm -rf \"$2\" && mkdir -p \"$2/work\" && cd \"$2/work\" && \"$0\" simulate \"$1\" >/dev/null && test -e \"cdprsim-out/___.._ESCAPED/summary.json\" && test \"$(ls -A \"$2\")\" = work && test \"$(ls -A cdprsim-out)\" = ___.._ESCAPED"
          $<TARGET_FILE:cdprsim> ${DATA}/scenario_escape.yaml ${OUT}/simulate_name_escape)
# Progress with ETA for a run longer than a second: on a terminal only
check_run(progress_simulate_piped --out ${OUT}/progress_simulate_piped --no-match "ETA"
  -- $<TARGET_FILE:cdprsim> simulate ${DATA}/scenario_progress.yaml --out ${OUT}/progress_simulate_piped)
if(SCRIPT_PROGRAM)
  add_test(NAME cli.progress_simulate_tty
    COMMAND bash ${EXPECT} 0 "paper-cpr-a: t = [0-9.]+ of 300\\.0 s \\([0-9]+ %\\), ETA [0-9]+ s" ${SCRIPT_PROGRAM} -qec
            "$<TARGET_FILE:cdprsim> simulate ${DATA}/scenario_progress.yaml --out ${OUT}/progress_simulate_tty >/dev/null"
            /dev/null)
  # on a terminal a large run asks; anything but y refuses (exit 7) and writes nothing
  add_test(NAME cli.simulate_confirm_tty_no
    COMMAND bash -c "rm -rf \"$2\"; echo n | \"$3\" -qec \"'$0' simulate '$1' --out '$2'\" /dev/null; test $? -eq 7 && ! test -e \"$2\""
            $<TARGET_FILE:cdprsim> ${DATA}/scenario_huge_duration.yaml ${OUT}/simulate_confirm_tty_no ${SCRIPT_PROGRAM})
endif()
add_test(NAME cli.folder_compare_no_version
  COMMAND bash -c "rm -rf \"$2\" && cp -a \"$1\" \"$2\" && python3 -c \"import json,sys; p=sys.argv[1]+'/comparison.json'; d=json.load(open(p)); del d['cdprsim_version']; json.dump(d, open(p,'w'))\" \"$2\" && bash \"$3\" 2 \"comparison\\.json:1:1: cdprsim_version: missing required key\" \"$0\" report \"$2\" -o \"$2.html\""
          $<TARGET_FILE:cdprsim> ${REPORTS}/compare ${OUT}/folder_compare_no_version ${EXPECT})
set_tests_properties(cli.folder_compare_no_version PROPERTIES FIXTURES_REQUIRED report_results_compare)
# after a numerical blow-up the folder is complete and consistent (no two rows with one time)
add_test(NAME cli.report_blow_up
  COMMAND bash -c "rm -rf \"$2\"; \"$0\" simulate \"$1\" --out \"$2\" >/dev/null 2>&1; test $? -eq 4 && \"$0\" report \"$2\""
          $<TARGET_FILE:cdprsim> ${DATA}/scenario_blow_up.yaml ${OUT}/report_blow_up)
add_test(NAME cli.demo_out_foreign_refused
  COMMAND bash -c "rm -rf \"$1\" && mkdir -p \"$1\" && echo mine > \"$1/index.html\" && \"$0\" demo --out \"$1\"; test $? -eq 64 && test \"$(cat \"$1/index.html\")\" = mine && test \"$(ls -A \"$1\")\" = index.html"
          $<TARGET_FILE:cdprsim> ${OUT}/demo_out_foreign_refused)
# compare stops at the interrupted run: exit 130, comparison.json (written last) lists the runs
# so far, the last one interrupted, and report accepts the folder
add_test(NAME cli.compare_sigint
  COMMAND bash -c "rm -rf \"$1\"; \"$0\" compare --out \"$1\" >/dev/null & pid=$!; for i in $(seq 1500); do test -e \"$1/cpr-c/.cdprsim\" && break; sleep 0.02; done; kill -INT $pid; wait $pid; test $? -eq 130 && python3 -c \"import json,sys; rows=json.load(open(sys.argv[1]+'/comparison.json'))['rows']; assert 3 <= len(rows) < 8, len(rows); assert rows[-1]['status'] == 'interrupted', rows[-1]['status']; assert all(r['status'] == 'completed' for r in rows[:-1])\" \"$1\" && \"$0\" report \"$1\""
          $<TARGET_FILE:cdprsim> ${OUT}/compare_sigint)
set_tests_properties(cli.compare_sigint PROPERTIES TIMEOUT 90)
include(${CMAKE_CURRENT_SOURCE_DIR}/inputs.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/workspace.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/choose.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/sweep.cmake)

# issue 14: cdprsim track (docs/tracking.md): the contract keys and columns, the report of a
# tracking folder, and bad input
check_run(track_player --out ${OUT}/track_player
  --match "view error max [0-9.]+ rad"
  --match "the object outran v_max for [0-9.]+ s"
  --contains timeseries.csv "x_ref[m],y_ref[m],z_ref[m]"
  --contains timeseries.csv ",obj_x[m],obj_y[m],target_x[m],target_y[m],target_z[m],pan[rad],tilt[rad],view_error[rad],lag[m]"
  --json-keys summary.json "limits,view_error_max,tracking,series"
  --json-gt summary.json limits.v_max.0 0
  --json-gt summary.json limits.a_max.1 0
  --json-gt summary.json limits.j_max.2 0
  --json-gt summary.json view_error_max 0
  --json-gt summary.json tracking.lag_max 0
  --json-gt summary.json tracking.target_faster_time_s 0
  --json-eq summary.json tracking.object player
  --exists report.html
  --contains report.html "\"obj_x[m]\""
  -- bash -c "$<TARGET_FILE:cdprsim> track track-player --out ${OUT}/track_player && $<TARGET_FILE:cdprsim> report ${OUT}/track_player")
cli_case(track_bad_limits 2 "track_bad.yaml:12:12: tracking.limits.a_max: must be > 0 m/s\\^2 on every axis"
  track ${DATA}/track_bad.yaml --out ${OUT}/track_bad_limits)
cli_case(track_no_block 2 "no tracking block" track cpr-a --out ${OUT}/track_no_block)
cli_case(simulate_tracking 2 "a tracking scenario .*run it with cdprsim track"
  simulate track-player --out ${OUT}/simulate_tracking)
# the report of a tracking folder (fixture of the browser test report.browser_track)
report_results(track track ${DATA}/track_report.yaml --out ${REPORTS}/track)
report_case(track track simulate)
