# footfall::experiments — the experiments behind the CLI's presets that train
# and walk on generated terrain (core + terrain; no third-party header).
add_library(footfall_experiments SHARED
  src/generated_map.cpp
  src/navigation_training.cpp
  src/terrain_walks.cpp
)
add_library(footfall::experiments ALIAS footfall_experiments)
set_target_properties(footfall_experiments PROPERTIES OUTPUT_NAME footfall_experiments
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(footfall_experiments PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(footfall_experiments
  PUBLIC footfall::core footfall::terrain
  PRIVATE footfall_warnings)
