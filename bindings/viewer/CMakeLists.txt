# footfall_viewer — the 3-D plan page (footfall/viewer/plan_page.hpp). The page
# template gets three.js, its core and the orbit controls from node_modules
# (npm ci, pinned by package-lock.json; scripts/install-deps.sh runs it)
# inlined at build time by page/make_page.mjs, and the result is assembled
# into the library, so a written page needs no network and no file beside it.
find_program(FOOTFALL_NODE NAMES node nodejs)
set(FOOTFALL_THREE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/three)
if(NOT FOOTFALL_NODE OR NOT EXISTS ${FOOTFALL_THREE_DIR}/build/three.module.js)
  message(FATAL_ERROR "The 3-D viewer needs Node and three.js from npm in "
          "${CMAKE_CURRENT_SOURCE_DIR}/node_modules: run scripts/install-deps.sh "
          "(it runs npm ci there)")
endif()

set(FOOTFALL_VIEWER_PAGE ${CMAKE_CURRENT_BINARY_DIR}/plan_page.html)
add_custom_command(
  OUTPUT ${FOOTFALL_VIEWER_PAGE}
  COMMAND ${FOOTFALL_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/page/make_page.mjs
          ${CMAKE_CURRENT_SOURCE_DIR}/page/plan_page.html ${CMAKE_CURRENT_SOURCE_DIR}/page/viewer.js
          ${FOOTFALL_THREE_DIR} ${FOOTFALL_VIEWER_PAGE}
  DEPENDS page/make_page.mjs page/plan_page.html page/viewer.js
          ${FOOTFALL_THREE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "Inlining three.js into the plan page template" VERBATIM)
add_custom_target(footfall_viewer_page DEPENDS ${FOOTFALL_VIEWER_PAGE})

find_package(nlohmann_json 3 REQUIRED)
add_library(footfall_viewer STATIC src/plan_page.cpp src/page_template.cpp)
add_library(footfall::viewer ALIAS footfall_viewer)
add_dependencies(footfall_viewer footfall_viewer_page)
set_source_files_properties(src/page_template.cpp PROPERTIES
  OBJECT_DEPENDS ${FOOTFALL_VIEWER_PAGE}
  COMPILE_DEFINITIONS "FOOTFALL_VIEWER_PAGE=\"${FOOTFALL_VIEWER_PAGE}\"")
target_include_directories(footfall_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(footfall_viewer PUBLIC footfall::planners
                      PRIVATE footfall::core nlohmann_json::nlohmann_json footfall_warnings)
