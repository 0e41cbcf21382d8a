# SPDX-License-Identifier: Apache-2.0
# The ldc command line, the one layer above every library: the subcommands (and the `simulate`
# flow, which drives rtl_model/) in ldc_cli, main() alone in the executable.
add_library(ldc_cli STATIC
  cmd_calibrate_chessboard.cpp cmd_calibrate_dots.cpp cmd_calibrate_lines.cpp cmd_coords.cpp
  cmd_correct.cpp cmd_generate.cpp cmd_modes_report.cpp cmd_niq.cpp cmd_tone.cpp
  cmd_render_target.cpp cmd_report.cpp
  cmd_simulate.cpp cmd_sweep.cpp cmd_vectors.cpp simulate.cpp)
target_link_libraries(ldc_cli PUBLIC ldc_calib ldc_rtl ldc_host CLI11::CLI11 ldc::project)
# `--model verilog` (cli/verilog_model.h): the Verilated RTL when LDC_VERILOG_MODEL is ON (the
# default when Verilator is found, rtl/CMakeLists.txt), else a refusal naming the reason.
if(LDC_VERILOG_MODEL)
  target_sources(ldc_cli PRIVATE verilog_model.cpp)
  target_link_libraries(ldc_cli PRIVATE ldc_verilog)
else()
  target_sources(ldc_cli PRIVATE verilog_model_absent.cpp)
endif()
# `report` and `report-modes` default to data in (or beside) the source tree, whatever the cwd.
set_source_files_properties(cmd_report.cpp cmd_modes_report.cpp PROPERTIES
  COMPILE_DEFINITIONS LDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_precompile_headers(ldc_cli PRIVATE
  <CLI/CLI.hpp> <nlohmann/json.hpp> <opencv2/core.hpp> <string> <vector>)

add_executable(ldc main.cpp)
target_link_libraries(ldc PRIVATE ldc_cli ldc::project)
