# Google Benchmark micro-benchmarks: one target, `footfall_microbench`.
find_package(benchmark REQUIRED)

add_executable(footfall_microbench
  core_benchmarks.cpp
)
target_link_libraries(footfall_microbench PRIVATE footfall::core benchmark::benchmark_main
                      footfall_warnings)
