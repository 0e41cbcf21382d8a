# SPDX-License-Identifier: Apache-2.0
# Warning and sanitizer flags for project targets (never applied to third-party code).
add_library(ldc_warnings INTERFACE)
add_library(ldc::warnings ALIAS ldc_warnings)
target_compile_options(ldc_warnings INTERFACE
  -Wall -Wextra -Wshadow -Wconversion -Wsign-conversion -Wpedantic
  # HLS pragmas are kept in every build (the same source is synthesized); g++ ignores them.
  -Wno-unknown-pragmas
  # Every HLS loop carries a label (UG1399 reports and directives name them); most are never jumped to.
  -Wno-unused-label
  $<$<BOOL:${LDC_WERROR}>:-Werror>)

add_library(ldc_sanitize INTERFACE)
add_library(ldc::sanitize ALIAS ldc_sanitize)
if(LDC_SANITIZE)
  target_compile_options(ldc_sanitize INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
    # After the build type's -O2 -g, so these win: -O1 is what the sanitizers are documented
    # with, and with line tables only (-g1) a report still names file and line while the build
    # costs half the CPU time of -O2 -g (measured on host/hw/coord_modes_mesh.cpp: 48.5 s ->
    # 23.3 s) -- the AddressSanitizer tree is the largest part of CI on two cores.
    -O1 -g1)
  target_link_options(ldc_sanitize INTERFACE -fsanitize=address,undefined)
endif()
if(LDC_FUZZ)
  # Coverage instrumentation for libFuzzer in every project object; the fuzz binaries add the
  # libFuzzer runtime (-fsanitize=fuzzer) at link time (testbench/fuzz/CMakeLists.txt).
  target_compile_options(ldc_sanitize INTERFACE -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(ldc_sanitize INTERFACE -fsanitize=address,undefined)
endif()

# Every project target links this: warnings + (optional) sanitizers + language level.
add_library(ldc_project INTERFACE)
add_library(ldc::project ALIAS ldc_project)
target_link_libraries(ldc_project INTERFACE ldc_warnings ldc_sanitize)
# Each test is its own process (gtest_discover_tests), so process start-up is a real part of the
# test run. Debian's OpenCV modules bring some 250 shared libraries (GDAL, GStreamer, FFmpeg) that
# a binary using only core/imgproc never calls; --as-needed keeps only the libraries a binary
# references. In the sanitizer tree the executables are also linked without PIE: its instrumented
# binaries carry about two million relative relocations that the loader would otherwise apply at
# every start. Measured on test_lut_core --gtest_list_tests under ASan: 0.6 -> 0.1 CPU-s per start.
target_link_options(ldc_project INTERFACE "LINKER:--as-needed")
# lld instead of GNU ld: it links the same objects about five times faster (measured on bin/ldc,
# Release: 1.8 -> 0.3 CPU-s), and each tree links some fifty executables, the sanitizer tree's of
# up to 190 MB. scripts/setup installs it; without it the default linker is used.
find_program(LDC_LLD ld.lld)
if(LDC_LLD)
  target_link_options(ldc_project INTERFACE -fuse-ld=lld)
endif()
if(LDC_SANITIZE)
  target_link_options(ldc_project INTERFACE $<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:-no-pie>)
endif()
target_compile_features(ldc_project INTERFACE cxx_std_17)
