# Scene conformance: our xform flattening of each shared scene against real
# xform's (../shared/reference/flattened), one test per scene.
add_executable(scene_conformance_test ${CMAKE_CURRENT_LIST_DIR}/scene_conformance_test.cpp)
target_link_libraries(scene_conformance_test PRIVATE parser GTest::gtest_main)
target_compile_definitions(scene_conformance_test PRIVATE CAPICT_SHARED_DIR="${CAPICT_SHARED_DIR}")
gtest_discover_tests(scene_conformance_test DISCOVERY_TIMEOUT 60)
