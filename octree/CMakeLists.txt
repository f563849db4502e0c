# The octree library: oconv's builder, overlap tests and writer (every *.cpp
# here except the *_test.cpp files, which are its unit tests). Programs
# (oconv, getbbox) live in octree/programs/.
file(GLOB OCTREE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB OCTREE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM OCTREE_SOURCES ${OCTREE_TESTS})

find_package(TBB REQUIRED)
add_library(octree ${OCTREE_SOURCES})
target_include_directories(octree PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(octree PUBLIC parser rad PRIVATE TBB::tbb)
# The overlap tests must round as real oconv's do: every fused multiply-add
# Radiance's build makes is written out (octree/vector_ops.h), and the
# compiler must add none of its own.
target_compile_options(octree PRIVATE -ffp-contract=off)
# With hardware FMA those std::fma calls are single instructions; without,
# they are library calls (slower, same results). On by default when this
# machine runs FMA code.
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS -mfma)
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"fma\") ? 0 : 1; }" CAPICT_HAVE_FMA)
unset(CMAKE_REQUIRED_FLAGS)
option(CAPICT_OCTREE_FMA "Compile the octree library with -mfma (x86-64 with FMA3)" ${CAPICT_HAVE_FMA})
if(CAPICT_OCTREE_FMA)
  target_compile_options(octree PRIVATE -mfma)
endif()

add_subdirectory(programs)

if(OCTREE_TESTS)
  add_executable(octree_test ${OCTREE_TESTS})
  target_link_libraries(octree_test PRIVATE octree GTest::gtest_main)
  target_compile_options(octree_test PRIVATE -ffp-contract=off)
  target_compile_definitions(octree_test PRIVATE CAPICT_OCTREE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data/oconv")
  gtest_discover_tests(octree_test DISCOVERY_TIMEOUT 60)
endif()
