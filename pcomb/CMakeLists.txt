# pcomb: Radiance's picture combiner over rad/ (pictures) and cal/ (the
# function language). The library holds everything but main().
find_package(Threads REQUIRED)
add_library(pcomb_lib pcomb.cpp input.cpp)
target_include_directories(pcomb_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pcomb_lib PUBLIC cal rad Threads::Threads)

add_executable(pcomb main.cpp)
target_link_libraries(pcomb PRIVATE pcomb_lib)
install(TARGETS pcomb RUNTIME DESTINATION bin)

add_executable(pcomb_test pcomb_test.cpp)
target_link_libraries(pcomb_test PRIVATE pcomb_lib GTest::gtest_main)
gtest_discover_tests(pcomb_test DISCOVERY_TIMEOUT 60)
