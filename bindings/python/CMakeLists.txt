# The Python module `footfall` (pybind11 from Debian). The package in the
# build tree is ${PROJECT_BINARY_DIR}/python/footfall: put ${PROJECT_BINARY_DIR}/python
# on PYTHONPATH to import it there.
find_program(FOOTFALL_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FOOTFALL_PYTHON3)
  find_program(FOOTFALL_PYTHON3 NAMES python3 REQUIRED)
endif()
# Debian's interpreter, not one that comes first on PATH (api-crib §1.6);
# FindPython before pybind11 so pybind11 uses it.
set(Python3_EXECUTABLE ${FOOTFALL_PYTHON3})
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

set(FOOTFALL_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/footfall)
pybind11_add_module(footfall_python MODULE
  src/module.cpp
  src/errors.cpp
  src/heights.cpp
  src/model.cpp
  src/terrain.cpp
  src/learning.cpp
  src/planning.cpp
  src/bench.cpp
  src/experiments.cpp
  src/viewer.cpp
)
set_target_properties(footfall_python PROPERTIES OUTPUT_NAME _footfall
                      LIBRARY_OUTPUT_DIRECTORY ${FOOTFALL_PYTHON_DIR}
                      # the libraries where CMake installs them (<libdir>), or beside
                      # the module, where a wheel (setup.py) puts them
                      INSTALL_RPATH "$ORIGIN/../../..;$ORIGIN")
target_link_libraries(footfall_python PRIVATE footfall::core footfall::terrain footfall::planners
                      footfall::bench footfall::experiments footfall::viewer
                      footfall_warnings)
target_compile_definitions(footfall_python PRIVATE
  FOOTFALL_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
set(FOOTFALL_PYTHON_FILES __init__.py plot.py py.typed)
foreach(f ${FOOTFALL_PYTHON_FILES})
  configure_file(footfall/${f} ${FOOTFALL_PYTHON_DIR}/${f} COPYONLY)
endforeach()
# The type stub comes from the built module itself (its pybind11 signatures).
add_custom_command(TARGET footfall_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python
          ${FOOTFALL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/make_stubs.py
          ${FOOTFALL_PYTHON_DIR}/_footfall.pyi
  COMMENT "Writing the type stub _footfall.pyi" VERBATIM)

set(FOOTFALL_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/footfall)
install(TARGETS footfall_python LIBRARY DESTINATION ${FOOTFALL_PYTHON_INSTALL_DIR})
list(TRANSFORM FOOTFALL_PYTHON_FILES PREPEND footfall/ OUTPUT_VARIABLE FOOTFALL_PYTHON_SOURCES)
install(FILES ${FOOTFALL_PYTHON_SOURCES} ${FOOTFALL_PYTHON_DIR}/_footfall.pyi
        DESTINATION ${FOOTFALL_PYTHON_INSTALL_DIR})
