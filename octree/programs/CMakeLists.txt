# Drop-in oconv, getbbox and obj2mesh over the octree library.
add_executable(oconv oconv_main.cpp)
target_link_libraries(oconv PRIVATE octree)
install(TARGETS oconv RUNTIME DESTINATION bin)
add_executable(getbbox getbbox_main.cpp)
target_link_libraries(getbbox PRIVATE octree)
install(TARGETS getbbox RUNTIME DESTINATION bin)

# Drop-in obj2mesh (octree/mesh_compile.h).
add_executable(obj2mesh obj2mesh_main.cpp)
target_link_libraries(obj2mesh PRIVATE octree)
install(TARGETS obj2mesh RUNTIME DESTINATION bin)
