cmake_minimum_required(VERSION 3.20)
project(capict VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CAPICT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CAPICT_BENCH "Build the benchmarks under bench/" ON)
option(CAPICT_FUZZ "Build the libFuzzer targets (needs clang); implies ASan+UBSan" OFF)
if(CAPICT_FUZZ)
  set(CAPICT_SANITIZE ON)
endif()

add_compile_options(-Wall -Wextra)
if(CAPICT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PNG REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(GTest REQUIRED)

enable_testing()
include(GoogleTest)

# Tests that read ../shared find it here; they skip with a message when it is absent.
get_filename_component(CAPICT_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)
set(CAPICT_SHARED_DIR "${CAPICT_SHARED_DIR}" CACHE PATH "The shared folder with specs, scenes and reference pictures")

add_subdirectory(rad)
add_subdirectory(bsdf)
add_subdirectory(cal)
add_subdirectory(parser)
add_subdirectory(engine)
add_subdirectory(octree)
add_subdirectory(rif)
add_subdirectory(pfilt)
add_subdirectory(pcompare)
add_subdirectory(rcalc)
add_subdirectory(pcomb)
add_subdirectory(tests)

# The toolchain's library (function files such as rayinit.cal), found by the
# installed programs after RAYPATH in PREFIX/lib/ray, where Radiance keeps its
# own (rad/library_dir.h).
install(DIRECTORY lib/ DESTINATION lib/ray)
# One manual page per installed program (man/man1; tests/install.cmake checks
# that every program has one and every page a program).
install(DIRECTORY man/man1 DESTINATION share/man)
if(CAPICT_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
