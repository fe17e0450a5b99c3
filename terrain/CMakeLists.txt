# footfall::terrain — terrain storage over OctoMap (private) and sampling into
# lib/'s FootholdMap. Sibling of planners/: neither includes the other.
find_package(octomap REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(footfall_terrain SHARED
  src/column_heights.cpp
  src/generators.cpp
  src/hard_heights.cpp
  src/kind_heights.cpp
  src/heightmap.cpp
  src/octree_checks.cpp
  src/terrain.cpp
)
add_library(footfall::terrain ALIAS footfall_terrain)
set_target_properties(footfall_terrain PROPERTIES OUTPUT_NAME footfall_terrain
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(footfall_terrain PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(footfall_terrain SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(footfall_terrain
  PUBLIC footfall::core
  PRIVATE ${OCTOMAP_LIBRARIES} nlohmann_json::nlohmann_json footfall_warnings)
target_compile_definitions(footfall_terrain PRIVATE FOOTFALL_OCTOMAP_VERSION="${OCTOMAP_VERSION}")
