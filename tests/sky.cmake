# gensky and gendaylit against real Radiance's outputs for the same command
# lines (tests/data/sky, made by its make_expected.sh), one test per case.
if(TARGET gensky AND TARGET gendaylit)
  add_executable(sky_conformance_test ${CMAKE_CURRENT_LIST_DIR}/sky_conformance_test.cpp)
  target_link_libraries(sky_conformance_test PRIVATE GTest::gtest_main)
  target_compile_definitions(sky_conformance_test PRIVATE CAPICT_SKY_DATA="${CMAKE_CURRENT_LIST_DIR}/data/sky"
                             SKY_BIN_DIR="$<TARGET_FILE_DIR:gensky>")
  add_dependencies(sky_conformance_test gensky gendaylit)
  # Listed when the tests run, so that a changed data file is seen without a rebuild.
  gtest_discover_tests(sky_conformance_test DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST)
endif()
# Our lib/ sky function files against real rcalc's values for Radiance's.
add_executable(sky_cal_test ${CMAKE_CURRENT_LIST_DIR}/sky_cal_test.cpp)
target_link_libraries(sky_cal_test PRIVATE cal GTest::gtest_main)
target_compile_definitions(sky_cal_test PRIVATE CAPICT_SKY_DATA="${CMAKE_CURRENT_LIST_DIR}/data/sky"
                           CAPICT_LIB_DIR="${PROJECT_SOURCE_DIR}/lib")
gtest_discover_tests(sky_cal_test DISCOVERY_TIMEOUT 60)
