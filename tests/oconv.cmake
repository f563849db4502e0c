# oconv and getbbox against real oconv's octrees and getbbox's output
# (tests/data/oconv, byte for byte), and their errors: "oconv: file:line: message", exit status 1 (2 for files that
# cannot be read), nothing on standard output.
add_test(NAME oconv
  COMMAND sh ${CMAKE_CURRENT_LIST_DIR}/oconv_test.sh $<TARGET_FILE:oconv> $<TARGET_FILE:getbbox> ${CMAKE_CURRENT_LIST_DIR}/data/oconv)
