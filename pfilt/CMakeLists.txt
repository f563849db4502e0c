# pfilt: Radiance's picture filter. The library holds everything but main(), so
# that unit and conformance tests can call it directly.
add_library(pfilt_lib
  options.cpp
  lamps.cpp
  stars.cpp
  filter.cpp
  pfilt.cpp)
target_include_directories(pfilt_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pfilt_lib PUBLIC rad)

add_executable(pfilt main.cpp)
target_link_libraries(pfilt PRIVATE pfilt_lib)
install(TARGETS pfilt RUNTIME DESTINATION bin)

add_executable(pfilt_test
  options_test.cpp
  lamps_test.cpp
  stars_test.cpp
  filter_test.cpp
  pfilt_test.cpp)
target_link_libraries(pfilt_test PRIVATE pfilt_lib GTest::gtest_main)
gtest_discover_tests(pfilt_test DISCOVERY_TIMEOUT 60)
