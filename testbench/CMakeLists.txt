# SPDX-License-Identifier: Apache-2.0
# One GoogleTest binary per component: testbench/test_<component>.cpp.
file(GLOB LDC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)

# Every test binary has the same flags, so one precompiled header (GoogleTest, OpenCV, JSON)
# serves them all: it keeps the two CI builds (Release, ASan) within budget on two cores.
function(ldc_test_settings target)
  target_link_libraries(${target} PRIVATE ldc_calib ldc_rtl ldc_host ldc::hls
    GTest::gtest GTest::gtest_main ldc::project)
  target_compile_definitions(${target} PRIVATE
    LDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LDC_BINARY_DIR="${PROJECT_BINARY_DIR}")
endfunction()
add_library(ldc_test_pch OBJECT ${PROJECT_SOURCE_DIR}/cmake/empty.cpp)
ldc_test_settings(ldc_test_pch)
target_precompile_headers(ldc_test_pch PRIVATE
  <gtest/gtest.h> <nlohmann/json.hpp> <opencv2/core.hpp> <opencv2/imgproc.hpp>
  <string> <vector>)

foreach(src ${LDC_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  ldc_test_settings(${name})
  target_precompile_headers(${name} REUSE_FROM ldc_test_pch)
  # Only the oracle test links SystemC: libsystemc needs an sc_main, which only it defines.
  if(name STREQUAL "test_ap_fixed_systemc")
    target_link_libraries(${name} PRIVATE PkgConfig::SYSTEMC)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# The command line end to end (testbench/test_cli.sh): flows, model agreement, bad input.
foreach(case pipeline bad_lens impossible_model bad_image bad_core calibrate_lines)
  add_test(NAME Cli.${case}
    COMMAND ${PROJECT_SOURCE_DIR}/testbench/test_cli.sh $<TARGET_FILE:ldc> ${PROJECT_SOURCE_DIR}
            ${PROJECT_BINARY_DIR}/test_cli/${case} ${case})
  set_tests_properties(Cli.${case} PROPERTIES TIMEOUT 300)
endforeach()

if(LDC_BUILD_BENCHMARKS)
  file(GLOB LDC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
  foreach(src ${LDC_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ldc_calib ldc_rtl ldc_host ldc::hls benchmark::benchmark
      ldc::project)
    target_compile_definitions(${name} PRIVATE LDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
