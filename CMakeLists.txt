# SPDX-License-Identifier: Apache-2.0
# ldc: fixed-point streaming lens-distortion-correction core, host tools and models.
cmake_minimum_required(VERSION 3.20)
project(ldc VERSION 0.1.0 LANGUAGES CXX)

option(LDC_WERROR "Treat warnings in project code as errors" ON)
option(LDC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LDC_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
# Checks of the sources themselves (include layering, formatting, the HLS subset, RTL lint, a
# small Yosys synthesis) give the same answer whatever the compiler flags, so the sanitizer tree
# does not run them a second time.
if(LDC_SANITIZE)
  set(ldc_source_checks_default OFF)
else()
  set(ldc_source_checks_default ON)
endif()
option(LDC_SOURCE_CHECKS "Register the source checks (layers, format, HLS subset, RTL lint/synth)"
       ${ldc_source_checks_default})
# The Verilated RTL is Verilator's generated C++ driven by the same lockstep harness in every tree;
# the co-simulation's verdict (every port equal at every clock) does not depend on the compiler
# flags, so the sanitizer tree leaves it to the Release tree (it was a fifth of that tree's build).
option(LDC_RTL_COSIM "Verilate the RTL: co-simulation tests and ldc --model verilog"
       ${ldc_source_checks_default})
option(LDC_FUZZ "Build only the parser libraries and their libFuzzer targets (clang; scripts/fuzz)" OFF)
set(LDC_VENDOR_HLS_INCLUDE "" CACHE PATH
    "Folder holding vendor ap_int.h / ap_fixed.h (Xilinx's, or a Vitis include dir) to build the core against instead of hls/emu; empty = hls/emu")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(LdcWarnings)

find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d features2d)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(hwy REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMC REQUIRED IMPORTED_TARGET systemc)
if(LDC_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

enable_testing()

if(LDC_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LDC_FUZZ=ON needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

add_subdirectory(hls)
add_subdirectory(host)
if(LDC_FUZZ)
  # The fuzz build (scripts/fuzz): the parser libraries and the fuzz targets, nothing else.
  add_subdirectory(testbench/fuzz)
  return()
endif()
add_subdirectory(calib)
add_subdirectory(rtl_model)
add_subdirectory(rtl)
add_subdirectory(cli)
add_subdirectory(testbench)
