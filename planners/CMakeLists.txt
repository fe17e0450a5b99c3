# footfall::planners — body-path prior over OMPL (private), the footstep
# planner API and the plan pictures (cairo, private). OMPL exports no CMake
# target and its OMPL_LIBRARIES list names Boost dev symlinks that Debian does
# not install; libompl.so already carries its Boost libraries as DT_NEEDED, so
# only it is linked.
find_package(ompl REQUIRED)
list(GET OMPL_LIBRARIES 0 FOOTFALL_OMPL_CORE_LIBRARY)

find_package(nlohmann_json 3 REQUIRED)

# cairo draws the plan pictures (PNG and SVG), inside plan_drawing*.cpp only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_library(footfall_planners SHARED
  src/body_feasibility.cpp
  src/body_feasibility_detail.cpp
  src/body_feasibility_queries.cpp
  src/astar_steps.cpp
  src/body_path.cpp
  src/connectivity.cpp
  src/dead_end_check.cpp
  src/footstep_planner.cpp
  src/footstep_search.cpp
  src/plan_body_path.cpp
  src/plan_drawing.cpp
  src/plan_drawing_frame.cpp
  src/plan_drawing_layout.cpp
  src/plan_drawing_world.cpp
  src/plan_export.cpp
  src/plan_io.cpp
  src/plan_refusal.cpp
  src/plan_start.cpp
  src/plan_status.cpp
  src/search_cost.cpp
  src/search_engine.cpp
  src/search_lattice.cpp
  src/search_plan.cpp
  src/search_receding.cpp
  src/step_loop.cpp
  src/traversability.cpp
)
add_library(footfall::planners ALIAS footfall_planners)
set_target_properties(footfall_planners PROPERTIES OUTPUT_NAME footfall_planners
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(footfall_planners PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(footfall_planners SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(footfall_planners
  PUBLIC footfall::core
  PRIVATE ${FOOTFALL_OMPL_CORE_LIBRARY} nlohmann_json::nlohmann_json PkgConfig::CAIRO
          footfall_warnings)
