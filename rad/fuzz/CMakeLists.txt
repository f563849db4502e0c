# libFuzzer targets for the readers (clang only: configure with
# -DCMAKE_CXX_COMPILER=clang++ -DCAPICT_FUZZ=ON; scripts/fuzz.sh does it).
add_executable(picture_reader_fuzz picture_reader_fuzz.cpp)
target_link_libraries(picture_reader_fuzz PRIVATE rad)
target_compile_options(picture_reader_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(picture_reader_fuzz PRIVATE -fsanitize=fuzzer)
