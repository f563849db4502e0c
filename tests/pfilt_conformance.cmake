# pfilt conformance: one test per case of reference/pfilt/cases.txt, comparing
# our output with real Radiance pfilt's. Skips when the shared folder is absent.
add_executable(pfilt_conformance_test ${CMAKE_CURRENT_LIST_DIR}/pfilt_conformance_test.cpp)
target_link_libraries(pfilt_conformance_test PRIVATE pfilt_lib GTest::gtest_main)
target_compile_definitions(pfilt_conformance_test PRIVATE CAPICT_SHARED_DIR="${CAPICT_SHARED_DIR}")
gtest_discover_tests(pfilt_conformance_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
