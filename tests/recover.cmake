# End-to-end tests of -z, -e, -r/-ro and interrupted renders in the three
# renderers (tests/recover_cli_test.sh).
find_program(CAPICT_BASH bash)
if(CAPICT_BASH AND TARGET tpict AND TARGET apict AND TARGET capict AND TARGET getinfo)
  foreach(case depth errfile recover recover_errors signals ambient_signal)
    add_test(NAME recover.${case}
             COMMAND ${CAPICT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/recover_cli_test.sh ${case}
                     $<TARGET_FILE_DIR:tpict> $<TARGET_FILE:getinfo> ${CMAKE_CURRENT_SOURCE_DIR}/data/depth)
    set_tests_properties(recover.${case} PROPERTIES TIMEOUT 300)
  endforeach()
  # Eleven renders of 900 x 690 with -ab 1 (about 40 s in release on the
  # busy 2-core VM, minutes under the sanitizers): the release pass runs it.
  set_tests_properties(recover.signals PROPERTIES LABELS slow)
endif()
