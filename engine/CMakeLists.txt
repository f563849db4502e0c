# The engine library: the ray calculation and the samplers, in folders that
# name their parts (geometry/, shading/, ambient/, sampling/; the Tracer facade
# and the types they share here). Every *.cpp there except *_test.cpp; its unit
# tests are those files. The renderers' command-line shell is the render_shell
# library in shell/; the programs (tpict, apict, capict) are in programs/.
set(ENGINE_FOLDERS . geometry shading ambient sampling)
set(ENGINE_SOURCES)
set(ENGINE_TESTS)
foreach(folder ${ENGINE_FOLDERS})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  if(tests)
    list(REMOVE_ITEM sources ${tests})
  endif()
  list(APPEND ENGINE_SOURCES ${sources})
  list(APPEND ENGINE_TESTS ${tests})
endforeach()

find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)

add_library(engine ${ENGINE_SOURCES})
target_include_directories(engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(engine PUBLIC parser rad cal bsdf embree TBB::tbb)

if(ENGINE_TESTS)
  add_executable(engine_test ${ENGINE_TESTS})
  target_link_libraries(engine_test PRIVATE engine GTest::gtest_main)
  target_compile_definitions(engine_test PRIVATE CAPICT_SHARED_DIR="${CAPICT_SHARED_DIR}"
    CAPICT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(engine_test DISCOVERY_TIMEOUT 120)
endif()

add_subdirectory(shell)
add_subdirectory(programs)
