# Octrees and inline commands as the renderers' scene arguments
# (tests/octree_input_test.sh, data in tests/data/octree).
find_program(CAPICT_BASH bash)
if(CAPICT_BASH AND TARGET tpict AND TARGET capict AND TARGET apict AND TARGET getinfo AND TARGET xform)
  foreach(case identity cube header errors instances stdin commands)
    add_test(NAME octree_input.${case}
             COMMAND ${CAPICT_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/octree_input_test.sh ${case}
                     $<TARGET_FILE_DIR:tpict> $<TARGET_FILE:getinfo> ${CMAKE_CURRENT_SOURCE_DIR}/data/octree
                     $<TARGET_FILE:xform>)
    set_tests_properties(octree_input.${case} PROPERTIES TIMEOUT 300)
  endforeach()
endif()
