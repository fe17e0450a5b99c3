# The installed headers stand alone: each public header compiles as a
# translation unit of its own, seeing only the public include folders and
# Eigen (not lib/internal/, not CGAL, OctoMap or OMPL). A header that breaks
# this fails the build. The umbrella header must include every other one
# (the umbrella_header_complete test).
set(sources)
foreach(dir ${FOOTFALL_PUBLIC_INCLUDE_DIRS})
  file(GLOB_RECURSE headers RELATIVE ${dir} CONFIGURE_DEPENDS ${dir}/footfall/*.hpp)
  foreach(header ${headers})
    string(MAKE_C_IDENTIFIER ${header} name)
    set(source ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp)
    file(CONFIGURE OUTPUT ${source} CONTENT "#include \"${header}\"\n")
    list(APPEND sources ${source})
  endforeach()
endforeach()
add_library(footfall_header_check OBJECT ${sources})
target_include_directories(footfall_header_check PRIVATE ${FOOTFALL_PUBLIC_INCLUDE_DIRS})
target_link_libraries(footfall_header_check PRIVATE Eigen3::Eigen footfall_warnings)

add_test(NAME umbrella_header_complete
         COMMAND ${CMAKE_COMMAND} "-DINCLUDE_DIRS=${FOOTFALL_PUBLIC_INCLUDE_DIRS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/umbrella_complete.cmake)
