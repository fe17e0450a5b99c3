# The user documentation (docs/*.md and its pictures) and the API reference
# (Doxygen over the public headers), both installed under share/doc/footfall.

install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_DOCDIR}
        FILES_MATCHING PATTERN "*.md" PATTERN "*.png")

if(NOT FOOTFALL_BUILD_REFERENCE)
  return()
endif()
if(NOT DOXYGEN_FOUND)
  message(FATAL_ERROR "FOOTFALL_BUILD_REFERENCE needs doxygen (scripts/install-deps.sh "
                      "installs it), or configure with -DFOOTFALL_BUILD_REFERENCE=OFF")
endif()

# Doxygen's lists are space-separated, each path quoted.
function(footfall_doxygen_list out)
  set(items ${ARGN})
  list(TRANSFORM items PREPEND "\"")
  list(TRANSFORM items APPEND "\"")
  list(JOIN items " " joined)
  set(${out} "${joined}" PARENT_SCOPE)
endfunction()
# Every installed header folder: all of the public API is documented.
footfall_doxygen_list(FOOTFALL_REFERENCE_INPUT ${FOOTFALL_PUBLIC_INCLUDE_DIRS})

# The reference the build makes and the install copies.
set(FOOTFALL_REFERENCE_OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/reference)
configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
# The test's run: the same configuration, into a folder of its own, so that it
# never rewrites the HTML an install (tests/consumer) is copying at the time.
set(FOOTFALL_REFERENCE_OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/reference-test)
configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile.test @ONLY)

set(headers)
foreach(dir ${FOOTFALL_PUBLIC_INCLUDE_DIRS})
  file(GLOB_RECURSE dir_headers CONFIGURE_DEPENDS ${dir}/*.hpp)
  list(APPEND headers ${dir_headers})
endforeach()

set(stamp ${CMAKE_CURRENT_BINARY_DIR}/reference.stamp)
add_custom_command(OUTPUT ${stamp}
                   COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
                   COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
                   DEPENDS ${headers} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
                   WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                   COMMENT "API reference (doxygen, warnings as errors)" VERBATIM)
add_custom_target(footfall_reference ALL DEPENDS ${stamp})

if(FOOTFALL_BUILD_TESTS)
  add_test(NAME api_reference COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile.test
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()

install(DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/reference/html/
        DESTINATION ${CMAKE_INSTALL_DOCDIR}/reference)
