# obj2mesh end to end against real obj2mesh's meshes (tests/data/meshes).
find_program(CAPICT_BASH bash)
if(CAPICT_BASH AND TARGET obj2mesh)
  add_test(NAME obj2mesh.cli COMMAND ${CAPICT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/obj2mesh_cli_test.sh
                                     $<TARGET_FILE:obj2mesh> ${PROJECT_SOURCE_DIR}/tests/data/meshes)
  set_tests_properties(obj2mesh.cli PROPERTIES TIMEOUT 120)
endif()
