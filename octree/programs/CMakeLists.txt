# Drop-in oconv and getbbox over the octree library.
add_executable(oconv oconv_main.cpp)
target_link_libraries(oconv PRIVATE octree)
install(TARGETS oconv RUNTIME DESTINATION bin)
add_executable(getbbox getbbox_main.cpp)
target_link_libraries(getbbox PRIVATE octree)
install(TARGETS getbbox RUNTIME DESTINATION bin)
