# The .rif library behind rad (variables, the options they give, views, the
# executive): every *.cpp here except the *_test.cpp files, which are its
# unit tests. The rad program lives in rif/programs/.
file(GLOB RIF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB RIF_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM RIF_SOURCES ${RIF_TESTS})

add_library(rif ${RIF_SOURCES})
target_include_directories(rif PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rif PUBLIC rad)

add_subdirectory(programs)

if(RIF_TESTS)
  add_executable(rif_test ${RIF_TESTS})
  target_link_libraries(rif_test PRIVATE rif GTest::gtest_main)
  gtest_discover_tests(rif_test DISCOVERY_TIMEOUT 60)
endif()

if(CAPICT_FUZZ)
  target_compile_options(rif PRIVATE -fsanitize=fuzzer-no-link)
  add_subdirectory(fuzz)
endif()
