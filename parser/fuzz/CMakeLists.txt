# libFuzzer target for the scene parser (clang only: scripts/fuzz.sh builds it).
add_executable(scene_parser_fuzz scene_parser_fuzz.cpp)
target_link_libraries(scene_parser_fuzz PRIVATE parser)
target_compile_options(scene_parser_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(scene_parser_fuzz PRIVATE -fsanitize=fuzzer)

# libFuzzer target for the octree reader.
add_executable(octree_fuzz octree_fuzz.cpp)
target_link_libraries(octree_fuzz PRIVATE parser)
target_compile_options(octree_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(octree_fuzz PRIVATE -fsanitize=fuzzer)

# libFuzzer target for the .rtm mesh reader.
add_executable(mesh_file_fuzz mesh_file_fuzz.cpp)
target_link_libraries(mesh_file_fuzz PRIVATE parser)
target_compile_options(mesh_file_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(mesh_file_fuzz PRIVATE -fsanitize=fuzzer)

# libFuzzer target for the generators' command lines (genprism, genrev, genworm, gensurf).
add_executable(generator_args_fuzz generator_args_fuzz.cpp)
target_link_libraries(generator_args_fuzz PRIVATE parser)
target_compile_options(generator_args_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(generator_args_fuzz PRIVATE -fsanitize=fuzzer)
