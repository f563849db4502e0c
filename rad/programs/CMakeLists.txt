# Programs over the rad library: getinfo, ra_exr, ra_png, capict_sheet. Each is a thin main();
# their end-to-end tests are in tests/tools.cmake.
foreach(program getinfo ra_exr ra_png capict_sheet)
  add_executable(${program} ${program}.cpp)
  target_link_libraries(${program} PRIVATE rad)
endforeach()
install(TARGETS getinfo ra_exr ra_png capict_sheet RUNTIME DESTINATION bin)
