# End-to-end tests of the programs in rad/programs (getinfo, ra_exr, ra_png):
# tests/tools_test.sh runs each case in a temporary directory against the built
# programs. The shared-picture case skips (exit 77) when ../shared is absent.
find_program(CAPICT_BASH bash)
if(CAPICT_BASH AND TARGET getinfo AND TARGET ra_exr AND TARGET ra_png)
  foreach(case getinfo_golden getinfo_errors ra_exr_roundtrip ra_exr_errors ra_png shared_pictures)
    add_test(NAME tools.${case}
             COMMAND ${CAPICT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/tools_test.sh ${case}
                     $<TARGET_FILE_DIR:getinfo> ${CAPICT_SHARED_DIR})
    set_tests_properties(tools.${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  endforeach()
endif()
