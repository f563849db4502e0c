# Drop-in oconv and getbbox over the octree library.
add_executable(oconv oconv_main.cpp)
target_link_libraries(oconv PRIVATE octree)
install(TARGETS oconv RUNTIME DESTINATION bin)
