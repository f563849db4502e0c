# Benchmarks: speed and memory targets are checked here, never in unit tests.
add_executable(picture_io_bench picture_io_bench.cpp)
target_link_libraries(picture_io_bench PRIVATE rad benchmark::benchmark)

# Scene parser: parse time and peak memory on bench/make_big_scene.py's scene.
add_executable(scene_parse_bench scene_parse_bench.cpp)
target_link_libraries(scene_parse_bench PRIVATE parser benchmark::benchmark)
target_compile_definitions(scene_parse_bench PRIVATE CAPICT_BENCH_DIR="${CMAKE_CURRENT_BINARY_DIR}")

# Engine geometry: BVH build time and rays/s on the shared scenes.
add_executable(geometry_bench geometry_bench.cpp)
target_link_libraries(geometry_bench PRIVATE engine benchmark::benchmark)
target_compile_definitions(geometry_bench PRIVATE CAPICT_SHARED_DIR="${CAPICT_SHARED_DIR}")

# Irradiance-cache lookups per second (synthetic room, or AMBIENT_BENCH_FILE).
add_executable(ambient_cache_bench ambient_cache_bench.cpp)
target_link_libraries(ambient_cache_bench PRIVATE engine benchmark::benchmark)

# The function language: expression evaluations per second per core.
add_executable(cal_bench cal_bench.cpp)
target_link_libraries(cal_bench PRIVATE cal benchmark::benchmark)
