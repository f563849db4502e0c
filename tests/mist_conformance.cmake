# tpict against rpict on our own mist and participating-medium scenes
# (tests/data/mist, issue 16): direct only, and with -ab 1 against a
# converged rpict picture.
if(TARGET tpict AND TARGET pcompare)
  add_executable(mist_conformance_test ${CMAKE_CURRENT_LIST_DIR}/mist_conformance_test.cpp)
  target_link_libraries(mist_conformance_test PRIVATE GTest::gtest_main)
  target_include_directories(mist_conformance_test PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(mist_conformance_test PRIVATE CAPICT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             TPICT_PATH="$<TARGET_FILE:tpict>" PCOMPARE_PATH="$<TARGET_FILE:pcompare>")
  add_dependencies(mist_conformance_test tpict pcompare)
  gtest_discover_tests(mist_conformance_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
