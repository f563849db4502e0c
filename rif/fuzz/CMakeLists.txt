# libFuzzer target for the .rif reader and rad's derivations (clang only:
# scripts/fuzz.sh builds it).
add_executable(rif_fuzz rif_fuzz.cpp)
target_link_libraries(rif_fuzz PRIVATE rif)
target_compile_options(rif_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(rif_fuzz PRIVATE -fsanitize=fuzzer)
