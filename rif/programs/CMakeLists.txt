# Drop-in rad over the rif library; getbbox's and getinfo -d's answers come
# from the octree and parser libraries.
add_executable(rad_program rad_main.cpp)
set_target_properties(rad_program PROPERTIES OUTPUT_NAME rad)
target_link_libraries(rad_program PRIVATE rif octree parser)
install(TARGETS rad_program RUNTIME DESTINATION bin)
