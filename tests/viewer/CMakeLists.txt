# The 3-D plan page (bindings/viewer): its content (GoogleTest) and, by
# option, the page opened in headless Chromium.
add_executable(footfall_viewer_tests plan_page_test.cpp)
target_link_libraries(footfall_viewer_tests PRIVATE footfall::viewer footfall_test_support
                      nlohmann_json::nlohmann_json GTest::gtest_main footfall_warnings)
gtest_discover_tests(footfall_viewer_tests DISCOVERY_TIMEOUT 60)

if(FOOTFALL_TEST_BROWSER)
  add_executable(footfall_write_test_page write_test_page.cpp)
  target_link_libraries(footfall_write_test_page PRIVATE footfall::viewer footfall_warnings)
  set(page ${CMAKE_CURRENT_BINARY_DIR}/viewer_test_page.html)
  add_test(NAME viewer_page_written COMMAND footfall_write_test_page ${page})
  set_tests_properties(viewer_page_written PROPERTIES FIXTURES_SETUP viewer_page)
  # The screenshot stays in the build tree as the test's artefact.
  add_test(NAME viewer_in_chromium
           COMMAND ${FOOTFALL_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/open_page.mjs
                   ${PROJECT_SOURCE_DIR}/bindings/viewer ${page}
                   ${CMAKE_CURRENT_BINARY_DIR}/viewer_test_page.png)
  set_tests_properties(viewer_in_chromium PROPERTIES FIXTURES_REQUIRED viewer_page
                       SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()
