# The renderer programs: thin mains over the engine.
foreach(program tpict apict)
  add_executable(${program} ${program}.cpp)
  target_link_libraries(${program} PRIVATE engine)
endforeach()
