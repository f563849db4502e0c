# The paper-tables script in --quick mode: a smoke test that the tables come
# out with sane values (bench/paper_tables.py checks them itself). Not timed.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND AND TARGET tpict AND TARGET apict AND TARGET capict AND TARGET pcompare AND TARGET pfilt)
  add_test(NAME paper_tables.quick
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/paper_tables.py --quick
                   --out ${CMAKE_CURRENT_BINARY_DIR}/paper_quick --shared ${CAPICT_SHARED_DIR})
  # Skipped (77) when ../shared is absent; long under the sanitizers.
  set_tests_properties(paper_tables.quick PROPERTIES TIMEOUT 900 LABELS slow SKIP_RETURN_CODE 77)
endif()

# The shared-cache sampling-error script, likewise in --quick mode.
if(Python3_FOUND AND TARGET tpict AND TARGET apict AND TARGET capict AND TARGET pcompare AND TARGET pfilt)
  add_test(NAME sampling_error.quick
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/sampling_error.py --quick
                   --out ${CMAKE_CURRENT_BINARY_DIR}/sampling_quick --shared ${CAPICT_SHARED_DIR})
  set_tests_properties(sampling_error.quick PROPERTIES TIMEOUT 900 LABELS slow SKIP_RETURN_CODE 77)
endif()
