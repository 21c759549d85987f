# `cdprsim choose` (docs/choose.md): files, summary keys, the script contract, determinism across
# thread counts, and refused input. Included from tests/cli/CMakeLists.txt (cli_case, check_run,
# DATA, OUT).
check_run(choose_study --out ${OUT}/choose_study
  --header choices.csv "index,rank,motor,gearbox,gear_ratio[-],drum_radius[m],drum_inertia[kg m^2],feasible,rejected_by,feasible_fraction[-],static_fraction[-],carrier_error_max[m],motor_torque_peak[N m],motor_torque_rms[N m],current_peak[A],voltage_peak[V],winding_rise_continuous[K],mass[kg],price[EUR],pareto"
  --lines choices.csv 22
  --json-keys summary.json "cdprsim_version,kind,task,ranking,pareto_front,power_comparison,by_motor,chosen,files,status"
  --json-eq summary.json kind choose
  --json-eq summary.json task nominal-power-study
  --json-eq summary.json candidates 21
  --json-eq summary.json ranking.0.motor maxon-RE40-150W-48V-148877
  --json-eq summary.json power_comparison.lower_power_wins true
  --json-eq summary.json files.run chosen/run
  --match "^ +1 maxon-"
  -- $<TARGET_FILE:cdprsim> choose nominal-power-study --threads 2 --out ${OUT}/choose_study)
# the folder the thread-count and report cases below read (the study runs once for them)
set_tests_properties(cli.choose_study PROPERTIES FIXTURES_SETUP choose_study)
# the contract for scripts: ranking entries with motor, gearbox, drum_radius, feasible_fraction,
# rejected_by when infeasible; every rejected candidate says which check rejected it
add_test(NAME cli.choose_contract
  COMMAND bash -c "\"$0\" choose nominal-power-study --json --threads 2 | python3 -c \"import json,sys; s=json.load(sys.stdin); r=s['ranking']; assert len(r)==21; [e[k] for e in r for k in ('motor','gearbox','drum_radius','feasible_fraction')]; assert all(e['rejected_by'] for e in r if not e['feasible']); assert all('rejected_by' not in e for e in r if e['feasible']); assert r[0]['feasible']\""
          $<TARGET_FILE:cdprsim>)
# the same choices.csv and ranking on 1 thread as choose_study's on 2
add_test(NAME cli.choose_threads_identical
  COMMAND bash -c "rm -rf \"$2\" && \"$0\" choose nominal-power-study --threads 1 --out \"$2\" >/dev/null && cmp \"$1/choices.csv\" \"$2/choices.csv\" && cmp \"$1/chosen/workspace/points.csv\" \"$2/chosen/workspace/points.csv\" && python3 -c \"import json,sys; a,b=(json.load(open(d+'/summary.json')) for d in sys.argv[1:]); assert (a['threads'], b['threads']) == (2, 1); [x.pop('threads') for x in (a,b)]; assert a == b\" \"$1\" \"$2\""
          $<TARGET_FILE:cdprsim> ${OUT}/choose_study ${OUT}/choose_threads_1)
set_tests_properties(cli.choose_threads_identical PROPERTIES FIXTURES_REQUIRED choose_study)
cli_case(choose_unknown_builtin 2 "no built-in task 'nominal-power'" choose nominal-power)
cli_case(choose_bad_task 2 "bad_task.yaml:4:1: v_maxx: unknown key" choose ${DATA}/bad_task.yaml)
cli_case(choose_threads_bad 64 "--threads must be 0\\.\\.1024" choose nominal-power-study --threads -1)
cli_case(choose_missing_task 64 "TASK" choose)
# report on a choose folder: the front, the chosen workspace's slices and the duty run's report
add_test(NAME cli.choose_report
  COMMAND bash -c "\"$0\" report \"$1\" | grep -q 'report.html$' && grep -q 'Pareto front' \"$1/report.html\" && grep -q 'cdprsim-workspace-view/1' \"$1/report.html\" && grep -q 'chosen/run/report.html' \"$1/report.html\" && test -s \"$1/chosen/run/report.html\""
          $<TARGET_FILE:cdprsim> ${OUT}/choose_study)
set_tests_properties(cli.choose_report PROPERTIES FIXTURES_REQUIRED choose_study)
cli_case(choose_scenario_given 2 "not a choose task file: it looks like a scenario file" choose ${PROJECT_SOURCE_DIR}/scenarios/cpr-a.yaml)
# any robot (choose_general_test.cpp): IPAnema 1 on the general plant, its chosen duty run a
# complete general-robot folder whose carrier error is the one the ranking reports, and reports
check_run(choose_general --out ${OUT}/choose_general
  --json-eq summary.json control_law computed_torque
  --json-eq summary.json model ipanema1
  --json-eq summary.json candidates 6
  --json-eq summary.json ranking.0.feasible true
  --json-eq summary.json files.run chosen/run
  --json-eq chosen/run/summary.json control_law computed_torque
  --json-eq chosen/run/summary.json status completed
  --exists chosen/workspace/points.csv
  -- $<TARGET_FILE:cdprsim> choose ${DATA}/choose_ipanema1.yaml --threads 2 --out ${OUT}/choose_general)
set_tests_properties(cli.choose_general PROPERTIES FIXTURES_SETUP choose_general)
add_test(NAME cli.choose_general_duty_is_the_run
  COMMAND python3 -c "import json,sys; s=json.load(open(sys.argv[1]+'/summary.json')); r=json.load(open(sys.argv[1]+'/chosen/run/summary.json')); d=s['ranking'][0]['duty']; assert d['carrier_error_max_m'] == r['position_error_max'], (d, r['position_error_max']); assert 'pose_kp_per_s2' in d and 'kp_V_per_rad' not in d; assert abs(s['ranking'][0]['mass_kg'] - 8 * (2.1 + 3.0)) < 1e-9"
          ${OUT}/choose_general)
set_tests_properties(cli.choose_general_duty_is_the_run PROPERTIES FIXTURES_REQUIRED choose_general)
add_test(NAME cli.choose_general_report
  COMMAND bash -c "\"$0\" report \"$1\" | grep -q 'report.html$' && \"$0\" report \"$1/chosen/run\" | grep -q 'report.html$'"
          $<TARGET_FILE:cdprsim> ${OUT}/choose_general)
set_tests_properties(cli.choose_general_report PROPERTIES FIXTURES_REQUIRED choose_general)
# a duty run estimated above 5e7 steps (an RK4 step of 1e-12 s): refused without --yes, before
# any candidate runs, and nothing written
add_test(NAME cli.choose_tiny_step_refused
  COMMAND bash -c "rm -rf \"$2\"; \"$0\" choose \"$1\" --out \"$2\" </dev/null 2>\"$2.err\"; code=$?; cat \"$2.err\"; test $code -eq 7 && grep -q 'a large run: about 1\\.93e+12 integrator steps' \"$2.err\" && ! test -e \"$2\""
          $<TARGET_FILE:cdprsim> ${DATA}/choose_tiny_step.yaml ${OUT}/choose_tiny_step)
