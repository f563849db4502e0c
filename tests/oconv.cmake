# oconv against real oconv's octrees (tests/data/oconv, byte for byte), and
# its errors: "oconv: file:line: message", exit status 1 (2 for files that
# cannot be read), nothing on standard output.
add_test(NAME oconv
  COMMAND sh ${CMAKE_CURRENT_LIST_DIR}/oconv_test.sh $<TARGET_FILE:oconv> ${CMAKE_CURRENT_LIST_DIR}/data/oconv)
