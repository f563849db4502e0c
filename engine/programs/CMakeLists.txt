# The renderer programs: thin mains over the engine and the render shell.
foreach(program tpict apict capict)
  add_executable(${program} ${program}.cpp)
  target_link_libraries(${program} PRIVATE render_shell)
endforeach()
install(TARGETS tpict apict capict RUNTIME DESTINATION bin)
