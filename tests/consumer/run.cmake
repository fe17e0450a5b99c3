# ctest driver: install footfall from BUILD_DIR into a fresh prefix, check what
# the install holds, then configure, build and run tests/consumer against that
# prefix only, with LD_LIBRARY_PATH unset (the libraries' RUNPATH must do).
set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix}
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
foreach(f include/footfall/footfall.hpp include/footfall/model/foothold_map.hpp
          include/footfall/terrain/terrain.hpp lib/cmake/footfall/footfallConfig.cmake
          lib/cmake/footfall/footfallConfigVersion.cmake share/footfall/terrains/manifest.json
          share/doc/footfall/LICENSE share/doc/footfall/planning.md
          share/doc/footfall/pictures/plan_stairs_up.png bin/footfall)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the install is missing ${f}")
  endif()
endforeach()
# The API reference, where the build made it (FOOTFALL_BUILD_REFERENCE).
if(REFERENCE AND NOT EXISTS ${prefix}/share/doc/footfall/reference/index.html)
  message(FATAL_ERROR "the install is missing the API reference (share/doc/footfall/reference)")
endif()

# footfall's internal headers (lib/internal/) are not installed as API.
file(GLOB_RECURSE internal RELATIVE ${INTERNAL_DIR} ${INTERNAL_DIR}/*.hpp)
if(NOT internal)
  message(FATAL_ERROR "no internal headers under ${INTERNAL_DIR}")
endif()
foreach(header ${internal})
  if(EXISTS ${prefix}/include/${header})
    message(FATAL_ERROR "the internal header ${header} is installed")
  endif()
endforeach()

# Each installed library and the tool find footfall's other libraries through
# their own RUNPATH, in the prefix: nothing is left unresolved without
# LD_LIBRARY_PATH or hint directories.
file(GLOB libraries ${prefix}/${LIBDIR}/libfootfall_*.so)
list(LENGTH libraries count)
if(NOT count EQUAL 5)  # core, terrain, planners, bench, experiments
  message(FATAL_ERROR "expected 5 installed footfall libraries, found ${count}: ${libraries}")
endif()
file(GET_RUNTIME_DEPENDENCIES LIBRARIES ${libraries} EXECUTABLES ${prefix}/bin/footfall
     RESOLVED_DEPENDENCIES_VAR resolved UNRESOLVED_DEPENDENCIES_VAR unresolved)
if(unresolved)
  message(FATAL_ERROR "the installed footfall does not find ${unresolved} by itself")
endif()
foreach(dependency ${resolved})
  get_filename_component(name ${dependency} NAME)
  if(name MATCHES "^libfootfall_" AND NOT dependency MATCHES "^${prefix}/")
    message(FATAL_ERROR "the installed footfall resolves ${name} outside its prefix: ${dependency}")
  endif()
endforeach()

execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build
                        -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
                        "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}"
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "configuring the consumer failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "building the consumer failed: ${rc}")
endif()

# Runs a program with LD_LIBRARY_PATH unset; its output must match `pattern`.
function(run_clean program pattern)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH ${program} ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${program}: ${out}${err}")
  if(rc)
    message(FATAL_ERROR "${program} ran and failed: ${rc}\n${out}${err}")
  endif()
  if(NOT out MATCHES "${pattern}")
    message(FATAL_ERROR "${program} printed '${out}', not '${pattern}'")
  endif()
endfunction()
run_clean(${WORK_DIR}/build/consumer_planners
          "^plan: success, [1-9][0-9]* steps, last foot at z = 0\\.04 m")
run_clean(${WORK_DIR}/build/consumer_all "^footfall [0-9.]+, OMPL [0-9.]+;.*plan: success")
run_clean(${prefix}/bin/footfall "^footfall [0-9.]+ \\(" --version)

# The installed Python module, imported from the prefix alone.
if(PYTHON)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH
                          PYTHONPATH=${prefix}/${LIBDIR}/python3/dist-packages
                          ${PYTHON} -c
                          "import footfall, footfall.plot; m = footfall.Terrain.generate('flat').sample(); assert m.valid_fraction() > 0.9; print(footfall.__file__)"
                  RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "the installed Python module does not import: ${rc}")
  endif()
endif()
