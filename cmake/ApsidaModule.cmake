# A program module (a MODULE library dlopen'ed by a program: the passport, the CLI's command
# line): one exported symbol, the copies of core and io inside hidden, every symbol resolved at
# link time, built into lib/apsida/ and installed there, where the programs look for it
# (bin/../lib/apsida, or the build tree's). The project's options as for any target.
function(apsida_program_module target)
  set_target_properties(${target} PROPERTIES
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/apsida)
  target_link_options(${target} PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
  apsida_target_options(${target})
  install(TARGETS ${target} LIBRARY DESTINATION lib/apsida)
endfunction()
