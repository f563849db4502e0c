# Drop-in xform, genbox, gensky, gendaylit and the other generators over the
# parser library.
add_executable(xform xform_main.cpp)
target_link_libraries(xform PRIVATE parser)
add_executable(genbox genbox_main.cpp)
target_link_libraries(genbox PRIVATE parser)
add_executable(gensky gensky_main.cpp)
target_link_libraries(gensky PRIVATE parser)
add_executable(gendaylit gendaylit_main.cpp)
target_link_libraries(gendaylit PRIVATE parser)
# The generators that read files and functions (genprism, genrev, genworm, gensurf).
foreach(generator genprism genrev genworm gensurf)
  add_executable(${generator} ${generator}_main.cpp)
  target_link_libraries(${generator} PRIVATE parser)
endforeach()
install(TARGETS xform genbox gensky gendaylit genprism genrev genworm gensurf RUNTIME DESTINATION bin)
