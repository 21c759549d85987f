# `cdprsim sweep` (docs/sweep.md): the table, determinism across --jobs, shards and their merge,
# the Slurm script, an interruption and its resume, refused input. Included from
# tests/cli/CMakeLists.txt (cli_case, check_run, DATA, OUT).
set(SWEEP_STUDY ${DATA}/sweep-study.yaml)
check_run(sweep_files --out ${OUT}/sweep_files
  --header results.csv "run,model.carrier.mass,controller.kp,carrier_error_max,tension_min,status,events,message"
  --lines results.csv 5
  --exists .cdprsim
  --exists runs/run-000003/summary.json
  --json-eq index.json kind sweep
  --json-eq index.json complete true
  --json-eq index.json runs 4
  --json-eq index.json status_counts.completed 4
  --match "^sweep cli-mass-kp: 4 runs \\(4 completed\\). results: "
  -- $<TARGET_FILE:cdprsim> sweep ${SWEEP_STUDY} --out ${OUT}/sweep_files)
# the same table on 1 and 2 threads, and from two shards merged
set(SWEEP_IDENTICAL_COMMAND bash -c "rm -rf \"$2\" && mkdir -p \"$2\" && \"$0\" sweep \"$1\" --out \"$2/j1\" --jobs 1 >/dev/null && \"$0\" sweep \"$1\" --out \"$2/j2\" --jobs 2 >/dev/null && cmp \"$2/j1/results.csv\" \"$2/j2/results.csv\" && \"$0\" sweep \"$1\" --out \"$2/s1\" --shard 1/2 >/dev/null && \"$0\" sweep \"$1\" --out \"$2/s2\" --shard 2/2 >/dev/null && \"$0\" sweep merge \"$2/s2\" \"$2/s1\" --out \"$2/m\" >/dev/null && cmp \"$2/j1/results.csv\" \"$2/m/results.csv\" && cmp \"$2/j1/index.json\" \"$2/m/index.json\"")
add_test(NAME cli.sweep_jobs_and_shards_identical COMMAND ${SWEEP_IDENTICAL_COMMAND}
  $<TARGET_FILE:cdprsim> ${SWEEP_STUDY} ${OUT}/sweep_identical)
add_test(NAME cli.sweep_interrupt_resume
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_sweep_interrupt.sh ${OUT}/sweep_interrupt
  $<TARGET_FILE:cdprsim> ${DATA}/sweep-long-study.yaml)
add_test(NAME cli.sweep_slurm_script
  COMMAND bash -c "rm -rf \"$2\" && \"$0\" sweep slurm \"$1\" --shards 3 --cpus 2 --out \"$2\" | grep -q '^submit: sbatch .*/sweep.sbatch$' && grep -q '^#SBATCH --array=1-3$' \"$2/sweep.sbatch\" && grep -q -- '--shard \"$shard\"/3 --jobs .*:-2}\" --resume$' \"$2/sweep.sbatch\" && bash -n \"$2/sweep.sbatch\""
  $<TARGET_FILE:cdprsim> ${SWEEP_STUDY} ${OUT}/sweep_slurm)
# a variant above the run-size thresholds is refused with its estimate (no prompt in a sweep)
check_run(sweep_huge_variant_refused --out ${OUT}/sweep_huge_variant
  --json-eq index.json complete true
  --json-eq index.json status_counts.completed 1
  --json-eq index.json status_counts.refused 1
  --csv-column results.csv status completed,refused
  --contains results.csv "a large run: about 2e+12 integrator steps, 1e+12 rows"
  -- $<TARGET_FILE:cdprsim> sweep ${DATA}/sweep-huge-study.yaml --out ${OUT}/sweep_huge_variant)
check_run(sweep_cwu_huge_variant_refused --out ${OUT}/sweep_cwu_huge_variant
  --json-eq index.json status_counts.completed 1
  --json-eq index.json status_counts.refused 1
  --csv-column results.csv status completed,refused
  --contains results.csv "(run it alone with cdprsim cwu --yes)"
  -- $<TARGET_FILE:cdprsim> sweep ${DATA}/sweep-cwu-huge-study.yaml --out ${OUT}/sweep_cwu_huge_variant)
# refused input: a bad study (2, located), a bad command line (64), a foreign or unfinished folder
cli_case(sweep_bad_study 2 "sweep-bad-study\\.yaml:5:3: parameters\\.controller\\.kpp: no key 'kpp' under 'controller'" sweep ${DATA}/sweep-bad-study.yaml --out ${OUT}/sweep_bad)
cli_case(sweep_bad_shard 64 "--shard '3/2': i must be in 1\\.\\.N" sweep ${SWEEP_STUDY} --out ${OUT}/sweep_shard --shard 3/2)
cli_case(sweep_no_out 64 "--out DIR is required" sweep ${SWEEP_STUDY})
cli_case(sweep_no_study 64 "give a STUDY file" sweep --out ${OUT}/sweep_none)
cli_case(sweep_foreign_out 64 "not empty and is not a cdprsim result" sweep ${SWEEP_STUDY} --out ${DATA})
cli_case(sweep_merge_not_sweep 2 "not a sweep index|index\\.json" sweep merge ${DATA} --out ${OUT}/sweep_merge_bad)
# the sweep page: results for the browser test (tests/report.cmake), the kept run's own report
report_results(sweep sweep ${SWEEP_STUDY} --out ${REPORTS}/sweep)
add_test(NAME cli.report_sweep
  COMMAND bash -c "\"$0\" report \"$1\" | grep -q 'report\\.html$' && test -s \"$1/runs/run-000003/report.html\" && grep -q '\"kind\":\"sweep\"' \"$1/report.html\" && grep -q 'runs/run-000003/report.html' \"$1/report.html\""
  $<TARGET_FILE:cdprsim> ${REPORTS}/sweep)
set_tests_properties(cli.report_sweep PROPERTIES FIXTURES_REQUIRED report_results_sweep
                     FIXTURES_SETUP report_html_sweep)
# a table changed after the sweep is refused (its index records rows, bytes and CRC-32)
add_test(NAME cli.report_sweep_tampered
  COMMAND bash -c "rm -rf \"$1\" && \"$0\" sweep \"$2\" --out \"$1\" >/dev/null && echo '9,1,2,3,4,completed,,' >> \"$1/results.csv\" && bash \"$3\" 2 'results\\.csv.*does not match index\\.json' \"$0\" report \"$1\""
  $<TARGET_FILE:cdprsim> ${OUT}/sweep_tampered ${SWEEP_STUDY} ${EXPECT})
# progress with an ETA on a terminal only (script(1) gives the sweep one); piped: none
if(SCRIPT_PROGRAM)
  add_test(NAME cli.sweep_progress_tty
    COMMAND bash ${EXPECT} 0 "sweep cli-mass-kp: 4 of 4 runs \\(100 %\\), ETA 0 s" ${SCRIPT_PROGRAM} -qec
            "rm -rf ${OUT}/sweep_progress_tty && $<TARGET_FILE:cdprsim> sweep ${SWEEP_STUDY} --out ${OUT}/sweep_progress_tty >/dev/null"
            /dev/null)
endif()
check_run(sweep_progress_piped --out ${OUT}/sweep_progress_piped --no-match "ETA"
  -- $<TARGET_FILE:cdprsim> sweep ${SWEEP_STUDY} --out ${OUT}/sweep_progress_piped)

# The other bases (docs/sweep.md sec. 1.1), one study of 4 runs each: the sweep (its header,
# base_kind and the kept run's folder of that command: FILE in it), the table the same for any
# --jobs and from shards, and the report with the kept run's own report (and CHECK, a bash test
# on it in $1, if given).
function(sweep_base_cases name study header kept file)
  set(check "${ARGN}")
  if(NOT check)
    set(check "true")
  endif()
  check_run(sweep_${name} --out ${OUT}/sweep_${name}
    --header results.csv "${header}"
    --lines results.csv 5
    --exists runs/${kept}/${file}
    --json-eq index.json study.base_kind ${name}
    --json-eq index.json status_counts.completed 4
    -- $<TARGET_FILE:cdprsim> sweep ${study} --out ${OUT}/sweep_${name})
  add_test(NAME cli.sweep_${name}_jobs_and_shards_identical COMMAND ${SWEEP_IDENTICAL_COMMAND}
    $<TARGET_FILE:cdprsim> ${study} ${OUT}/sweep_${name}_identical)
  add_test(NAME cli.report_sweep_${name}
    COMMAND bash -c "rm -rf \"$1\" && \"$0\" sweep \"$2\" --out \"$1\" >/dev/null && \"$0\" report \"$1\" | grep -q 'report\\.html$' && test -s \"$1/runs/$3/report.html\" && grep -q \"runs/$3/report.html\" \"$1/report.html\" && ${check}"
    $<TARGET_FILE:cdprsim> ${OUT}/sweep_${name}_report ${study} ${kept})
endfunction()
# a CWU base told by its built-in name (its kept run's report is a CWU report)
sweep_base_cases(cwu ${DATA}/sweep-cwu-study.yaml
  "run,load.mass,controller.kp,theta_total,load_error_max,voltage_max,limits.torque_limit.peak_ratio,status,events,message"
  run-000001 timeseries.csv "grep -q winch_type \"$1/runs/run-000001/report.html\"")
# a choose base told by its file's keys (the kept choose folder's duty run gets its report too)
sweep_base_cases(choose ${DATA}/sweep-choose-study.yaml
  "run,payload_mass[1],v_max,chosen,feasible,ranking[0].feasible_fraction,ranking[0].gearbox,status,events,message"
  run-000001 choices.csv "test -s \"$1/runs/run-000001/chosen/run/report.html\"")
# a workspace base {workspace: MODEL, ...}
sweep_base_cases(workspace ${DATA}/sweep-workspace-study.yaml
  "run,model.carrier.mass,v_max,fraction.actuator,fraction.static,volume_m3.actuator,inscribed_box.volume_m3,status,events,message"
  run-000003 points.csv)
cli_case(sweep_workspace_bad_base 2 "base: the base workspace is not valid: --resolution must be 2\\.\\.201" sweep ${DATA}/sweep-bad-workspace-study.yaml --out ${OUT}/sweep_workspace_bad)
