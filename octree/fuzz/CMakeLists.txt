# libFuzzer target for the OBJ reader and obj2mesh (clang only: scripts/fuzz.sh builds it).
add_executable(wavefront_fuzz wavefront_fuzz.cpp)
target_link_libraries(wavefront_fuzz PRIVATE octree)
target_compile_options(wavefront_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(wavefront_fuzz PRIVATE -fsanitize=fuzzer)
