# SPDX-License-Identifier: Apache-2.0
# The synthesizable core: header-only templates plus a thin concrete top.
add_library(ldc_hls INTERFACE)
add_library(ldc::hls ALIAS ldc_hls)
# hls/emu/stream (hls_stream.h, ap_axi_sdata.h, written against the public ap_int API only) is
# the project's C-simulation stream model in every build; only ap_int.h / ap_fixed.h switch.
target_include_directories(ldc_hls INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/emu/stream)
if(LDC_VENDOR_HLS_INCLUDE)
  if(NOT EXISTS ${LDC_VENDOR_HLS_INCLUDE}/ap_int.h OR NOT EXISTS ${LDC_VENDOR_HLS_INCLUDE}/ap_fixed.h)
    message(FATAL_ERROR "LDC_VENDOR_HLS_INCLUDE=${LDC_VENDOR_HLS_INCLUDE} holds no ap_int.h / ap_fixed.h")
  endif()
  # Xilinx's ap_int.h / ap_fixed.h: their code is not ours, so they are system headers (their
  # warnings are not errors). -I directories are searched before -isystem ones, which is why
  # hls/emu (holding the emulated ap_int.h) is not on the path in this build at all.
  target_include_directories(ldc_hls SYSTEM INTERFACE ${LDC_VENDOR_HLS_INCLUDE})
  target_compile_definitions(ldc_hls INTERFACE LDC_VENDOR_HLS=1)
  # SYSTEM does not cover GCC's flow warnings, which are reported after inlining: Xilinx's
  # default constructors leave the value uninitialized (as in Vitis) and its operators build
  # results from such temporaries, so GCC 12 flags (maybe-)uninitialized reads inside
  # etc/ap_private.h. Off in this build only; the default build keeps them on for our code.
  target_compile_options(ldc_hls INTERFACE -Wno-uninitialized -Wno-maybe-uninitialized)
else()
  target_include_directories(ldc_hls INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/emu)
endif()

# Build check: every hls/ header compiles alone with only hls/ (and the ap_* headers) on the
# include path -- no OpenCV, no Eigen, no host code.
file(GLOB LDC_HLS_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
set(LDC_HLS_SELFCHECK_SOURCES "")
foreach(hdr ${LDC_HLS_HEADERS})
  get_filename_component(name ${hdr} NAME_WE)
  set(src ${CMAKE_CURRENT_BINARY_DIR}/selfcheck/${name}.cpp)
  file(GENERATE OUTPUT ${src} CONTENT "#include \"${name}.h\"\n#include \"${name}.h\"\n")
  list(APPEND LDC_HLS_SELFCHECK_SOURCES ${src})
endforeach()
add_library(ldc_hls_selfcheck OBJECT ${LDC_HLS_SELFCHECK_SOURCES} ldc_top.cpp ldc_top_poly.cpp
  ldc_top_radial.cpp ldc_top_mesh.cpp)
# C++14: what Vitis HLS accepts; not ldc::project, which asks for C++17.
target_link_libraries(ldc_hls_selfcheck PRIVATE ldc_hls ldc_warnings ldc_sanitize)
set_target_properties(ldc_hls_selfcheck PROPERTIES CXX_STANDARD 14 CXX_STANDARD_REQUIRED ON)

if(LDC_SOURCE_CHECKS)
  add_test(NAME HlsSubset.NoHeapExceptionsStlOrFloat
           COMMAND ${CMAKE_COMMAND} -DHLS_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                   -P ${PROJECT_SOURCE_DIR}/cmake/check_hls_subset.cmake)
endif()
