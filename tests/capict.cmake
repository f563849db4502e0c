# capict's guarantees, end to end (tests/capict_test.cpp).
if(TARGET capict AND TARGET tpict AND TARGET apict)
  add_executable(capict_test ${CMAKE_CURRENT_LIST_DIR}/capict_test.cpp)
  target_link_libraries(capict_test PRIVATE rad GTest::gtest_main)
  target_compile_definitions(capict_test PRIVATE RENDER_BIN="$<TARGET_FILE_DIR:capict>"
                             SHEET_BIN="$<TARGET_FILE_DIR:capict_sheet>"
                             CAPICT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(capict_test capict tpict apict capict_sheet)
  gtest_discover_tests(capict_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()
