# tpict against rpict on our own antimatter scenes (tests/data/antimatter, issue 16).
if(TARGET tpict AND TARGET pcompare)
  add_executable(antimatter_conformance_test ${CMAKE_CURRENT_LIST_DIR}/antimatter_conformance_test.cpp)
  target_link_libraries(antimatter_conformance_test PRIVATE GTest::gtest_main)
  target_include_directories(antimatter_conformance_test PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(antimatter_conformance_test PRIVATE CAPICT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             TPICT_PATH="$<TARGET_FILE:tpict>" PCOMPARE_PATH="$<TARGET_FILE:pcompare>")
  add_dependencies(antimatter_conformance_test tpict pcompare)
  gtest_discover_tests(antimatter_conformance_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
