# Benchmarks: speed and memory targets are checked here, never in unit tests.
add_executable(picture_io_bench picture_io_bench.cpp)
target_link_libraries(picture_io_bench PRIVATE rad benchmark::benchmark)
