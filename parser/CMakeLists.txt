# The scene parser: every *.cpp here except the *_test.cpp files; its unit
# tests are those files. xform and genbox programs live in parser/programs/.
file(GLOB PARSER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB PARSER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM PARSER_SOURCES ${PARSER_TESTS})

add_library(parser ${PARSER_SOURCES})
target_include_directories(parser PUBLIC ${PROJECT_SOURCE_DIR})
# rad: SceneError is a rad::FormatError; cal: the function language of
# genrev, genworm and gensurf.
target_link_libraries(parser PUBLIC rad cal)

add_subdirectory(programs)

if(PARSER_TESTS)
  add_executable(parser_test ${PARSER_TESTS})
  target_link_libraries(parser_test PRIVATE parser GTest::gtest_main)
  target_compile_definitions(parser_test PRIVATE CAPICT_SHARED_DIR="${CAPICT_SHARED_DIR}"
    CAPICT_PARSER_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data/scenes"
    CAPICT_OCTREE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data/octree"
    CAPICT_MESH_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data/meshes")
  gtest_discover_tests(parser_test DISCOVERY_TIMEOUT 60)
endif()

if(CAPICT_FUZZ)
  # Coverage feedback for libFuzzer comes from instrumenting the library too.
  target_compile_options(parser PRIVATE -fsanitize=fuzzer-no-link)
  add_subdirectory(fuzz)
endif()
