# pcompare: numeric and perceptual (Daly VDP) comparison of two Radiance
# pictures. The library holds everything but main(), one header/source pair per
# VDP stage, so that unit and calibration tests can call each stage directly.
find_package(CLI11 CONFIG REQUIRED)
find_package(TBB REQUIRED)

add_library(pcompare_lib
  luminance.cpp
  numeric.cpp
  fft.cpp
  nonlinearity.cpp
  csf.cpp
  cortex.cpp
  masking.cpp
  vdp.cpp
  pcompare.cpp)
target_include_directories(pcompare_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pcompare_lib PUBLIC rad TBB::tbb PRIVATE CLI11::CLI11)

add_executable(pcompare main.cpp)
target_link_libraries(pcompare PRIVATE pcompare_lib)
install(TARGETS pcompare RUNTIME DESTINATION bin)

add_executable(pcompare_test
  numeric_test.cpp
  fft_test.cpp
  nonlinearity_test.cpp
  csf_test.cpp
  cortex_test.cpp
  masking_test.cpp
  vdp_test.cpp
  pcompare_test.cpp)
target_link_libraries(pcompare_test PRIVATE pcompare_lib GTest::gtest_main)
gtest_discover_tests(pcompare_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
