# The BSDF library: Klems matrices read from LBNL's XML files (WINDOW,
# genBSDF), the data Radiance's BSDF and aBSDF materials use. A file format
# shared by tools, so it depends on rad (errors, file reading) only, never on
# the engine. Every *.cpp here except the *_test.cpp files; its unit tests
# are those files.
file(GLOB BSDF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB BSDF_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM BSDF_SOURCES ${BSDF_TESTS})

# pugixml (Debian's libpugixml-dev) parses the XML: a well-kept library
# rather than a parser of our own. Its CMake package first, pkg-config else.
find_package(pugixml CONFIG QUIET)
if(TARGET pugixml::pugixml)
  set(CAPICT_PUGIXML pugixml::pugixml)
elseif(TARGET pugixml)
  set(CAPICT_PUGIXML pugixml)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(PUGIXML REQUIRED IMPORTED_TARGET pugixml)
  set(CAPICT_PUGIXML PkgConfig::PUGIXML)
endif()

add_library(bsdf ${BSDF_SOURCES})
target_include_directories(bsdf PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bsdf PUBLIC rad PRIVATE ${CAPICT_PUGIXML})

add_executable(bsdf_test ${BSDF_TESTS})
target_link_libraries(bsdf_test PRIVATE bsdf GTest::gtest_main)
target_compile_definitions(bsdf_test PRIVATE CAPICT_BSDF_TESTDATA="${CMAKE_CURRENT_SOURCE_DIR}/testdata")
gtest_discover_tests(bsdf_test DISCOVERY_TIMEOUT 60)

if(CAPICT_FUZZ)
  target_compile_options(bsdf PRIVATE -fsanitize=fuzzer-no-link)
  add_subdirectory(fuzz)
endif()
