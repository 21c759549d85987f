# `cdprsim workspace` (docs/workspace.md): files, summary keys, determinism across thread counts,
# and refused input. Included from tests/cli/CMakeLists.txt (cli_case, check_run, DATA, OUT).
set(WS_HEADER "x[m],y[m],z[m],kinematic,wrench_feasible,wrench_closure,binding")
check_run(workspace_files --out ${OUT}/workspace_files
  --header points.csv "${WS_HEADER}"
  --lines points.csv 126
  --exists .cdprsim
  --json-keys summary.json "cdprsim_version,model,resolution,counts,volume_m3,fraction,inscribed_box,binding,binding_vertices,status"
  --json-eq summary.json status complete
  --json-eq summary.json resolution 5
  --json-eq summary.json points 125
  --json-eq summary.json files.points points.csv
  --match "^wrench_feasible +[0-9]+ "
  --match "^results: .*/points\\.csv"
  -- $<TARGET_FILE:cdprsim> workspace rscpr --resolution 5 --out ${OUT}/workspace_files)
check_run(workspace_rigid_box --out ${OUT}/workspace_rigid_box
  --json-eq summary.json wrench_box.vertices 64
  --json-eq summary.json orientation_rpy_rad.2 0.1
  --json-eq summary.json tension_bounds.1 720.0
  --json-gt summary.json fraction.static 0.01
  --json-gt summary.json inscribed_box.volume_m3 0
  --match "\"actuator\": null"
  -- $<TARGET_FILE:cdprsim> workspace ipanema1 --resolution 7 --wrench-box 10 10 10 1 1 1
     --orientation 0 0 0.1 --out ${OUT}/workspace_rigid_box --json)
cli_case(workspace_json 0 "\"status\": \"complete\"" workspace cpr-a --resolution 4 --json)
cli_case(workspace_file_model 0 "\"model_source\": \".*models/cogiro.yaml\"" workspace ${PROJECT_SOURCE_DIR}/models/cogiro.yaml --resolution 3 --json)
# the same points.csv and summary (less the timing) on 1 and 2 threads
add_test(NAME cli.workspace_threads_identical
  COMMAND bash -c "rm -rf \"$1\" \"$2\" && \"$0\" workspace ipanema1 --resolution 9 --wrench-box 5 5 5 0.5 0.5 0.5 --threads 1 --out \"$1\" >/dev/null && \"$0\" workspace ipanema1 --resolution 9 --wrench-box 5 5 5 0.5 0.5 0.5 --threads 2 --out \"$2\" >/dev/null && cmp \"$1/points.csv\" \"$2/points.csv\" && python3 -c \"import json,sys; a,b=(json.load(open(d+'/summary.json')) for d in sys.argv[1:]); [x.pop(k) for x in (a,b) for k in ('wall_time_s','points_per_s','threads')]; assert a == b\" \"$1\" \"$2\""
          $<TARGET_FILE:cdprsim> ${OUT}/workspace_threads_1 ${OUT}/workspace_threads_2)
# refused input: usage (64) and model errors (2)
cli_case(workspace_resolution_low 64 "--resolution must be 2\\.\\.201 points per axis, got 1" workspace rscpr --resolution 1)
cli_case(workspace_resolution_high 64 "--resolution must be 2\\.\\.201 points per axis, got 500" workspace rscpr --resolution 500)
cli_case(workspace_resolution_text 64 "resolution" workspace rscpr --resolution many)
cli_case(workspace_box_negative 64 "--wrench-box are half-widths and must be >= 0, got -1" workspace ipanema1 --wrench-box 1 1 -1 0 0 0)
cli_case(workspace_box_nan 64 "--wrench-box must be finite numbers" workspace ipanema1 --wrench-box 1 nan 1 0 0 0)
cli_case(workspace_box_count 64 "wrench-box" workspace ipanema1 --wrench-box 1 1 1)
cli_case(workspace_box_huge 64 "is out of range" workspace ipanema1 --wrench-box 1e12 0 0 0 0 0)
cli_case(workspace_point_mass_moment 64 "model 'rscpr' is a point-mass carrier, which takes no moment" workspace rscpr --wrench-box 1 1 1 0 0 1)
cli_case(workspace_point_mass_orientation 64 "--orientation applies to rigid-body models only" workspace cpr-b --orientation 0 0 0.1)
cli_case(workspace_threads_bad 64 "--threads must be 0\\.\\.1024" workspace rscpr --threads -2)
cli_case(workspace_bad_model_file 2 "negative_radius.yaml:17:39" workspace ${DATA}/negative_radius.yaml)
cli_case(workspace_unknown_builtin 2 "no built-in model" workspace cpr-z)
cli_case(workspace_missing_model 64 "MODEL" workspace)
# a non-empty folder that is not a cdprsim result is refused and left as it was; an earlier
# result is replaced
add_test(NAME cli.workspace_out_foreign_refused
  COMMAND bash -c "rm -rf \"$1\" && mkdir -p \"$1\" && echo mine > \"$1/notes.txt\" && \"$0\" workspace rscpr --resolution 3 --out \"$1\"; test $? -eq 64 && test \"$(ls -A \"$1\")\" = notes.txt"
          $<TARGET_FILE:cdprsim> ${OUT}/workspace_out_foreign)
add_test(NAME cli.workspace_out_rerun
  COMMAND bash -c "rm -rf \"$1\" && \"$0\" workspace rscpr --resolution 3 --out \"$1\" >/dev/null && \"$0\" workspace rscpr --resolution 4 --out \"$1\" >/dev/null && test $(wc -l < \"$1/points.csv\") -eq 65 && grep -q '\"resolution\": 4' \"$1/summary.json\""
          $<TARGET_FILE:cdprsim> ${OUT}/workspace_out_rerun)
# the actuator criterion (issue 12): a scenario's drives, its task and disturbance
check_run(workspace_actuator --out ${OUT}/workspace_actuator
  --header points.csv "${WS_HEADER},actuator,actuator_binding,actuator_ratio"
  --lines points.csv 217
  --json-gt summary.json fraction.actuator 0.001
  --json-gt summary.json fraction.static 0.01
  --json-eq summary.json wrench_box.vertices 2
  --json-eq summary.json actuator.directions grid26
  --match "^actuator +[0-9]+ "
  -- $<TARGET_FILE:cdprsim> workspace cpr-a --scenario cpr-a-maxon --resolution 6 --out ${OUT}/workspace_actuator)
cli_case(workspace_actuator_json 0 "\"actuator\": 0\\.[0-9]+" workspace cpr-a --scenario cpr-a-maxon --resolution 4 --v-max 0.2 --a-max 0.5 --direction 1 0 0 --json)
cli_case(workspace_actuator_model_mismatch 64 "scenario 'paper-cpr-a-maxon' runs model 'cpr-a', not 'rscpr'" workspace rscpr --scenario cpr-a-maxon)
cli_case(workspace_actuator_speed_bad 64 "--v-max must be a finite number" workspace cpr-a --scenario cpr-a-maxon --v-max -1)
cli_case(workspace_actuator_direction_zero 64 "--direction must not be 0 0 0" workspace cpr-a --scenario cpr-a-maxon --direction 0 0 0)
cli_case(workspace_actuator_no_drives 64 "need drives: give --scenario" workspace rscpr --direction 1 0 0)
add_test(NAME cli.workspace_actuator_threads_identical
  COMMAND bash -c "rm -rf \"$1\" \"$2\" && \"$0\" workspace cpr-a --scenario cpr-a-maxon --resolution 9 --threads 1 --out \"$1\" >/dev/null && \"$0\" workspace cpr-a --scenario cpr-a-maxon --resolution 9 --threads 2 --out \"$2\" >/dev/null && cmp \"$1/points.csv\" \"$2/points.csv\""
          $<TARGET_FILE:cdprsim> ${OUT}/workspace_actuator_threads_1 ${OUT}/workspace_actuator_threads_2)
# report on a workspace folder: fractions, the 3-D view and z-slices (their data block) with the
# binding limits
add_test(NAME cli.workspace_report
  COMMAND bash -c "rm -rf \"$1\" && \"$0\" workspace cpr-a --scenario cpr-a-maxon --resolution 5 --out \"$1\" >/dev/null && \"$0\" report \"$1\" | grep -q 'report.html$' && grep -q 'cdprsim-workspace-view/1' \"$1/report.html\" && grep -q 'continuous_current' \"$1/report.html\""
          $<TARGET_FILE:cdprsim> ${OUT}/workspace_report)
# the report refuses a points.csv whose row is off the grid (exit 2, file:line), and the summary
# names the anchors the report's view draws
add_test(NAME cli.workspace_report_off_grid
  COMMAND bash -c "rm -rf \"$1\" && \"$0\" workspace rscpr --resolution 3 --out \"$1\" >/dev/null && grep -q '\"p_m\": \\[' \"$1/summary.json\" && sed -i '5s/^[^,]*,/9.5,/' \"$1/points.csv\" && bash \"$2\" 2 'points\\.csv:5:1: .*off the grid' \"$0\" report \"$1\""
          $<TARGET_FILE:cdprsim> ${OUT}/workspace_report_off_grid ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
# a point-mass model whose winches declare motors is judged on them (hold only without a task)
cli_case(workspace_model_drives 0 "\"drives\": \"model\"" workspace ${PROJECT_SOURCE_DIR}/docs/examples/annotated-model.yaml --resolution 4 --json)
cli_case(workspace_model_drives_moving 0 "actuator binding: .*amplifier_current:M3" workspace ${PROJECT_SOURCE_DIR}/docs/examples/annotated-model.yaml --resolution 5 --v-max 0.3 --a-max 0.5)
# a scenario whose reference is too long to sample at every control instant is refused, not
# sampled for ever (1e9 s at 1 ms: 1e12 instants)
cli_case(workspace_actuator_scenario_too_long 64 "its 1e\\+09 s at a 0\\.001 s control period are 1e\\+12 instants" workspace cpr-a --scenario ${DATA}/scenario_huge_duration.yaml --resolution 3)
# the actuator criterion of any robot (issues 11, 12): IPAnema 1 on the drives of its scenario,
# demands from the general plant's inverse dynamics; the report opens with the binding limits;
# identical for 1 and 2 threads; a scenario of another model and point-mass-only options refused
check_run(workspace_actuator_ipanema1 --out ${OUT}/workspace_actuator_ipanema1
  --header points.csv "${WS_HEADER},actuator,actuator_binding,actuator_ratio"
  --lines points.csv 1332
  --json-gt summary.json fraction.actuator 0.01
  --json-gt summary.json fraction.static 0.1
  --json-eq summary.json wrench_box.vertices 2
  --json-eq summary.json actuator.drives scenario
  --json-eq summary.json actuator.mapping exact
  --match "^actuator +[0-9]+ "
  --match "actuator binding: .*:W[1-8]"
  -- $<TARGET_FILE:cdprsim> workspace ipanema1 --scenario ${PROJECT_SOURCE_DIR}/scenarios/ipanema1.yaml --resolution 11 --out ${OUT}/workspace_actuator_ipanema1)
add_test(NAME cli.workspace_actuator_ipanema1_report
  COMMAND bash -c "rm -rf \"$1\" && \"$0\" workspace ipanema1 --scenario ipanema1 --resolution 11 --a-max 20 --out \"$1\" >/dev/null && grep -q 'cable_tension:W' \"$1/points.csv\" && grep -q '\"cable_tension:W' \"$1/summary.json\" && ! grep -q 'inf' \"$1/points.csv\" && \"$0\" report \"$1\" | grep -q 'report.html$' && grep -q 'cdprsim-workspace-view/1' \"$1/report.html\" && grep -q 'cable_tension' \"$1/report.html\""
          $<TARGET_FILE:cdprsim> ${OUT}/workspace_actuator_ipanema1_report)
add_test(NAME cli.workspace_actuator_ipanema1_threads_identical
  COMMAND bash -c "rm -rf \"$1\" \"$2\" && \"$0\" workspace ipanema1 --scenario ipanema1 --resolution 9 --threads 1 --out \"$1\" >/dev/null && \"$0\" workspace ipanema1 --scenario ipanema1 --resolution 9 --threads 2 --out \"$2\" >/dev/null && cmp \"$1/points.csv\" \"$2/points.csv\" && python3 -c \"import json,sys; a,b=(json.load(open(d+'/summary.json')) for d in sys.argv[1:]); [x.pop(k) for x in (a,b) for k in ('wall_time_s','points_per_s','threads')]; assert a == b and a['fraction']['actuator'] is not None\" \"$1\" \"$2\""
          $<TARGET_FILE:cdprsim> ${OUT}/workspace_actuator_ipanema1_t1 ${OUT}/workspace_actuator_ipanema1_t2)
cli_case(workspace_actuator_other_robot 64 "scenario 'ipanema1' runs model 'ipanema1', not 'cogiro'. the actuator criterion takes a scenario of the same model" workspace cogiro --scenario ipanema1 --resolution 3)
cli_case(workspace_actuator_point_mass_orientation 64 "--orientation applies to rigid-body models only" workspace cpr-a --scenario cpr-a-maxon --orientation 0 0 0.1)
cli_case(workspace_actuator_rigid_no_drives 64 "need drives: give --scenario \\(model 'ipanema1' declares no motors\\)" workspace ipanema1 --v-max 0.2)
cli_case(workspace_actuator_greenhouse 0 "\"actuator\": 0" workspace greenhouse --scenario greenhouse --resolution 3 --json)
# a rigid-body model whose winches declare motors is judged on them without a scenario (hold only
# unless --v-max / --a-max)
cli_case(workspace_model_drives_rigid 0 "\"drives\": \"model\"" workspace ${DATA}/ipanema1_model_motors.yaml --resolution 4 --json)
cli_case(workspace_model_drives_rigid_moving 0 "actuator binding: .*:W[1-8]" workspace ${DATA}/ipanema1_model_motors.yaml --resolution 5 --v-max 0.2 --a-max 0.5)
