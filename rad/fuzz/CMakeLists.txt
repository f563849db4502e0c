# libFuzzer targets for the readers (clang only: configure with
# -DCMAKE_CXX_COMPILER=clang++ -DCAPICT_FUZZ=ON; scripts/fuzz.sh does it).
foreach(target picture_reader_fuzz spectral_picture_fuzz data_file_fuzz font_fuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE rad)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
