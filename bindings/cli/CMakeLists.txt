# The `footfall` command-line tool.
find_package(nlohmann_json 3 REQUIRED)
# Header-only; Debian ships its CMake package in /usr/share/cmake/CLI11.
find_package(CLI11 2.1 CONFIG REQUIRED)

add_executable(footfall
  main.cpp
  args.cpp
  bench_command.cpp
  interrupt.cpp
  progress.cpp
  run_inputs.cpp
  model_options.cpp
  data_files.cpp
  report_table.cpp
  plan_command.cpp
  terrain_command.cpp
  scorer_comparison.cpp
  terrain_walks_table.cpp
  train_command.cpp
  walk_command.cpp
)
target_link_libraries(footfall PRIVATE footfall::core footfall::terrain footfall::planners
                      footfall::bench footfall::experiments footfall::viewer
                      nlohmann_json::nlohmann_json CLI11::CLI11 footfall_warnings)
set_target_properties(footfall PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
# Where `footfall plan --scorer learned` finds data/weights when neither
# FOOTFALL_DATA_DIR nor an installed share/footfall is there.
target_compile_definitions(footfall PRIVATE FOOTFALL_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
