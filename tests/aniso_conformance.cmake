# tpict against rpict on our own anisotropic-material scenes (tests/data/aniso, issue 16).
if(TARGET tpict AND TARGET pcompare)
  add_executable(aniso_conformance_test ${CMAKE_CURRENT_LIST_DIR}/aniso_conformance_test.cpp)
  target_link_libraries(aniso_conformance_test PRIVATE GTest::gtest_main)
  target_include_directories(aniso_conformance_test PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(aniso_conformance_test PRIVATE CAPICT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             TPICT_PATH="$<TARGET_FILE:tpict>" PCOMPARE_PATH="$<TARGET_FILE:pcompare>")
  add_dependencies(aniso_conformance_test tpict pcompare)
  gtest_discover_tests(aniso_conformance_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
