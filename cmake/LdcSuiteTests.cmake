# SPDX-License-Identifier: Apache-2.0
# Build-time discovery for ldc_test (testbench/CMakeLists.txt): runs EXE --gtest_list_tests and
# writes OUT, one ctest per GoogleTest suite ("Suite.*", run as --gtest_filter=Suite.*), so that
# `ctest -R '^Suite\.'` selects a suite as it would with one ctest per test.
# Why per suite and not per test: every test binary starts the OpenCV shared libraries it links
# (up to ~250 with GDAL, GStreamer, FFmpeg); under AddressSanitizer that start-up costs about
# 0.8 CPU-s per process, paid some 600 times with a process per test. Measured on a fresh clone
# (with the link changes of cmake/LdcWarnings.cmake): the ASan ctest run 547 -> 313 s.
# Inputs: EXE, OUT, TIMEOUT, WORKDIR.
execute_process(COMMAND "${EXE}" --gtest_list_tests
                WORKING_DIRECTORY "${WORKDIR}"
                OUTPUT_VARIABLE listing ERROR_VARIABLE errors RESULT_VARIABLE rc TIMEOUT 60)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${EXE} --gtest_list_tests failed (${rc}):\n${listing}\n${errors}")
endif()
# Suite lines start in column 0 ("Suite." or "Prefix/Suite/0.  # TypeParam = ..."); test lines
# are indented by two spaces.
string(REGEX MATCHALL "\n[A-Za-z_][A-Za-z0-9_/]*\\." heads "\n${listing}")
set(content "")
foreach(head IN LISTS heads)
  string(STRIP "${head}" suite)
  string(APPEND content
         "add_test([=[${suite}*]=] [=[${EXE}]=] [=[--gtest_filter=${suite}*]=])\n"
         "set_tests_properties([=[${suite}*]=] PROPERTIES TIMEOUT ${TIMEOUT} "
         "WORKING_DIRECTORY [=[${WORKDIR}]=])\n")
endforeach()
if(NOT heads)
  message(FATAL_ERROR "${EXE} --gtest_list_tests listed no test suite:\n${listing}")
endif()
file(WRITE "${OUT}.tmp" "${content}")
file(RENAME "${OUT}.tmp" "${OUT}")
