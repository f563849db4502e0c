# libFuzzer target for the scene parser (clang only: scripts/fuzz.sh builds it).
add_executable(scene_parser_fuzz scene_parser_fuzz.cpp)
target_link_libraries(scene_parser_fuzz PRIVATE parser)
target_compile_options(scene_parser_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(scene_parser_fuzz PRIVATE -fsanitize=fuzzer)
# ... and for the generators' command lines (genprism, genrev, genworm, gensurf).
add_executable(generator_args_fuzz generator_args_fuzz.cpp)
target_link_libraries(generator_args_fuzz PRIVATE parser)
target_compile_options(generator_args_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(generator_args_fuzz PRIVATE -fsanitize=fuzzer)
