# Drop-in xform and genbox over the parser library.
add_executable(xform xform_main.cpp)
target_link_libraries(xform PRIVATE parser)
add_executable(genbox genbox_main.cpp)
target_link_libraries(genbox PRIVATE parser)
