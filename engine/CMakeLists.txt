# The engine library: every *.cpp here except *_test.cpp; its unit tests are
# those files. Renderer programs (tpict, ...) live in engine/programs/.
file(GLOB ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB ENGINE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM ENGINE_SOURCES ${ENGINE_TESTS})

find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)

add_library(engine ${ENGINE_SOURCES})
target_include_directories(engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(engine PUBLIC parser rad embree TBB::tbb)

if(ENGINE_TESTS)
  add_executable(engine_test ${ENGINE_TESTS})
  target_link_libraries(engine_test PRIVATE engine GTest::gtest_main)
  target_compile_definitions(engine_test PRIVATE CAPICT_SHARED_DIR="${CAPICT_SHARED_DIR}")
  gtest_discover_tests(engine_test DISCOVERY_TIMEOUT 120)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/programs/CMakeLists.txt)
  add_subdirectory(programs)
endif()
