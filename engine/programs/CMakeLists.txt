# The renderer programs: thin mains over the engine.
foreach(program tpict apict capict)
  add_executable(${program} ${program}.cpp)
  target_link_libraries(${program} PRIVATE engine)
endforeach()
