add_subdirectory(viewer)  # the 3-D plan page (footfall_viewer), before what links it
if(FOOTFALL_BUILD_CLI)
  add_subdirectory(cli)
endif()
if(FOOTFALL_BUILD_PYTHON)
  add_subdirectory(python)
endif()
