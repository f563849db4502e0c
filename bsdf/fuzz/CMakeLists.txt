# libFuzzer target for the BSDF XML reader (clang only; scripts/fuzz.sh).
add_executable(bsdf_fuzz bsdf_fuzz.cpp)
target_link_libraries(bsdf_fuzz PRIVATE bsdf)
target_compile_options(bsdf_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(bsdf_fuzz PRIVATE -fsanitize=fuzzer)
