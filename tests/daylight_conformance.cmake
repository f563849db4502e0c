# tpict's daylight (gensky, gendaylit, our sky function files) against
# rpict's converged pictures of our own room (tests/data/daylight, issue 14).
if(TARGET tpict AND TARGET pfilt AND TARGET pcompare)
  add_executable(daylight_conformance_test ${CMAKE_CURRENT_LIST_DIR}/daylight_conformance_test.cpp)
  target_link_libraries(daylight_conformance_test PRIVATE GTest::gtest_main)
  target_include_directories(daylight_conformance_test PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(daylight_conformance_test PRIVATE CAPICT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             TPICT_PATH="$<TARGET_FILE:tpict>" PFILT_PATH="$<TARGET_FILE:pfilt>"
                             PCOMPARE_PATH="$<TARGET_FILE:pcompare>")
  add_dependencies(daylight_conformance_test tpict pfilt pcompare)
  gtest_discover_tests(daylight_conformance_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS slow)
endif()
