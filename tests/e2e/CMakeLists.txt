# End-to-end tests of argusd's dashboard (label "e2e"): Node scripts run by ctest.
#   e2e_plot_layout  the plot geometry of services/argusd/web/plot.js, in Node alone
#   e2e_dashboard    the real argusd (DDS domain 80 on loopback) fed the demo sample by the real
#                    `argus replay`, its page driven in Debian's headless Chromium through
#                    playwright-core; skipped (exit 77) when node_modules is missing: run
#                    `npm ci` in tests/e2e first (tests/run-all.sh does). Run directly, not
#                    with --test, so that the skip code reaches ctest
find_program(ARGUS_NODE node)
if(NOT ARGUS_NODE)
  message(STATUS "e2e tests: node not found, not registered")
  return()
endif()
add_test(NAME e2e_plot_layout COMMAND ${ARGUS_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/plot.test.mjs)
set_tests_properties(e2e_plot_layout PROPERTIES LABELS e2e TIMEOUT 60)

add_test(NAME e2e_dashboard
         COMMAND ${ARGUS_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/dashboard.test.mjs)
set_tests_properties(e2e_dashboard PROPERTIES
  LABELS e2e
  TIMEOUT 240
  SKIP_RETURN_CODE 77
  ENVIRONMENT "ARGUSD_BIN=$<TARGET_FILE:argusd>;ARGUS_BIN=$<TARGET_FILE:argus>;ARGUS_E2E_DOMAIN=80;ARGUS_E2E_OUT_DIR=${CMAKE_CURRENT_BINARY_DIR};CYCLONEDDS_URI=file://${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml")
