# tpict against rpict on our own dielectric scenes (tests/data/dielectric, issue 16).
if(TARGET tpict AND TARGET pcompare)
  add_executable(dielectric_conformance_test ${CMAKE_CURRENT_LIST_DIR}/dielectric_conformance_test.cpp)
  target_link_libraries(dielectric_conformance_test PRIVATE GTest::gtest_main)
  target_include_directories(dielectric_conformance_test PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(dielectric_conformance_test PRIVATE CAPICT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             TPICT_PATH="$<TARGET_FILE:tpict>" PCOMPARE_PATH="$<TARGET_FILE:pcompare>")
  add_dependencies(dielectric_conformance_test tpict pcompare)
  gtest_discover_tests(dielectric_conformance_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
