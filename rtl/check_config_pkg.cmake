# SPDX-License-Identifier: Apache-2.0
# ctest Rtl.ConfigPackageInSync: rtl/ldc_config_pkg.sv equals the output of its generator
# (rtl/gen_config_pkg.cpp, reading hls/ldc_config.h). Regenerate with:
#   build/rtl/ldc_gen_config_pkg > rtl/ldc_config_pkg.sv
execute_process(COMMAND ${GEN} OUTPUT_FILE ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${GEN} failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${PKG} ${OUT} RESULT_VARIABLE diff)
if(NOT diff EQUAL 0)
  message(FATAL_ERROR "${PKG} differs from the generator output ${OUT}: hls/ldc_config.h changed; "
                      "regenerate with: build/rtl/ldc_gen_config_pkg > rtl/ldc_config_pkg.sv")
endif()
message(STATUS "ldc_config_pkg.sv matches hls/ldc_config.h")
