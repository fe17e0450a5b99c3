# footfall::bench — benchmark suites over terrain datasets (footfall bench):
# suite manifests, the runner, runs.csv / summary.md / ompl.log / pictures,
# and shard merging.
find_package(nlohmann_json 3 REQUIRED)
# cairo draws the suite's charts, inside suite/src/charts.cpp only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_library(footfall_bench SHARED
  suite/src/bench_json.cpp
  suite/src/charts.cpp
  suite/src/merge_outputs.cpp
  suite/src/ompl_log.cpp
  suite/src/output_folder.cpp
  suite/src/plots.cpp
  suite/src/report.cpp
  suite/src/run_suite.cpp
  suite/src/runs_csv.cpp
  suite/src/stats.cpp
  suite/src/suite_fields.cpp
  suite/src/suite_info.cpp
  suite/src/suite_manifest.cpp
  suite/src/suite_pairs.cpp
  suite/src/suite_runs.cpp
  suite/src/suite_terrains.cpp
  suite/src/summary.cpp
  suite/src/summary_cells.cpp
  suite/src/write_outputs.cpp
)
add_library(footfall::bench ALIAS footfall_bench)
set_target_properties(footfall_bench PROPERTIES OUTPUT_NAME footfall_bench
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
# suite/internal/ holds what footfall's own targets share but users should
# not build on (the runs.csv column table): seen inside this build only,
# never installed.
target_include_directories(footfall_bench PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/suite/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/suite/internal>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# footfall::core's private JSON helpers (io/json_fields.hpp: typed fields and
# the unknown-key check every JSON reader shares); not installed.
target_include_directories(footfall_bench PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)
target_link_libraries(footfall_bench
  PUBLIC footfall::core footfall::terrain footfall::planners
  PRIVATE nlohmann_json::nlohmann_json PkgConfig::CAIRO footfall_warnings)

# The sweep that chose the hand-tuned scorer's terrain weights (docs/learning.md).
add_executable(footfall_hand_sweep hand_sweep.cpp)
target_link_libraries(footfall_hand_sweep PRIVATE footfall::bench footfall_warnings)

# Google Benchmark micro-benchmarks: one target, `footfall_microbench`.
if(FOOTFALL_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(footfall_microbench
    core_benchmarks.cpp
    terrain_benchmarks.cpp
    planner_benchmarks.cpp
  )
  target_link_libraries(footfall_microbench PRIVATE footfall::core footfall::terrain footfall::planners
                        benchmark::benchmark_main
                        footfall_warnings)
endif()
