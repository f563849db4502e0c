# tpict against rpict on our own pattern scenes (tests/data/patterns, issue 14).
if(TARGET tpict AND TARGET pcompare)
  add_executable(pattern_conformance_test ${CMAKE_CURRENT_LIST_DIR}/pattern_conformance_test.cpp)
  target_link_libraries(pattern_conformance_test PRIVATE GTest::gtest_main)
  target_include_directories(pattern_conformance_test PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(pattern_conformance_test PRIVATE CAPICT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             TPICT_PATH="$<TARGET_FILE:tpict>" PCOMPARE_PATH="$<TARGET_FILE:pcompare>")
  add_dependencies(pattern_conformance_test tpict pcompare)
  gtest_discover_tests(pattern_conformance_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
