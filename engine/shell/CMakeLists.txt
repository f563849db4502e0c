# The renderers' command-line shell: rpict's options, the session around a
# sampler (view, scene, tracer, header), picture output and progress reports.
# Not part of the engine: nothing in engine/ includes it. Every *.cpp here
# except *_test.cpp, which are its unit tests.
file(GLOB SHELL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB SHELL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(SHELL_TESTS)
  list(REMOVE_ITEM SHELL_SOURCES ${SHELL_TESTS})
endif()
add_library(render_shell ${SHELL_SOURCES})
target_link_libraries(render_shell PUBLIC engine)

if(SHELL_TESTS)
  add_executable(render_shell_test ${SHELL_TESTS})
  target_link_libraries(render_shell_test PRIVATE render_shell GTest::gtest_main)
  gtest_discover_tests(render_shell_test DISCOVERY_TIMEOUT 120)
endif()
