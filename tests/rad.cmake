# rad: against real rad's option table (tests/data/rad, every combination of
# QUALITY VARIABILITY DETAIL PENUMBRAS INDIRECT EXPOSURE ZONE), and end to end
# with our oconv, capict, tpict and pfilt (pictures equal to the printed
# commands run by hand, dependency checks, options, bad input).
add_test(NAME rad_option_table
  COMMAND sh ${CMAKE_CURRENT_LIST_DIR}/rad_table_test.sh $<TARGET_FILE:rad_program> ${CMAKE_CURRENT_LIST_DIR}/data/rad)
add_test(NAME rad_end_to_end
  COMMAND sh ${CMAKE_CURRENT_LIST_DIR}/rad_test.sh $<TARGET_FILE:rad_program> $<TARGET_FILE:oconv>
          $<TARGET_FILE:capict> $<TARGET_FILE:tpict> $<TARGET_FILE:pfilt> $<TARGET_FILE:getinfo> ${CMAKE_CURRENT_LIST_DIR}/data/rad)
# 1728 runs of rad: under the sanitizers they take over three minutes of CI's
# budget, at one process at a time, for a reader the fuzzers already cover.
set_tests_properties(rad_option_table PROPERTIES LABELS slow)
