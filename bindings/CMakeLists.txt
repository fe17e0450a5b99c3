add_subdirectory(cli)
if(FOOTFALL_BUILD_PYTHON)
  add_subdirectory(python)
endif()
