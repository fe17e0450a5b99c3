# libFuzzer targets (clang only): cmake --preset fuzz. Each links the
# footfall libraries built with -fsanitize=fuzzer-no-link,address,undefined
# (the preset sets it for every target) and runs from its seed corpus in
# corpus/<target>/; scripts/run-fuzzers.sh runs each for a bounded time.
foreach(target fuzz_octree fuzz_heightmap fuzz_weights fuzz_suite fuzz_plan_request)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE footfall::core footfall::terrain footfall::planners
                        footfall::bench footfall_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
