# GoogleTest suites mirroring the folders, plus the CLI tests (pytest).
find_package(GTest REQUIRED)
include(GoogleTest)
find_package(nlohmann_json 3 REQUIRED)

add_library(footfall_test_support INTERFACE)
target_compile_definitions(footfall_test_support INTERFACE
  FOOTFALL_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_include_directories(footfall_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(footfall_core_tests
  lib/error_test.cpp
  lib/name_table_test.cpp
  lib/leg_kinematics_test.cpp
  lib/action_grid_test.cpp
  lib/stance_test.cpp
  lib/reference_path_test.cpp
  lib/support_polygon_test.cpp
  lib/com_rule_test.cpp
  lib/com_refine_test.cpp
  lib/step_model_test.cpp
  lib/features_test.cpp
  lib/foothold_map_test.cpp
  lib/step_model_terrain_test.cpp
  lib/td0_test.cpp
  lib/scorer_test.cpp
  lib/policy_test.cpp
  lib/trainer_test.cpp
  lib/weights_io_test.cpp
  lib/io_limits_test.cpp
  lib/json_keys_test.cpp
  lib/report_experiment_test.cpp
)
target_link_libraries(footfall_core_tests PRIVATE footfall::core footfall_test_support
                      nlohmann_json::nlohmann_json
                      GTest::gtest_main footfall_warnings)
# json_keys_test reads footfall::core's private JSON helpers.
target_include_directories(footfall_core_tests PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)
gtest_discover_tests(footfall_core_tests DISCOVERY_TIMEOUT 60)

add_executable(footfall_terrain_tests
  terrain/terrain_test.cpp
  terrain/generators_test.cpp
  terrain/manifest_test.cpp
  terrain/real_map_footholds_test.cpp
  terrain/limits_test.cpp
  terrain/quiet_library_test.cpp
)
target_link_libraries(footfall_terrain_tests PRIVATE footfall::terrain footfall_test_support
                      nlohmann_json::nlohmann_json
                      GTest::gtest_main footfall_warnings)
gtest_discover_tests(footfall_terrain_tests DISCOVERY_TIMEOUT 60)

# The picture test reads its PNGs back with cairo.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_executable(footfall_planners_tests planners/ompl_info_test.cpp planners/footstep_planner_test.cpp planners/body_path_test.cpp
               planners/body_feasibility_test.cpp planners/connectivity_test.cpp
               planners/footstep_search_test.cpp planners/plan_drawing_test.cpp
               planners/recorded_plans_test.cpp planners/plan_export_test.cpp)
target_link_libraries(footfall_planners_tests PRIVATE footfall::planners footfall::terrain
                      footfall_test_support nlohmann_json::nlohmann_json GTest::gtest_main
                      PkgConfig::CAIRO footfall_warnings)
# recorded_plans_test's fixture.
target_compile_definitions(footfall_planners_tests PRIVATE
  FOOTFALL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(footfall_planners_tests DISCOVERY_TIMEOUT 60)

add_executable(footfall_experiments_tests experiments/generated_map_test.cpp
               experiments/terrain_walks_test.cpp experiments/navigation_training_test.cpp)
target_link_libraries(footfall_experiments_tests PRIVATE footfall::experiments
                      GTest::gtest_main footfall_warnings)
gtest_discover_tests(footfall_experiments_tests DISCOVERY_TIMEOUT 60)

add_executable(footfall_bench_tests bench/suite_test.cpp bench/suite_keys_test.cpp
                                   bench/output_folder_test.cpp bench/charts_test.cpp)
target_link_libraries(footfall_bench_tests PRIVATE footfall::bench footfall_test_support
                      nlohmann_json::nlohmann_json GTest::gtest_main PkgConfig::CAIRO
                      footfall_warnings)
# charts_test reads the chart layout and scorer colours (charts.hpp, private)
# and its PNGs back with cairo.
target_include_directories(footfall_bench_tests PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks/suite/src)
gtest_discover_tests(footfall_bench_tests DISCOVERY_TIMEOUT 60)

# The CLI end to end: exit codes, messages and outputs. Debian's python3 (with
# pytest) is pinned because another python3 may come first on PATH.
find_program(FOOTFALL_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FOOTFALL_PYTHON3)
  find_program(FOOTFALL_PYTHON3 NAMES python3 REQUIRED)
endif()
add_test(NAME cli_tests
         COMMAND ${FOOTFALL_PYTHON3} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/cli)
# The longest test first, so the others fill the second core beside it.
set_tests_properties(cli_tests PROPERTIES COST 1000
  ENVIRONMENT "FOOTFALL_CLI=$<TARGET_FILE:footfall>;FOOTFALL_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
add_subdirectory(readme)
add_subdirectory(viewer)  # the 3-D plan page: its content, and by option in Chromium
# The Slurm job array of docs/benchmarks.md on a one-node cluster the test
# starts (root only; skipped, saying why, elsewhere). Like the header check, a
# property of the docs and the CLI: the sanitizer presets leave it to the first pass.
if(FOOTFALL_TEST_CLUSTER)
  add_test(NAME slurm_cluster
           COMMAND ${FOOTFALL_PYTHON3} -m pytest -q -rs -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/cluster)
  set_tests_properties(slurm_cluster PROPERTIES TIMEOUT 600 SKIP_REGULAR_EXPRESSION "SKIPPED"
    ENVIRONMENT "FOOTFALL_CLI=$<TARGET_FILE:footfall>;FOOTFALL_DATA_DIR=${PROJECT_SOURCE_DIR}/data;FOOTFALL_DOCS=${PROJECT_SOURCE_DIR}/docs/benchmarks.md;PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}/cli")
endif()
# Each public header compiled on its own: a property of the sources, the same
# in every build type, so the sanitizer presets leave it to the first pass.
if(FOOTFALL_CHECK_HEADERS)
  add_subdirectory(headers)
endif()

# The Python module from the build tree (not in the sanitizer presets: an
# instrumented module cannot load into an uninstrumented interpreter).
if(FOOTFALL_BUILD_PYTHON)
  add_test(NAME python_tests
           COMMAND ${FOOTFALL_PYTHON3} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_tests PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;FOOTFALL_CLI=$<TARGET_FILE:footfall>;FOOTFALL_DATA_DIR=${PROJECT_SOURCE_DIR}/data;README=${PROJECT_SOURCE_DIR}/README.md;FOOTFALL_BUILD_DIR=${PROJECT_BINARY_DIR}")
endif()

# The installed package, used from outside: install into a fresh prefix, then
# build and run tests/consumer against it (find_package(footfall CONFIG)),
# with this build's compiler flags (the sanitizer presets need them).
add_test(NAME consumer_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DINTERNAL_DIR=${PROJECT_SOURCE_DIR}/lib/internal
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
                 "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
                 -DREFERENCE=${FOOTFALL_BUILD_REFERENCE}
                 "-DPYTHON=$<$<BOOL:${FOOTFALL_BUILD_PYTHON}>:${FOOTFALL_PYTHON3}>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(consumer_package PROPERTIES TIMEOUT 600)
