# End-to-end tests of the tpict and apict programs (tests/tpict_cli_test.sh).
find_program(CAPICT_BASH bash)
if(CAPICT_BASH AND TARGET tpict AND TARGET apict AND TARGET capict AND TARGET getinfo)
  foreach(case render threads defaults errors apict ambient_file ambient_threads warnings ambient_exclude)
    add_test(NAME tpict.${case}
             COMMAND ${CAPICT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/tpict_cli_test.sh ${case}
                     $<TARGET_FILE_DIR:tpict> $<TARGET_FILE:getinfo> ${CAPICT_SHARED_DIR})
    set_tests_properties(tpict.${case} PROPERTIES TIMEOUT 300)
  endforeach()
  # Fifteen renders with the cache, at three thread counts: 11 s in release,
  # 70 s under the sanitizers, where the ambient unit tests cover the same
  # code. The release pass runs it.
  set_tests_properties(tpict.ambient_threads PROPERTIES LABELS slow)
endif()
