# The paper-tables script and the shared-cache sampling-error script in
# --quick mode: smoke tests that the tables come out with sane values (the
# scripts check them themselves). Not timed. Skipped (77) when ../shared is
# absent; long under the sanitizers.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND AND TARGET tpict AND TARGET apict AND TARGET capict AND TARGET pcompare AND TARGET pfilt)
  foreach(script paper_tables sampling_error)
    add_test(NAME ${script}.quick
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/${script}.py --quick
                     --out ${CMAKE_CURRENT_BINARY_DIR}/${script}_quick --shared ${CAPICT_SHARED_DIR})
    set_tests_properties(${script}.quick PROPERTIES TIMEOUT 900 LABELS slow SKIP_RETURN_CODE 77)
  endforeach()
endif()
