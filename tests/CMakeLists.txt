# End-to-end and conformance tests. Each part lives in its own file.
file(GLOB CAPICT_TEST_PARTS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(part ${CAPICT_TEST_PARTS})
  include(${part})
endforeach()
