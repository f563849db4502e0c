# The camera options of the three renderers (issue 18, part 2): -i, the
# -x -y -pa rules (tests/camera_test.sh), and -i against real rpict.
find_program(CAMERA_BASH bash)
if(CAMERA_BASH AND TARGET tpict AND TARGET apict AND TARGET capict AND TARGET getinfo AND TARGET pcomb
   AND TARGET pcompare)
  foreach(case irradiance)
    add_test(NAME camera.${case}
             COMMAND ${CAMERA_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/camera_test.sh ${case}
                     $<TARGET_FILE_DIR:tpict> ${CMAKE_CURRENT_SOURCE_DIR}/data
                     $<TARGET_FILE:getinfo> $<TARGET_FILE:pcomb> $<TARGET_FILE:pcompare>)
    set_tests_properties(camera.${case} PROPERTIES TIMEOUT 300)
  endforeach()
endif()
if(TARGET tpict AND TARGET pcompare)
  add_executable(irradiance_conformance_test ${CMAKE_CURRENT_LIST_DIR}/irradiance_conformance_test.cpp)
  target_link_libraries(irradiance_conformance_test PRIVATE GTest::gtest_main)
  target_include_directories(irradiance_conformance_test PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(irradiance_conformance_test PRIVATE CAPICT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             TPICT_PATH="$<TARGET_FILE:tpict>" PCOMPARE_PATH="$<TARGET_FILE:pcompare>")
  add_dependencies(irradiance_conformance_test tpict pcompare)
  gtest_discover_tests(irradiance_conformance_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
