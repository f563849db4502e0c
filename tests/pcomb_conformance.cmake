# pcomb against real pcomb: each command line of tests/data/pcomb/cases.txt
# gives real pcomb's output (header less its dates, and every data byte),
# on the small pictures there (README.md says how they were made).
add_executable(pcomb_conformance_test ${CMAKE_CURRENT_LIST_DIR}/pcomb_conformance_test.cpp)
target_link_libraries(pcomb_conformance_test PRIVATE pcomb_lib GTest::gtest_main)
target_compile_definitions(pcomb_conformance_test PRIVATE
  CAPICT_PCOMB_DATA_DIR="${CMAKE_CURRENT_LIST_DIR}/data/pcomb"
  CAPICT_LIB_DIR="${PROJECT_SOURCE_DIR}/lib")
gtest_discover_tests(pcomb_conformance_test DISCOVERY_TIMEOUT 60)
