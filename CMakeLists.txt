cmake_minimum_required(VERSION 3.25)
project(footfall VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Quadruped footstep planning on uneven terrain with a TD(0)-learned value")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FOOTFALL_BUILD_TESTS "Build the GoogleTest suites and register them with ctest" ON)
option(FOOTFALL_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
option(FOOTFALL_WERROR "Treat compiler warnings as errors" OFF)
option(FOOTFALL_BUILD_PYTHON "Build the Python module (pybind11)" ON)
option(FOOTFALL_BUILD_CLI "Build the footfall command-line tool" ON)
option(FOOTFALL_CHECK_HEADERS "Compile every public header on its own (tests/headers)" ON)
option(FOOTFALL_TEST_CLUSTER "Run the documented Slurm job array on a one-node cluster (tests/cluster)" ON)
option(FOOTFALL_BUILD_FUZZERS "Build the libFuzzer targets (clang; the fuzz preset)" OFF)
find_package(Doxygen QUIET)
option(FOOTFALL_BUILD_REFERENCE
       "Build the API reference (doxygen, warnings as errors) and test it (api_reference)"
       ${DOXYGEN_FOUND})
option(FOOTFALL_TEST_BROWSER "Open a 3-D plan page in headless Chromium (tests/viewer)" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)

include(GNUInstallDirs)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Warnings for project code only (third-party headers are included as SYSTEM).
add_library(footfall_warnings INTERFACE)
target_compile_options(footfall_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${FOOTFALL_WERROR}>:-Werror>)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# The folders of the installed public headers: the umbrella header and each
# component's include/. Internal helpers live in lib/internal/ instead.
set(FOOTFALL_PUBLIC_INCLUDE_DIRS ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/lib/include
    ${PROJECT_SOURCE_DIR}/terrain/include ${PROJECT_SOURCE_DIR}/planners/include
    ${PROJECT_SOURCE_DIR}/benchmarks/suite/include ${PROJECT_SOURCE_DIR}/experiments/include)

add_subdirectory(lib)
add_subdirectory(terrain)
add_subdirectory(planners)
add_subdirectory(benchmarks)  # the suite library always; micro-benchmarks by option
add_subdirectory(experiments)
add_subdirectory(bindings)

if(FOOTFALL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(FOOTFALL_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

add_subdirectory(docs)  # docs/*.md and, by option, the API reference

# ---- The installable package: find_package(footfall CONFIG REQUIRED) --------
include(CMakePackageConfigHelpers)
add_library(footfall_all INTERFACE)
add_library(footfall::footfall ALIAS footfall_all)
target_include_directories(footfall_all INTERFACE  # the umbrella header footfall/footfall.hpp
                           $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(footfall_all INTERFACE footfall_core footfall_terrain footfall_planners
                      footfall_bench footfall_experiments)
set_target_properties(footfall_core PROPERTIES EXPORT_NAME core)
set_target_properties(footfall_terrain PROPERTIES EXPORT_NAME terrain)
set_target_properties(footfall_planners PROPERTIES EXPORT_NAME planners)
set_target_properties(footfall_bench PROPERTIES EXPORT_NAME bench)
set_target_properties(footfall_experiments PROPERTIES EXPORT_NAME experiments)
set_target_properties(footfall_all PROPERTIES EXPORT_NAME footfall)
# Installed libraries find each other beside themselves ($ORIGIN), and their
# non-system dependencies (an OMPL under /opt, say) where they were linked, so
# a program in any prefix that links only footfall::planners starts without
# LD_LIBRARY_PATH. The tool and the Python module set their own RUNPATH.
set_target_properties(footfall_core footfall_terrain footfall_planners footfall_bench
                      footfall_experiments
                      PROPERTIES INSTALL_RPATH "$ORIGIN" INSTALL_RPATH_USE_LINK_PATH ON)

set(FOOTFALL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/footfall)
install(TARGETS footfall_core footfall_terrain footfall_planners footfall_bench
                footfall_experiments footfall_all
        EXPORT footfallTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(FOOTFALL_BUILD_CLI)
  install(TARGETS footfall RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
foreach(dir ${FOOTFALL_PUBLIC_INCLUDE_DIRS})
  install(DIRECTORY ${dir}/footfall DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(EXPORT footfallTargets NAMESPACE footfall:: FILE footfallTargets.cmake
        DESTINATION ${FOOTFALL_CMAKE_DIR})
configure_package_config_file(cmake/footfallConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/footfallConfig.cmake
                              INSTALL_DESTINATION ${FOOTFALL_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/footfallConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/footfallConfig.cmake
              ${PROJECT_BINARY_DIR}/footfallConfigVersion.cmake
        DESTINATION ${FOOTFALL_CMAKE_DIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/footfall)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
