# tpict against rpict on our own tensor-tree BSDF scene (tests/data/tensor,
# issue 16): direct only, and the ambient (-ab 1) against a converged rpict
# picture.
if(TARGET tpict AND TARGET pfilt AND TARGET pcompare)
  add_executable(tensor_conformance_test ${CMAKE_CURRENT_LIST_DIR}/tensor_conformance_test.cpp)
  target_link_libraries(tensor_conformance_test PRIVATE GTest::gtest_main)
  target_include_directories(tensor_conformance_test PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(tensor_conformance_test PRIVATE CAPICT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             TPICT_PATH="$<TARGET_FILE:tpict>" PFILT_PATH="$<TARGET_FILE:pfilt>"
                             PCOMPARE_PATH="$<TARGET_FILE:pcompare>")
  add_dependencies(tensor_conformance_test tpict pfilt pcompare)
  gtest_discover_tests(tensor_conformance_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
