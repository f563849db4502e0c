# tpict against real rpict's -ab 0 references (one test per shared scene).
if(TARGET tpict)
  add_executable(render_conformance_test ${CMAKE_CURRENT_LIST_DIR}/render_conformance_test.cpp)
  target_link_libraries(render_conformance_test PRIVATE rad GTest::gtest_main)
  target_compile_definitions(render_conformance_test PRIVATE CAPICT_SHARED_DIR="${CAPICT_SHARED_DIR}"
                             TPICT_PATH="$<TARGET_FILE:tpict>")
  add_dependencies(render_conformance_test tpict)
  gtest_discover_tests(render_conformance_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
