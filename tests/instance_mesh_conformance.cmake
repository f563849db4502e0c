# tpict on meshes inside instanced octrees and text patterns in instances and
# on meshes (tests/data/instance_meshes, issue 15): against real rpict and
# against the same scene flattened with xform.
if(TARGET tpict AND TARGET pcompare)
  add_executable(instance_mesh_conformance_test ${CMAKE_CURRENT_LIST_DIR}/instance_mesh_conformance_test.cpp)
  target_link_libraries(instance_mesh_conformance_test PRIVATE GTest::gtest_main)
  target_include_directories(instance_mesh_conformance_test PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(instance_mesh_conformance_test PRIVATE CAPICT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             TPICT_PATH="$<TARGET_FILE:tpict>" PCOMPARE_PATH="$<TARGET_FILE:pcompare>")
  add_dependencies(instance_mesh_conformance_test tpict pcompare)
  gtest_discover_tests(instance_mesh_conformance_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
