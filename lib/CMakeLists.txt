# footfall::core — the model, stability and learning. Eigen is public; CGAL and
# NLopt are private and appear only in the .cpp files that need them.
find_package(CGAL REQUIRED)
find_package(NLopt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)

add_library(footfall_core SHARED
  src/error.cpp
  src/io/atomic_file.cpp
  src/io/image.cpp
  src/io/json_fields.cpp
  src/learning/feature_scaling.cpp
  src/learning/features.cpp
  src/learning/policy.cpp
  src/learning/report_experiment.cpp
  src/learning/scorer.cpp
  src/learning/state.cpp
  src/learning/step_model.cpp
  src/learning/td0.cpp
  src/learning/trainer.cpp
  src/learning/value_function.cpp
  src/learning/walker.cpp
  src/learning/weights_io.cpp
  src/model/action_grid.cpp
  src/model/foothold_map.cpp
  src/model/foothold_presets.cpp
  src/model/level_areas.cpp
  src/model/leg.cpp
  src/model/leg_kinematics.cpp
  src/model/reference_path.cpp
  src/model/rng.cpp
  src/model/robot_model.cpp
  src/model/stance.cpp
  src/stability/com_refine.cpp
  src/stability/com_rule.cpp
  src/stability/nlopt_adapter.cpp
  src/stability/support_polygon.cpp
  src/versions.cpp
)
add_library(footfall::core ALIAS footfall_core)
set_target_properties(footfall_core PROPERTIES OUTPUT_NAME footfall_core
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
# include/ is the public API and is installed. internal/ holds helpers that
# footfall's own targets share (atomic files, name tables, parallel_for): it
# is seen inside this build only, never installed, and no public header may
# include from it.
target_include_directories(footfall_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/internal>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(footfall_core
  PUBLIC Eigen3::Eigen
  PRIVATE CGAL::CGAL NLopt::nlopt nlohmann_json::nlohmann_json ZLIB::ZLIB footfall_warnings)
