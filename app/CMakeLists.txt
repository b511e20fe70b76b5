add_subdirectory(cli)
if(APSIDA_BUILD_VIEWS)
  add_subdirectory(desktop)
endif()
