# ctest driver: install footfall from BUILD_DIR into a fresh prefix, then
# configure, build and run tests/consumer against that prefix only.
set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix}
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
foreach(f include/footfall/model/foothold_map.hpp include/footfall/terrain/terrain.hpp
          lib/cmake/footfall/footfallConfig.cmake lib/cmake/footfall/footfallConfigVersion.cmake
          share/footfall/terrains/manifest.json bin/footfall)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the install is missing ${f}")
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
execute_process(COMMAND ${WORK_DIR}/build/consumer RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "the consumer ran and failed: ${rc}")
endif()
execute_process(COMMAND ${prefix}/bin/footfall --version RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "the installed footfall tool does not run: ${rc}")
endif()
# The installed Python module, imported from the prefix alone.
if(PYTHON)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env
                          PYTHONPATH=${prefix}/${LIBDIR}/python3/dist-packages
                          ${PYTHON} -c
                          "import footfall, footfall.plot; m = footfall.Terrain.generate('flat').sample(); assert m.valid_fraction() > 0.9; print(footfall.__file__)"
                  RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "the installed Python module does not import: ${rc}")
  endif()
endif()
