# SPDX-License-Identifier: Apache-2.0
# The SystemVerilog RTL (rtl/*.sv): the package generated from hls/ldc_config.h, lint and
# second-front-end checks, a small synthesis, and the Verilated cores the co-simulation uses.
# Every tool-dependent target exists only when its tool is found (scripts/setup installs them).
set(LDC_RTL_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/ldc_config_pkg.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/ldc_bank_ram.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/ldc_gen_mul.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/ldc_gen_delay.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/ldc_gen_front.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/ldc_gen_back.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/ldc_poly_gen.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/ldc_radial_gen.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/ldc_mesh_gen.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/ldc_core_top.sv)
# The tone stage (issue 12) and the top that chains it behind the core.
set(LDC_RTL_TONE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/ldc_config_pkg.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/ldc_bank_ram.sv ${CMAKE_CURRENT_SOURCE_DIR}/ldc_stats.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/ldc_tone.sv)
set(LDC_RTL_PIPELINE_SOURCES ${LDC_RTL_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/ldc_stats.sv
    ${CMAKE_CURRENT_SOURCE_DIR}/ldc_tone.sv ${CMAKE_CURRENT_SOURCE_DIR}/ldc_pipeline_top.sv)

# One source of truth: the checked-in package must equal the generator's output.
add_executable(ldc_gen_config_pkg gen_config_pkg.cpp)
target_link_libraries(ldc_gen_config_pkg PRIVATE ldc::hls ldc::project)
target_include_directories(ldc_gen_config_pkg PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME Rtl.ConfigPackageInSync
         COMMAND ${CMAKE_COMMAND} -DGEN=$<TARGET_FILE:ldc_gen_config_pkg>
                 -DPKG=${CMAKE_CURRENT_SOURCE_DIR}/ldc_config_pkg.sv
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/ldc_config_pkg.sv
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_config_pkg.cmake)

if(LDC_SOURCE_CHECKS)
  find_program(LDC_IVERILOG iverilog)
  if(LDC_IVERILOG)
    add_test(NAME Rtl.IcarusCompiles
             COMMAND ${LDC_IVERILOG} -g2012 -Wall -o ${CMAKE_CURRENT_BINARY_DIR}/ldc_core_top.vvp
                     ${LDC_RTL_SOURCES})
    # The generator modes elaborate their generator (MODE 1: ldc_poly_gen).
    add_test(NAME Rtl.IcarusCompilesPoly
             COMMAND ${LDC_IVERILOG} -g2012 -Wall -Pldc_core_top.MODE=1
                     -o ${CMAKE_CURRENT_BINARY_DIR}/ldc_core_top_poly.vvp ${LDC_RTL_SOURCES})
    # MODE 2: ldc_radial_gen.
    add_test(NAME Rtl.IcarusCompilesRadial
             COMMAND ${LDC_IVERILOG} -g2012 -Wall -Pldc_core_top.MODE=2
                     -o ${CMAKE_CURRENT_BINARY_DIR}/ldc_core_top_radial.vvp ${LDC_RTL_SOURCES})
    add_test(NAME Rtl.IcarusCompilesMesh
             COMMAND ${LDC_IVERILOG} -g2012 -Wall -Pldc_core_top.MODE=3
                     -o ${CMAKE_CURRENT_BINARY_DIR}/ldc_core_top_mesh.vvp ${LDC_RTL_SOURCES})
    # The tone stage and the pipeline top (whose default elaboration includes the core).
    add_test(NAME Rtl.IcarusCompilesPipelineTop
             COMMAND ${LDC_IVERILOG} -g2012 -Wall -s ldc_pipeline_top
                     -o ${CMAKE_CURRENT_BINARY_DIR}/ldc_pipeline_top.vvp ${LDC_RTL_PIPELINE_SOURCES})
    # The tone AXI4-Lite slave's decode (not reached by the lockstep co-simulation, which drives
    # ldc_tone's ports): testbench/rtl/tb_pipeline_top_regs.sv, compiled and run by Icarus.
    find_program(LDC_VVP vvp)
    if(LDC_VVP)
      set(tb_out ${CMAKE_CURRENT_BINARY_DIR}/tb_pipeline_top_regs.vvp)
      string(JOIN " " tb_files ${LDC_RTL_PIPELINE_SOURCES}
             ${PROJECT_SOURCE_DIR}/testbench/rtl/tb_pipeline_top_regs.sv)
      add_test(NAME Rtl.PipelineTopToneRegisters
               COMMAND sh -c "${LDC_IVERILOG} -g2012 -s tb_pipeline_top_regs -o ${tb_out} ${tb_files} && ${LDC_VVP} -n ${tb_out}")
      set_tests_properties(Rtl.PipelineTopToneRegisters PROPERTIES
                           PASS_REGULAR_EXPRESSION "PASS: ldc_pipeline_top" FAIL_REGULAR_EXPRESSION "FAIL")
    endif()
  else()
    message(WARNING "iverilog not found: Rtl.IcarusCompiles is not registered (scripts/setup installs it)")
  endif()

  find_program(LDC_YOSYS yosys)
  if(LDC_YOSYS)
    add_test(NAME Rtl.YosysSynthSmall
             COMMAND ${PROJECT_SOURCE_DIR}/scripts/synth --small --out ${CMAKE_CURRENT_BINARY_DIR}/synth_small)
    set_tests_properties(Rtl.YosysSynthSmall PROPERTIES TIMEOUT 600)
    # Yosys (the synthesis front end) elaborates the tone stage and the pipeline top.
    string(JOIN " " tone_files ${LDC_RTL_PIPELINE_SOURCES})
    # Yosys elaborates the radial-table generator core (MODE 2).
    string(JOIN " " core_files ${LDC_RTL_SOURCES})
    add_test(NAME Rtl.YosysReadsRadial
             COMMAND ${LDC_YOSYS} -q -p "read_verilog -sv ${core_files}; chparam -set MODE 2 ldc_core_top; hierarchy -check -top ldc_core_top; proc")
    add_test(NAME Rtl.YosysReadsToneAndPipelineTop
             COMMAND ${LDC_YOSYS} -q -p "read_verilog -sv ${tone_files}; hierarchy -check -top ldc_pipeline_top -chparam PIXEL_BITS 12 -chparam OUT_BITS 8; proc")
  else()
    message(WARNING "yosys not found: Rtl.YosysSynthSmall is not registered (scripts/setup installs it)")
  endif()
endif()

find_package(verilator QUIET HINTS $ENV{VERILATOR_ROOT} /usr/share/verilator)
if(verilator_FOUND)
  if(LDC_SOURCE_CHECKS)
    add_test(NAME Rtl.VerilatorLint
             COMMAND ${VERILATOR_BIN} --lint-only -Wall -sv --top-module ldc_core_top ${LDC_RTL_SOURCES})
    add_test(NAME Rtl.VerilatorLintPoly
             COMMAND ${VERILATOR_BIN} --lint-only -Wall -sv --top-module ldc_core_top -GMODE=1
                     ${LDC_RTL_SOURCES})
    add_test(NAME Rtl.VerilatorLintRadial
             COMMAND ${VERILATOR_BIN} --lint-only -Wall -sv --top-module ldc_core_top -GMODE=2
                     ${LDC_RTL_SOURCES})
    add_test(NAME Rtl.VerilatorLintMesh
             COMMAND ${VERILATOR_BIN} --lint-only -Wall -sv --top-module ldc_core_top -GMODE=3
                     ${LDC_RTL_SOURCES})
    # The tone stage alone at three parameter sets, and the pipeline top.
    foreach(cfg "8;1;8;0" "12;1;8;0" "8;3;10;1")
      list(GET cfg 0 bits)
      list(GET cfg 1 ch)
      list(GET cfg 2 out)
      list(GET cfg 3 pc)
      add_test(NAME Rtl.VerilatorLintTone_${bits}_${ch}_${out}_${pc}
               COMMAND ${VERILATOR_BIN} --lint-only -Wall -sv --top-module ldc_tone
                       -GPIXEL_BITS=${bits} -GCHANNELS=${ch} -GOUT_BITS=${out}
                       -GPER_CHANNEL=${pc} ${LDC_RTL_TONE_SOURCES})
    endforeach()
    add_test(NAME Rtl.VerilatorLintPipelineTop
             COMMAND ${VERILATOR_BIN} --lint-only -Wall -sv --top-module ldc_pipeline_top
                     ${LDC_RTL_PIPELINE_SOURCES})
    # The iCE40 place-and-route wrapper of scripts/synth (the core at its 320 x 8 opencv build).
    add_test(NAME Rtl.VerilatorLintIce40Top
             COMMAND ${VERILATOR_BIN} --lint-only -Wall -sv --top-module ldc_ice40_top ${LDC_RTL_SOURCES}
                     ${CMAKE_CURRENT_SOURCE_DIR}/synth/ldc_ice40_top.sv)
  endif()
endif()
if(verilator_FOUND AND LDC_RTL_COSIM)
  # ldc_verilog: ldc_core_top Verilated once per pixel format and precision of the golden vectors
  # (class Vldc_<pixel>_<preset>; hls/ldc_config.h: default F = B = 11, opencv F = B = 5), and the
  # polynomial generator core (MODE 1, class Vldc_<pixel>_<preset>_poly) for mono8 with both
  # presets, the radial-table generator core (MODE 2, Vldc_{mono8,rgb8}_default_radial: the
  # radial golden vector is rgb8; Vldc_mono8_opencv_radial: the opencv preset), the mesh
  # generator core (MODE 3) for mono8 with both presets and mono12 default (the mono12 mesh
  # golden vector), all in one library so the Verilator runtime is linked once. -O1 and one
  # thread: the build stays cheap on two cores.
  add_library(ldc_verilog STATIC)
  # ldc_verilate(name bits channels frac weight [mode [-Gcapacity ...]]): arguments after the
  # mode are further Verilog parameters (the capacity of a build other than the package maxima).
  function(ldc_verilate name bits channels frac weight)
    set(mode 0)
    set(extra ${ARGN})
    if(ARGC GREATER 5)
      set(mode ${ARGV5})
      list(POP_FRONT extra)
    endif()
    verilate(ldc_verilog PREFIX Vldc_${name} TOP_MODULE ldc_core_top
             SOURCES ${LDC_RTL_SOURCES}
             VERILATOR_ARGS -O1 -Wno-fatal --x-assign 0 --x-initial 0
                            -GPIXEL_BITS=${bits} -GCHANNELS=${channels}
                            -GCOORD_FRAC=${frac} -GWEIGHT_BITS=${weight} -GMODE=${mode}
                            ${extra}
             OPT_FAST -O1 OPT_SLOW -O0 OPT_GLOBAL -O1)
  endfunction()
  ldc_verilate(mono8_default 8 1 11 11)
  # The synthesized hd64_mono8_default capacity (scripts/synth): 1920 wide, 64 rows, so the bank
  # addressing is co-simulated at the 960-word slot stride of the 1920-wide builds too,
  ldc_verilate(mono8_default_hd64 8 1 11 11 0 -GMAX_WIDTH=1920 -GMAX_ROWS=64)
  # and hd236_mono8_default (the 1080p barrel plan: 118 slots, a 7-bit slot index).
  ldc_verilate(mono8_default_hd236 8 1 11 11 0 -GMAX_WIDTH=1920 -GMAX_ROWS=236)
  ldc_verilate(mono8_opencv 8 1 5 5)
  ldc_verilate(rgb8_default 8 3 11 11)
  ldc_verilate(rgb8_opencv 8 3 5 5)
  ldc_verilate(mono10_default 10 1 11 11)
  ldc_verilate(mono12_default 12 1 11 11)
  ldc_verilate(mono12_opencv 12 1 5 5)
  ldc_verilate(mono8_default_poly 8 1 11 11 1)
  ldc_verilate(mono8_opencv_poly 8 1 5 5 1)
  ldc_verilate(mono8_default_radial 8 1 11 11 2)
  ldc_verilate(rgb8_default_radial 8 3 11 11 2)
  ldc_verilate(mono8_opencv_radial 8 1 5 5 2)
  ldc_verilate(mono8_default_mesh 8 1 11 11 3)
  ldc_verilate(mono8_opencv_mesh 8 1 5 5 3)
  ldc_verilate(mono12_default_mesh 12 1 11 11 3)
  # ldc_tone Verilated per (sample bits, channels, output bits, per-channel tables): class
  # Vldc_tone_<pixel>_o<out>[_pc]. The tone cores `ldc generate --tone` writes (one shared
  # table), the per-channel RGB ones (--tone-r/-g/-b; the golden vector tone_rgb8_per_channel is
  # rgb8 -> 8) and the co-simulation's per-channel RGB cases.
  function(ldc_verilate_tone name bits channels out per_channel)
    verilate(ldc_verilog PREFIX Vldc_tone_${name} TOP_MODULE ldc_tone
             SOURCES ${LDC_RTL_TONE_SOURCES}
             VERILATOR_ARGS -O1 -Wno-fatal --x-assign 0 --x-initial 0
                            -GPIXEL_BITS=${bits} -GCHANNELS=${channels} -GOUT_BITS=${out}
                            -GPER_CHANNEL=${per_channel}
             OPT_FAST -O1 OPT_SLOW -O0 OPT_GLOBAL -O1)
  endfunction()
  ldc_verilate_tone(mono8_o8 8 1 8 0)
  ldc_verilate_tone(mono8_o12 8 1 12 0)
  ldc_verilate_tone(rgb8_o8 8 3 8 0)
  ldc_verilate_tone(rgb8_o8_pc 8 3 8 1)
  ldc_verilate_tone(rgb8_o10_pc 8 3 10 1)
  ldc_verilate_tone(mono10_o12 10 1 12 0)
  ldc_verilate_tone(mono12_o8 12 1 8 0)
  ldc_verilate_tone(mono12_o12 12 1 12 0)
  # The whole ldc_pipeline_top (core + tone stage + the s_axi_tone AXI4-Lite slave), mono8 -> 8
  # with the default preset: the statistics registers read back over s_axi_tone after real
  # frames (testbench/rtl/test_verilog_tone.cpp).
  verilate(ldc_verilog PREFIX Vldc_pipe_mono8_o8 TOP_MODULE ldc_pipeline_top
           SOURCES ${LDC_RTL_PIPELINE_SOURCES}
           VERILATOR_ARGS -O1 -Wno-fatal --x-assign 0 --x-initial 0
                          -GPIXEL_BITS=8 -GCHANNELS=1 -GCOORD_FRAC=11 -GWEIGHT_BITS=11 -GOUT_BITS=8
                          -GPER_CHANNEL=0
           OPT_FAST -O1 OPT_SLOW -O0 OPT_GLOBAL -O1)
  # Consumers see the Verilator headers as system headers (the project's -Werror flags).
  get_target_property(dirs ldc_verilog INTERFACE_INCLUDE_DIRECTORIES)
  set_target_properties(ldc_verilog PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${dirs}")
  set(LDC_HAVE_VERILATOR ON PARENT_SCOPE)
  option(LDC_VERILOG_MODEL "ldc correct/simulate --model verilog: link the Verilated RTL into ldc" ON)
  set(LDC_VERILOG_MODEL ${LDC_VERILOG_MODEL} PARENT_SCOPE)
elseif(NOT LDC_RTL_COSIM)
  set(LDC_VERILOG_MODEL OFF PARENT_SCOPE)
  message(STATUS "LDC_RTL_COSIM=OFF: the Verilated RTL (co-simulation, --model verilog) is not built")
else()
  set(LDC_VERILOG_MODEL OFF PARENT_SCOPE)
  message(WARNING "verilator not found: the RTL co-simulation is not built (scripts/setup installs it)")
endif()
