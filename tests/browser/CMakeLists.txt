# Browser tests: the HTML report (and the labelling tool) in headless Chromium, driven by
# playwright-core from npm (tests/browser/package-lock.json). They skip (exit 77) with a message
# when node, npm or chromium is absent. The first run installs playwright-core into the build
# folder with `npm ci` (a few seconds); later runs reuse it. They run in the optimised suite
# only: each command they start has its own sanitized CLI test, and a sanitized report or
# label server takes 25 s a test in the browser.
if(MONOSCAN_SANITIZE)
  return()
endif()
foreach(test report label)
  add_test(NAME browser_${test}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:monoscan>
                   ${CMAKE_CURRENT_BINARY_DIR}/work_${test} ${test})
  set_tests_properties(browser_${test} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
endforeach()
