# Browser tests of the HTML reports: tests/report/report_test.mjs (node + playwright-core from
# web/node_modules) opens each report written by the cli.report_* tests in headless chromium,
# checks the DOM hooks of docs/report-format.md and saves screenshots to report-screens/.
# node and chromium are required whenever the tests are built: a missing one is an error, never a
# silently skipped test (scripts/install-deps.sh installs both).
find_program(CDPR_NODE node)
find_program(CDPR_CHROMIUM NAMES chromium chromium-browser google-chrome)
if(NOT CDPR_NODE)
  message(FATAL_ERROR "node not found: the report browser tests need Node.js. Run `make deps` "
    "(scripts/install-deps.sh), or configure with -DCDPR_BUILD_TESTS=OFF.")
endif()
if(NOT CDPR_CHROMIUM)
  message(FATAL_ERROR "chromium not found: the report browser tests need it. Run `make deps` "
    "(scripts/install-deps.sh installs Debian's chromium), set -DCDPR_CHROMIUM=/path/to/chromium, "
    "or configure with -DCDPR_BUILD_TESTS=OFF.")
endif()

set(CDPR_REPORT_TEST ${PROJECT_SOURCE_DIR}/tests/report/report_test.mjs)
if(NOT EXISTS ${CDPR_REPORT_TEST})
  message(FATAL_ERROR "${CDPR_REPORT_TEST} is missing: the report browser tests cannot run")
endif()

# report_browser_case(name results KIND [EVENT])
function(report_browser_case name results kind)
  set(events "")
  if(ARGN)
    set(events --expect-events ${ARGN})
  endif()
  add_test(NAME report.browser_${name}
    COMMAND ${CDPR_NODE} ${CDPR_REPORT_TEST} --chromium ${CDPR_CHROMIUM}
            --screenshots ${PROJECT_BINARY_DIR}/report-screens --expect-kind ${kind} ${events}
            ${CDPR_REPORT_RESULTS}/${results}/report.html
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(report.browser_${name} PROPERTIES
    FIXTURES_REQUIRED report_html_${results} TIMEOUT 180)
endfunction()
report_browser_case(simulate simulate simulate torque_limit)
report_browser_case(simulate_seed simulate-seed simulate slack_rope)
report_browser_case(compare compare compare slack_rope)
report_browser_case(cwu cwu cwu)
report_browser_case(drums drums simulate)
report_browser_case(robot robot robot)
report_browser_case(robot_ipanema1 robot-ipanema1 robot slack_rope)
report_browser_case(sweep sweep sweep)

# a cdprsim track folder (docs/tracking.md): also its tracking figures, charts and readout
add_test(NAME report.browser_track
  COMMAND ${CDPR_NODE} ${CDPR_REPORT_TEST} --chromium ${CDPR_CHROMIUM}
          --screenshots ${PROJECT_BINARY_DIR}/report-screens --expect-kind simulate --expect-tracking
          ${CDPR_REPORT_RESULTS}/track/report.html
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(report.browser_track PROPERTIES FIXTURES_REQUIRED report_html_track TIMEOUT 180)

# The workspace report's 3-D view (tests/report/workspace_test.mjs), each checked against its
# folder's points.csv and summary.json: cpr-a with the actuator criterion (cpr-a-maxon's drives),
# ipanema1 at 41^3 (the grid size the view is built for; 8 anchors, kinematic failures) and the
# chosen drive's workspace in a choose report (the same view).
# report_workspace_case(name folder points-file [DECIMATION STEP] COMMAND...): writes REPORTS/<folder> with the
# command and its report.html, then opens it.
function(report_workspace_case name folder points)
  cmake_parse_arguments(PARSE_ARGV 3 WS "" "DECIMATION" "")
  if(NOT WS_DECIMATION)
    set(WS_DECIMATION 0)
  endif()
  add_test(NAME cli.report_results_${name}
    COMMAND bash -c "out=$1 && shift && rm -rf \"$out\" && \"$0\" \"$@\" --out \"$out\" >/dev/null && \"$0\" report \"$out\" >/dev/null"
            $<TARGET_FILE:cdprsim> ${CDPR_REPORT_RESULTS}/${folder} ${WS_UNPARSED_ARGUMENTS})
  set_tests_properties(cli.report_results_${name} PROPERTIES FIXTURES_SETUP report_html_${folder})
  add_test(NAME report.browser_${name}
    COMMAND ${CDPR_NODE} ${PROJECT_SOURCE_DIR}/tests/report/workspace_test.mjs --chromium ${CDPR_CHROMIUM}
            --screenshots ${PROJECT_BINARY_DIR}/report-screens --expect-decimation ${WS_DECIMATION}
            --points ${CDPR_REPORT_RESULTS}/${folder}/${points}
            ${CDPR_REPORT_RESULTS}/${folder}/report.html
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(report.browser_${name} PROPERTIES FIXTURES_REQUIRED report_html_${folder} TIMEOUT 180)
endfunction()
report_workspace_case(workspace workspace points.csv workspace cpr-a --scenario cpr-a-maxon --resolution 9)
report_workspace_case(workspace_ipanema1_41 workspace-ipanema1-41 points.csv workspace ipanema1 --resolution 41)
# a grid beyond what the view turns smoothly (61^3 = 226 981 points): every 2nd point per axis
report_workspace_case(workspace_rscpr_61 workspace-rscpr-61 points.csv DECIMATION 2
  workspace rscpr --resolution 61)
report_workspace_case(workspace_choose choose chosen/workspace/points.csv choose nominal-power-study)
# ipanema1 with the actuator criterion on the general plant (its scenario's drives, a brisk 20 m/s^2
# so that cable_tension binds somewhere)
report_workspace_case(workspace_ipanema1_actuator workspace-ipanema1-actuator points.csv workspace ipanema1 --scenario ipanema1 --resolution 11 --a-max 20)
