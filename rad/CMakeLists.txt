# The rad library: every *.cpp here except the *_test.cpp files; its unit tests
# are those files. Programs over it live in rad/programs/.
file(GLOB RAD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB RAD_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM RAD_SOURCES ${RAD_TESTS})

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# The toolchain's library folders (lib/ installed, as Radiance's, in lib/ray;
# and in the source tree, for the build tree's programs).
set(CAPICT_INSTALL_LIB_SUBDIR "lib/ray")
set(CAPICT_INSTALLED_LIB_DIR "${CMAKE_INSTALL_PREFIX}/${CAPICT_INSTALL_LIB_SUBDIR}")
set(CAPICT_SOURCE_LIB_DIR "${PROJECT_SOURCE_DIR}/lib")
configure_file(library_dir.h.in ${PROJECT_BINARY_DIR}/generated/rad/library_dir.h @ONLY)

add_library(rad ${RAD_SOURCES})
target_include_directories(rad PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(rad PUBLIC PNG::PNG OpenEXR::OpenEXR Eigen3::Eigen)

add_executable(rad_test ${RAD_TESTS})
target_link_libraries(rad_test PRIVATE rad GTest::gtest_main)
target_compile_definitions(rad_test PRIVATE CAPICT_SHARED_DIR="${CAPICT_SHARED_DIR}"
                          CAPICT_RAD_TESTDATA="${CMAKE_CURRENT_SOURCE_DIR}/testdata")
gtest_discover_tests(rad_test DISCOVERY_TIMEOUT 60)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/programs/CMakeLists.txt)
  add_subdirectory(programs)
endif()

if(CAPICT_FUZZ)
  add_subdirectory(fuzz)
endif()
