# tpict against rpict on our own mesh scenes (tests/data/meshes, issue 15).
if(TARGET tpict AND TARGET pcompare)
  add_executable(mesh_conformance_test ${CMAKE_CURRENT_LIST_DIR}/mesh_conformance_test.cpp)
  target_link_libraries(mesh_conformance_test PRIVATE GTest::gtest_main)
  target_include_directories(mesh_conformance_test PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(mesh_conformance_test PRIVATE CAPICT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             TPICT_PATH="$<TARGET_FILE:tpict>" PCOMPARE_PATH="$<TARGET_FILE:pcompare>")
  add_dependencies(mesh_conformance_test tpict pcompare)
  gtest_discover_tests(mesh_conformance_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
