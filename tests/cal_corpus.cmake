# The function language against real rcalc and rtrace: every case of
# tests/data/cal/expressions.txt evaluated by our rcalc (the library, with our
# lib/rayinit.cal) on tests/data/cal/inputs.txt, equal to Radiance's values
# in expected.txt within 1e-9 relative (README.md there says how they were made).
add_executable(cal_corpus_test ${CMAKE_CURRENT_LIST_DIR}/cal_corpus_test.cpp)
target_link_libraries(cal_corpus_test PRIVATE rcalc_lib GTest::gtest_main)
target_compile_definitions(cal_corpus_test PRIVATE
  CAPICT_CAL_CORPUS_DIR="${CMAKE_CURRENT_LIST_DIR}/data/cal"
  CAPICT_LIB_DIR="${PROJECT_SOURCE_DIR}/lib")
gtest_discover_tests(cal_corpus_test DISCOVERY_TIMEOUT 60)
