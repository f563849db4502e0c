# rcalc: Radiance's record calculator over the cal library. The library holds
# everything but main(), so that unit tests can call it directly.
add_library(rcalc_lib rcalc.cpp format.cpp)
target_include_directories(rcalc_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rcalc_lib PUBLIC cal rad)

add_executable(rcalc main.cpp)
target_link_libraries(rcalc PRIVATE rcalc_lib)
install(TARGETS rcalc RUNTIME DESTINATION bin)

add_executable(rcalc_test rcalc_test.cpp format_test.cpp)
target_link_libraries(rcalc_test PRIVATE rcalc_lib GTest::gtest_main)
gtest_discover_tests(rcalc_test DISCOVERY_TIMEOUT 60)
