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
