# genprism, genrev, genworm and gensurf in-process against the real programs'
# outputs (tests/data/generators, made by its make_references.sh), and the
# programs end to end (status, messages, output) over the same corpus.
add_executable(generators_test ${CMAKE_CURRENT_LIST_DIR}/generators_test.cpp)
target_link_libraries(generators_test PRIVATE parser GTest::gtest_main)
target_compile_definitions(generators_test PRIVATE CAPICT_GENERATOR_DATA="${CMAKE_CURRENT_LIST_DIR}/data/generators")
gtest_discover_tests(generators_test DISCOVERY_TIMEOUT 60)
add_test(NAME generators_cli
  COMMAND sh ${CMAKE_CURRENT_LIST_DIR}/generators_cli_test.sh $<TARGET_FILE_DIR:genprism> $<TARGET_FILE:tpict>)
# Our lib/surf.cal and lib/rev.cal against real rcalc's values for Radiance's.
add_executable(generator_cal_test ${CMAKE_CURRENT_LIST_DIR}/generator_cal_test.cpp)
target_link_libraries(generator_cal_test PRIVATE cal GTest::gtest_main)
target_compile_definitions(generator_cal_test PRIVATE
  CAPICT_GENERATOR_DATA="${CMAKE_CURRENT_LIST_DIR}/data/generators" CAPICT_LIB_DIR="${PROJECT_SOURCE_DIR}/lib")
gtest_discover_tests(generator_cal_test DISCOVERY_TIMEOUT 60)
