# pcompare end to end: the built program on pictures made by the test, checking
# its output, its exit status (0 pass, 1 fail, 2 error) and its maps.
if(TARGET pcompare)
  add_executable(pcompare_cli_test ${CMAKE_CURRENT_LIST_DIR}/pcompare_cli_test.cpp)
  target_link_libraries(pcompare_cli_test PRIVATE rad GTest::gtest_main)
  target_compile_definitions(pcompare_cli_test PRIVATE PCOMPARE_PROGRAM="$<TARGET_FILE:pcompare>"
                                                       CAPICT_SHARED_DIR="${CAPICT_SHARED_DIR}")
  add_dependencies(pcompare_cli_test pcompare)
  gtest_discover_tests(pcompare_cli_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endif()
