# SPDX-License-Identifier: Apache-2.0
# One GoogleTest binary per component, in the folder of the layer it tests (testbench/hls,
# testbench/host/<layer>, testbench/calib, testbench/rtl_model, testbench/cli). Each links only
# the libraries whose headers it includes, so a test that reaches past them is a link error.

# Third-party usage shared by every test (GoogleTest, OpenCV, JSON, the source-tree paths): one
# precompiled header serves them all and keeps the two CI builds within budget on two cores.
add_library(ldc_test_base INTERFACE)
target_link_libraries(ldc_test_base INTERFACE GTest::gtest GTest::gtest_main ${OpenCV_LIBS}
  nlohmann_json::nlohmann_json ldc::project)
target_include_directories(ldc_test_base INTERFACE ${PROJECT_SOURCE_DIR}
  ${PROJECT_BINARY_DIR}/generated)
target_compile_definitions(ldc_test_base INTERFACE
  LDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LDC_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_library(ldc_test_pch OBJECT ${PROJECT_SOURCE_DIR}/cmake/empty.cpp)
target_link_libraries(ldc_test_pch PRIVATE ldc_test_base ldc::hls)
target_precompile_headers(ldc_test_pch PRIVATE
  <gtest/gtest.h> <nlohmann/json.hpp> <opencv2/core.hpp> <opencv2/imgproc.hpp>
  <string> <vector>)

# ldc_test(DIR/NAME LIB...): testbench/DIR/NAME.cpp linked with LIB... only.
function(ldc_test path)
  get_filename_component(name ${path} NAME)
  add_executable(${name} ${path}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} ldc::hls ldc_test_base)
  target_precompile_headers(${name} REUSE_FROM ldc_test_pch)
  # One ctest per test suite, discovered after each build (cmake/LdcSuiteTests.cmake says why).
  set(suites ${CMAKE_CURRENT_BINARY_DIR}/${name}_suites.cmake)
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${name}> -DOUT=${suites} -DTIMEOUT=900
            -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/LdcSuiteTests.cmake
    BYPRODUCTS ${suites} VERBATIM)
  set(include_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_include.cmake)
  file(WRITE ${include_file}
       "if(EXISTS \"${suites}\")\n  include(\"${suites}\")\nelse()\n"
       "  add_test(${name}_NOT_BUILT ${name}_NOT_BUILT)\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${include_file})
endfunction()

ldc_test(hls/test_ap_fixed_systemc ldc::hls)
ldc_test(hls/test_ap_types ldc::hls)
ldc_test(host/lens/test_backward_map ldc_lens)
ldc_test(calib/test_chessboard_calibrator ldc_calib)
ldc_test(calib/test_discorpy_io ldc_calib)
ldc_test(calib/test_dots_calibrator ldc_calib)
ldc_test(calib/test_dots_detect ldc_calib)
ldc_test(host/flows/test_fast_engine ldc_flows)
ldc_test(host/flows/test_fast_generators ldc_flows)
ldc_test(host/lens/test_error_stats ldc_lens)
ldc_test(host/fit/test_fitters ldc_fit)
ldc_test(rtl_model/test_capacity ldc_rtl)
ldc_test(rtl_model/test_golden_vectors ldc_rtl)
ldc_test(host/lens/test_lens_io ldc_lens)
ldc_test(host/lens/test_lens_io_filestorage ldc_lens)
ldc_test(host/lens/test_lens_model ldc_lens)
ldc_test(calib/test_line_grouping ldc_calib)
ldc_test(calib/test_lines_calibrator ldc_calib)
ldc_test(host/sim/test_lut_core ldc_analysis ldc_sim)
ldc_test(host/sim/test_tone_stage ldc_analysis ldc_sim)
ldc_test(host/flows/test_mesh_gen ldc_flows)
ldc_test(calib/test_model_convert ldc_calib)
ldc_test(host/flows/test_poly_gen ldc_flows)
ldc_test(host/flows/test_precision_regression ldc_flows)
ldc_test(calib/test_radial_fit ldc_calib)
ldc_test(host/flows/test_radial_gen ldc_flows)
ldc_test(host/analysis/test_niq ldc_analysis)
ldc_test(host/analysis/test_reference ldc_analysis)
ldc_test(host/flows/test_regmap ldc_flows)
ldc_test(host/artifacts/test_rom_files ldc_artifacts)
ldc_test(rtl_model/test_rtl_generators ldc_rtl)
ldc_test(rtl_model/test_rtl_model ldc_rtl)
ldc_test(rtl_model/test_rtl_streams ldc_rtl)
ldc_test(rtl_model/test_rtl_tone ldc_rtl)
ldc_test(rtl_model/test_rtl_tone_loop ldc_rtl)
ldc_test(rtl_model/test_tone_pipeline ldc_rtl)
ldc_test(host/flows/test_tone_loop ldc_flows)
ldc_test(cli/test_rtl_timing ldc_cli)
ldc_test(host/util/test_chart ldc_util)
ldc_test(host/util/test_enum_names ldc_util)
ldc_test(host/util/test_image_io ldc_util)
ldc_test(host/util/test_sha256 ldc_util)
ldc_test(calib/test_target_renderer ldc_calib)
ldc_test(host/flows/test_vector_oracles ldc_flows)
# libsystemc needs an sc_main, which only the oracle test defines.
target_link_libraries(test_ap_fixed_systemc PRIVATE PkgConfig::SYSTEMC)

# Parser fuzz harnesses: corpus replay in every build (testbench/fuzz, docs/fuzzing.md).
add_subdirectory(fuzz)

# The command line end to end (testbench/cli/test_cli.sh): flows, model agreement, bad input.
foreach(case pipeline bad_lens impossible_model bad_image bad_core calibrate_lines niq tone tone_core
             correct_models correct_video dots_2560 bad_image_files bad_paths bad_values sweep_formats
             verilog_model wide_core coords vectors sweep report report_wide report_modes calibrate_dots
             calibrate_chessboard exit_codes misleading)
  add_test(NAME Cli.${case}
    COMMAND ${PROJECT_SOURCE_DIR}/testbench/cli/test_cli.sh $<TARGET_FILE:ldc> ${PROJECT_SOURCE_DIR}
            ${PROJECT_BINARY_DIR}/test_cli/${case} ${case})
  set_tests_properties(Cli.${case} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()

if(LDC_BUILD_BENCHMARKS)
  function(ldc_bench name)
    add_executable(${name} bench/${name}.cpp)
    target_link_libraries(${name} PRIVATE ${ARGN} ldc::hls benchmark::benchmark ${OpenCV_LIBS}
      ldc::project)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE LDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endfunction()
  ldc_bench(bench_calib_dots ldc_calib)
  ldc_bench(bench_calib_lines ldc_calib)
  ldc_bench(bench_core ldc_flows)
  ldc_bench(bench_rtl_model ldc_rtl)
endif()

# Architecture checks (docs/architecture.md): includes run one way, and no two public headers
# define the same name (the whole public API in one translation unit: a second definition of a
# class in one namespace is a compile error here instead of a silent ODR violation at link time).
if(LDC_SOURCE_CHECKS)
  add_test(NAME Architecture.IncludesRunOneWay
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
  file(GLOB_RECURSE LDC_PUBLIC_HEADERS CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/hls/ldc_*.h ${PROJECT_SOURCE_DIR}/host/*.h ${PROJECT_SOURCE_DIR}/calib/*.h
    ${PROJECT_SOURCE_DIR}/rtl_model/*.h ${PROJECT_SOURCE_DIR}/cli/*.h)
  set(LDC_ALL_HEADERS_TU "// Generated: every public header of the project in one translation unit.\n")
  foreach(hdr ${LDC_PUBLIC_HEADERS})
    string(APPEND LDC_ALL_HEADERS_TU "#include \"${hdr}\"\n")
  endforeach()
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/all_headers.cpp CONTENT "${LDC_ALL_HEADERS_TU}")
  add_library(ldc_all_headers OBJECT ${CMAKE_CURRENT_BINARY_DIR}/all_headers.cpp)
  target_link_libraries(ldc_all_headers PRIVATE ldc_cli)
  find_program(LDC_CLANG_FORMAT clang-format)
  if(LDC_CLANG_FORMAT)
    add_test(NAME Style.ClangFormat
             COMMAND ${PROJECT_SOURCE_DIR}/cmake/check_format.sh ${PROJECT_SOURCE_DIR})
  else()
    message(WARNING "clang-format not found: Style.ClangFormat is not registered (scripts/setup installs it)")
  endif()
endif()

# The Verilated RTL against the cycle model (rtl/CMakeLists.txt builds the cores when verilator
# is found).
if(LDC_HAVE_VERILATOR)
  ldc_test(rtl/test_verilog_cosim ldc_rtl ldc_verilog)
  ldc_test(rtl/test_verilog_tone ldc_rtl ldc_verilog)
  ldc_test(rtl/test_verilog_streams ldc_rtl ldc_verilog)
endif()
