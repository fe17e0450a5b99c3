# Google Benchmark micro-benchmarks: one target, `footfall_microbench`.
find_package(benchmark REQUIRED)

add_executable(footfall_microbench
  core_benchmarks.cpp
  terrain_benchmarks.cpp
  planner_benchmarks.cpp
)
target_link_libraries(footfall_microbench PRIVATE footfall::core footfall::terrain footfall::planners
                      benchmark::benchmark_main
                      footfall_warnings)
